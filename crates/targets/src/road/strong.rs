//! The largest strongly connected part of a road network: where no target gets stuck.

use petgraph::algo::tarjan_scc;
use petgraph::graph::{DiGraph, NodeIndex};

use super::network::{EdgeDirs, RoadNetwork};
use crate::TargetError;

impl RoadNetwork {
    /// The largest strongly connected component of the directed road graph, as a network of
    /// its own: every node of it can be driven to from every other, obeying one-way streets.
    ///
    /// Real extracts are cut at their bounding box, so some one-way streets lead out of the
    /// map; a target that drives into such a one-way dead end stops there for good (see
    /// [`RoadNetwork::advance`]). On the strongly connected component that cannot happen:
    /// every node has a lane out to the rest. Two-way dead ends stay (a target can turn
    /// around in them).
    ///
    /// "Largest" means the most edges inside the component (ties: the one holding the lowest
    /// node index). The kept edges are those with both ends in the component, with their
    /// driving directions; the node order, names and geographic reference are kept.
    ///
    /// # Errors
    /// [`TargetError::NoEdges`] if no component holds an edge (a network of one-way streets
    /// without any cycle or two-way road).
    ///
    /// ```
    /// use glam::DVec2;
    /// use standoff_targets::{RoadEdge, RoadNetwork};
    ///
    /// // A two-way road 0-1 with a one-way spur 1 -> 2 leading out of the map.
    /// let net = RoadNetwork::new(
    ///     vec![DVec2::ZERO, DVec2::new(100.0, 0.0), DVec2::new(200.0, 0.0)],
    ///     &[
    ///         RoadEdge { from: 0, to: 1, oneway: false },
    ///         RoadEdge { from: 1, to: 2, oneway: true },
    ///     ],
    /// )?;
    /// let core = net.largest_strong_component()?;
    /// assert_eq!((core.node_count(), core.edge_count()), (2, 1));
    /// # Ok::<(), standoff_targets::TargetError>(())
    /// ```
    pub fn largest_strong_component(&self) -> Result<RoadNetwork, TargetError> {
        let mut graph = DiGraph::<(), ()>::with_capacity(self.nodes.len(), self.lanes.len());
        for _ in &self.nodes {
            graph.add_node(());
        }
        for lane in &self.lanes {
            graph.add_edge(NodeIndex::new(lane.from), NodeIndex::new(lane.to), ());
        }
        let mut label = vec![usize::MAX; self.nodes.len()];
        let sccs = tarjan_scc(&graph);
        for (k, scc) in sccs.iter().enumerate() {
            for n in scc {
                label[n.index()] = k;
            }
        }
        let mut inside = vec![0usize; sccs.len()];
        let mut lowest = vec![usize::MAX; sccs.len()];
        for e in &self.edges {
            if label[e.a] == label[e.b] {
                inside[label[e.a]] += 1;
            }
        }
        for (i, &l) in label.iter().enumerate() {
            lowest[l] = lowest[l].min(i);
        }
        let best = (0..sccs.len())
            .filter(|&k| inside[k] > 0)
            .max_by(|&x, &y| inside[x].cmp(&inside[y]).then(lowest[y].cmp(&lowest[x])))
            .ok_or(TargetError::NoEdges)?;

        let mut new_index = vec![usize::MAX; self.nodes.len()];
        let mut nodes = Vec::new();
        let mut names = Vec::new();
        for (i, &l) in label.iter().enumerate() {
            if l == best {
                new_index[i] = nodes.len();
                nodes.push(self.nodes[i]);
                names.push(self.names[i].clone());
            }
        }
        let edges: Vec<EdgeDirs> = self
            .edges
            .iter()
            .filter(|e| label[e.a] == best && label[e.b] == best)
            .map(|e| EdgeDirs {
                a: new_index[e.a],
                b: new_index[e.b],
                forward: e.forward.is_some(),
                backward: e.backward.is_some(),
            })
            .collect();
        Ok(RoadNetwork::assemble(nodes, names, &edges, self.reference))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::RoadEdge;
    use glam::DVec2;

    #[test]
    fn one_way_cycle_is_strongly_connected() {
        let nodes = vec![DVec2::ZERO, DVec2::X, DVec2::Y, DVec2::new(5.0, 5.0)];
        let e = |from, to| RoadEdge {
            from,
            to,
            oneway: true,
        };
        let net = RoadNetwork::new(nodes, &[e(0, 1), e(1, 2), e(2, 0), e(3, 0)]).unwrap();
        let core = net.largest_strong_component().unwrap();
        assert_eq!(
            (core.node_count(), core.edge_count(), core.lane_count()),
            (3, 3, 3)
        );
    }

    #[test]
    fn acyclic_one_way_network_has_no_core() {
        let net = RoadNetwork::new(
            vec![DVec2::ZERO, DVec2::X],
            &[RoadEdge {
                from: 0,
                to: 1,
                oneway: true,
            }],
        )
        .unwrap();
        assert_eq!(
            net.largest_strong_component().unwrap_err(),
            TargetError::NoEdges
        );
    }
}
