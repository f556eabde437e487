//! The road graph: nodes, straight edges, directed lanes, and motion along the lanes.

use std::collections::HashSet;
use std::hash::{BuildHasher, Hasher};

use glam::DVec2;
use petgraph::unionfind::UnionFind;

use crate::{TargetError, validate};

/// Road segments must be longer than this, m.
pub(crate) const MIN_EDGE_LENGTH_M: f64 = 1e-6;

/// A fast, deterministic hasher for the integer keys of map loading (node indices, bit
/// patterns of coordinates): a multiply-rotate mix per word (the `FxHash` of rustc). Not
/// resistant to chosen collisions, which costs at worst time on a hostile map, never a
/// wrong result.
#[derive(Debug, Clone, Copy, Default)]
pub(crate) struct FastHash;

/// The state of [`FastHash`].
#[derive(Debug, Default)]
pub(crate) struct FastHasher(u64);

impl Hasher for FastHasher {
    fn write(&mut self, bytes: &[u8]) {
        for chunk in bytes.chunks(8) {
            let mut word = [0u8; 8];
            word[..chunk.len()].copy_from_slice(chunk);
            self.write_u64(u64::from_le_bytes(word));
        }
    }

    fn write_u64(&mut self, x: u64) {
        self.0 = (self.0.rotate_left(5) ^ x).wrapping_mul(0x51_7c_c1_b7_27_22_0a_95);
    }

    fn write_usize(&mut self, x: usize) {
        self.write_u64(x as u64);
    }

    fn finish(&self) -> u64 {
        self.0
    }
}

impl BuildHasher for FastHash {
    type Hasher = FastHasher;
    fn build_hasher(&self) -> FastHasher {
        FastHasher(0)
    }
}

/// One straight road segment between two nodes, as given to [`RoadNetwork::new`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct RoadEdge {
    /// Index of the start node.
    pub from: usize,
    /// Index of the end node.
    pub to: usize,
    /// `true`: the road is driven only from `from` to `to`.
    pub oneway: bool,
}

/// A place on the network and a direction of travel: a directed lane (one driving direction
/// of one edge) and the distance along it from the lane's start node, m.
///
/// Positions come from [`RoadNetwork::closest`] and friends and are only meaningful on the
/// network that made them.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RoadPosition {
    pub(super) lane: usize,
    pub(super) offset_m: f64,
}

impl RoadPosition {
    /// Index of the directed lane.
    pub fn lane(&self) -> usize {
        self.lane
    }

    /// Distance along the lane from its start node, m.
    pub fn offset_m(&self) -> f64 {
        self.offset_m
    }
}

/// Validated edge with its driving directions, before lanes are made.
#[derive(Debug, Clone, Copy)]
pub(crate) struct EdgeDirs {
    pub(crate) a: usize,
    pub(crate) b: usize,
    /// Driven from `a` to `b`.
    pub(crate) forward: bool,
    /// Driven from `b` to `a`.
    pub(crate) backward: bool,
}

#[derive(Debug, Clone)]
pub(super) struct Edge {
    pub(super) a: usize,
    pub(super) b: usize,
    pub(super) length_m: f64,
    /// Bounding box of the segment (for pruning closest-point searches).
    pub(super) bbox: (DVec2, DVec2),
    /// Lane `a -> b`, if driven that way.
    pub(super) forward: Option<usize>,
    /// Lane `b -> a`, if driven that way.
    pub(super) backward: Option<usize>,
}

#[derive(Debug, Clone)]
pub(super) struct Lane {
    /// Position of the start node, m (a copy of `nodes[from]`, read without a second
    /// lookup by [`RoadNetwork::point`]).
    pub(super) start: DVec2,
    /// Position of the end node, m (a copy of `nodes[to]`).
    pub(super) end: DVec2,
    pub(super) length_m: f64,
    pub(super) edge: usize,
    pub(super) from: usize,
    pub(super) to: usize,
    pub(super) dir: DVec2,
    pub(super) reverse: Option<usize>,
}

/// A road network: nodes (points, m) joined by straight edges, each edge driven in one or
/// both directions.
///
/// A curved road is a chain of edges through degree-2 nodes. Each driving direction of an
/// edge is a *lane*; a one-way edge has one lane, a two-way edge two (each the other's
/// reverse). Motion ([`RoadNetwork::advance`]) follows lanes only, so a one-way street is
/// never driven against its direction and a target never leaves its connected component.
///
/// Terms used by the counts:
/// - *intersection*: a node where three or more edges meet (a junction with a choice);
/// - *dead end*: a node with a single edge;
/// - *component*: a connected component of the undirected graph.
///
/// Build one with [`RoadNetwork::new`], [`RoadNetwork::from_toml_str`] or
/// [`RoadNetwork::from_geojson_str`].
///
/// Its `Debug` output is a summary (counts and reference), not the whole graph, so that
/// models holding a network print readably.
#[derive(Clone)]
pub struct RoadNetwork {
    pub(super) nodes: Vec<DVec2>,
    pub(super) names: Vec<Option<String>>,
    pub(super) edges: Vec<Edge>,
    pub(super) lanes: Vec<Lane>,
    pub(super) out_lanes: Vec<Vec<usize>>,
    pub(super) degree: Vec<usize>,
    pub(super) component: Vec<usize>,
    pub(super) component_count: usize,
    pub(super) reference: Option<(f64, f64)>,
}

impl std::fmt::Debug for RoadNetwork {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("RoadNetwork")
            .field("nodes", &self.node_count())
            .field("edges", &self.edge_count())
            .field("lanes", &self.lane_count())
            .field("intersections", &self.intersection_count())
            .field("components", &self.component_count())
            .field("reference", &self.reference)
            .finish()
    }
}

impl RoadNetwork {
    /// A network from node positions (m) and edges between them (indices into `nodes`).
    ///
    /// # Errors
    /// [`TargetError::NoEdges`] for an empty edge list; [`TargetError::NonFinitePoint`] for
    /// a non-finite node; [`TargetError::UnknownNode`] for an edge index out of range;
    /// [`TargetError::ZeroLengthEdge`] for an edge of length <= 1e-6 m (including
    /// `from == to`); [`TargetError::DuplicateEdge`] for the same pair of nodes twice;
    /// [`TargetError::UnusedNode`] for a node without an edge.
    ///
    /// ```
    /// use glam::DVec2;
    /// use standoff_targets::{RoadEdge, RoadNetwork};
    ///
    /// let nodes = vec![DVec2::ZERO, DVec2::new(100.0, 0.0), DVec2::new(100.0, 100.0)];
    /// let edges = [
    ///     RoadEdge { from: 0, to: 1, oneway: false },
    ///     RoadEdge { from: 1, to: 2, oneway: true },
    /// ];
    /// let net = RoadNetwork::new(nodes, &edges)?;
    /// assert_eq!((net.node_count(), net.edge_count(), net.lane_count()), (3, 2, 3));
    /// # Ok::<(), standoff_targets::TargetError>(())
    /// ```
    pub fn new(nodes: Vec<DVec2>, edges: &[RoadEdge]) -> Result<Self, TargetError> {
        let names = (0..nodes.len()).map(|i| Some(i.to_string())).collect();
        let dirs = edges
            .iter()
            .map(|e| EdgeDirs {
                a: e.from,
                b: e.to,
                forward: true,
                backward: !e.oneway,
            })
            .collect();
        Self::checked(nodes, names, dirs, None)
    }

    /// Validates and assembles. `names[i]` is how node `i` is named in error messages (and
    /// found by [`RoadNetwork::node_by_name`]).
    pub(crate) fn checked(
        nodes: Vec<DVec2>,
        names: Vec<Option<String>>,
        edges: Vec<EdgeDirs>,
        reference: Option<(f64, f64)>,
    ) -> Result<Self, TargetError> {
        let name = |i: usize| -> String {
            match names.get(i).and_then(|n| n.as_deref()) {
                Some(n) => n.to_string(),
                None => format!("#{i}"),
            }
        };
        if edges.is_empty() {
            return Err(TargetError::NoEdges);
        }
        for (i, &p) in nodes.iter().enumerate() {
            validate::point(|| format!("node {}", name(i)), p)?;
        }
        let mut used = vec![false; nodes.len()];
        let mut seen = HashSet::with_capacity_and_hasher(edges.len(), FastHash);
        for (k, e) in edges.iter().enumerate() {
            for n in [e.a, e.b] {
                if n >= nodes.len() {
                    return Err(TargetError::UnknownNode {
                        edge: k,
                        node: n.to_string(),
                    });
                }
                used[n] = true;
            }
            let (pa, pb) = (nodes[e.a], nodes[e.b]);
            let length_m = pa.distance(pb);
            if e.a == e.b || length_m.is_nan() || length_m <= MIN_EDGE_LENGTH_M {
                return Err(TargetError::ZeroLengthEdge {
                    edge: k,
                    ax: pa.x,
                    ay: pa.y,
                    bx: pb.x,
                    by: pb.y,
                    length_m,
                });
            }
            if !seen.insert((e.a.min(e.b), e.a.max(e.b))) {
                return Err(TargetError::DuplicateEdge {
                    edge: k,
                    a: name(e.a),
                    b: name(e.b),
                });
            }
        }
        if let Some(i) = used.iter().position(|u| !u) {
            return Err(TargetError::UnusedNode { id: name(i) });
        }
        Ok(Self::assemble(nodes, names, &edges, reference))
    }

    /// Builds lanes, adjacency and components from validated parts.
    pub(super) fn assemble(
        nodes: Vec<DVec2>,
        names: Vec<Option<String>>,
        dirs: &[EdgeDirs],
        reference: Option<(f64, f64)>,
    ) -> Self {
        let mut edges = Vec::with_capacity(dirs.len());
        let mut lanes = Vec::with_capacity(2 * dirs.len());
        let mut out_lanes = vec![Vec::new(); nodes.len()];
        let mut degree = vec![0; nodes.len()];
        let mut uf = UnionFind::<usize>::new(nodes.len());
        for (k, d) in dirs.iter().enumerate() {
            let (pa, pb) = (nodes[d.a], nodes[d.b]);
            let length_m = pa.distance(pb);
            let dir = (pb - pa) / length_m;
            let mut lane = |from: usize, to: usize, dir: DVec2| {
                lanes.push(Lane {
                    start: nodes[from],
                    end: nodes[to],
                    edge: k,
                    from,
                    to,
                    length_m,
                    dir,
                    reverse: None,
                });
                out_lanes[from].push(lanes.len() - 1);
                lanes.len() - 1
            };
            let forward = d.forward.then(|| lane(d.a, d.b, dir));
            let backward = d.backward.then(|| lane(d.b, d.a, -dir));
            if let (Some(f), Some(b)) = (forward, backward) {
                lanes[f].reverse = Some(b);
                lanes[b].reverse = Some(f);
            }
            edges.push(Edge {
                a: d.a,
                b: d.b,
                length_m,
                bbox: (pa.min(pb), pa.max(pb)),
                forward,
                backward,
            });
            degree[d.a] += 1;
            degree[d.b] += 1;
            uf.union(d.a, d.b);
        }
        // Components numbered in the order of their first node.
        let labels = uf.into_labeling();
        let mut renumber = vec![usize::MAX; nodes.len()];
        let mut component_count = 0;
        let component: Vec<usize> = labels
            .iter()
            .map(|&l| {
                if renumber[l] == usize::MAX {
                    renumber[l] = component_count;
                    component_count += 1;
                }
                renumber[l]
            })
            .collect();
        Self {
            nodes,
            names,
            edges,
            lanes,
            out_lanes,
            degree,
            component,
            component_count,
            reference,
        }
    }

    /// Number of nodes (every polyline vertex is a node).
    pub fn node_count(&self) -> usize {
        self.nodes.len()
    }

    /// Number of edges (straight road segments).
    pub fn edge_count(&self) -> usize {
        self.edges.len()
    }

    /// Number of directed lanes: two per two-way edge, one per one-way edge.
    pub fn lane_count(&self) -> usize {
        self.lanes.len()
    }

    /// Number of intersections: nodes where three or more edges meet.
    pub fn intersection_count(&self) -> usize {
        self.degree.iter().filter(|&&d| d >= 3).count()
    }

    /// Number of dead ends: nodes with a single edge.
    pub fn dead_end_count(&self) -> usize {
        self.degree.iter().filter(|&&d| d == 1).count()
    }

    /// Number of connected components (ignoring driving directions).
    pub fn component_count(&self) -> usize {
        self.component_count
    }

    /// Number of one-way edges.
    pub fn oneway_count(&self) -> usize {
        self.edges
            .iter()
            .filter(|e| e.forward.is_none() || e.backward.is_none())
            .count()
    }

    /// Total length of all edges, m.
    pub fn total_length_m(&self) -> f64 {
        self.edges.iter().map(|e| e.length_m).sum()
    }

    /// The node positions, m.
    pub fn nodes(&self) -> &[DVec2] {
        &self.nodes
    }

    /// Number of edges at node `node` (0 for an index out of range).
    pub fn node_degree(&self, node: usize) -> usize {
        self.degree.get(node).copied().unwrap_or(0)
    }

    /// Index of the node named `name`: the TOML id (integers as decimal text) or, for
    /// [`RoadNetwork::new`], the index as text. GeoJSON nodes have no names.
    pub fn node_by_name(&self, name: &str) -> Option<usize> {
        self.names.iter().position(|n| n.as_deref() == Some(name))
    }

    /// Component index (in `0..component_count()`) of node `node`, `None` out of range.
    pub fn node_component(&self, node: usize) -> Option<usize> {
        self.component.get(node).copied()
    }

    /// Edge `edge` as `RoadEdge` (for a one-way edge, `from -> to` is its driving
    /// direction), `None` out of range.
    pub fn edge(&self, edge: usize) -> Option<RoadEdge> {
        let e = self.edges.get(edge)?;
        Some(match (e.forward, e.backward) {
            (None, Some(_)) => RoadEdge {
                from: e.b,
                to: e.a,
                oneway: true,
            },
            (f, b) => RoadEdge {
                from: e.a,
                to: e.b,
                oneway: f.is_none() || b.is_none(),
            },
        })
    }

    /// Length of edge `edge`, m (0 out of range).
    pub fn edge_length_m(&self, edge: usize) -> f64 {
        self.edges.get(edge).map_or(0.0, |e| e.length_m)
    }

    /// Every edge as its two end points, in edge order (for plotting).
    pub fn segments(&self) -> impl Iterator<Item = (DVec2, DVec2)> + '_ {
        self.edges
            .iter()
            .map(|e| (self.nodes[e.a], self.nodes[e.b]))
    }

    /// The geographic reference (lon, lat in degrees) that local metres are measured from,
    /// for networks loaded from GeoJSON; `None` otherwise.
    pub fn reference(&self) -> Option<(f64, f64)> {
        self.reference
    }

    /// The lane a position is on, falling back to lane 0 for a foreign position.
    #[inline]
    pub(super) fn lane_of(&self, pos: &RoadPosition) -> &Lane {
        self.lanes.get(pos.lane).unwrap_or(&self.lanes[0])
    }

    /// Offset clamped onto the lane (NaN becomes 0).
    #[inline]
    pub(super) fn clamped_offset(lane: &Lane, offset_m: f64) -> f64 {
        // `offset_m.clamp(0.0, lane.length_m)` for a number (so -0.0 stays -0.0), without
        // its check of the limits (a lane is longer than 0).
        if offset_m >= 0.0 {
            if offset_m <= lane.length_m {
                offset_m
            } else {
                lane.length_m
            }
        } else {
            0.0
        }
    }

    /// The point of `pos`, m. A position from another network (lane out of range) is read
    /// on lane 0, and an offset outside the lane is clamped onto it: the result is always a
    /// point of this network.
    #[inline]
    pub fn point(&self, pos: &RoadPosition) -> DVec2 {
        let lane = self.lane_of(pos);
        let s = Self::clamped_offset(lane, pos.offset_m) / lane.length_m;
        lane.start.lerp(lane.end, s)
    }

    /// Unit driving direction at `pos` (the lane's direction). A position from another
    /// network (lane out of range) is read on lane 0, as in [`RoadNetwork::point`].
    #[inline]
    pub fn direction(&self, pos: &RoadPosition) -> DVec2 {
        self.lane_of(pos).dir
    }

    /// Index of the edge `pos` lies on (lane 0's edge for a lane out of range).
    pub fn edge_of(&self, pos: &RoadPosition) -> usize {
        self.lane_of(pos).edge
    }

    /// Start and end node of the lane of `pos`, in driving order (lane 0's for a lane out
    /// of range).
    pub fn lane_nodes(&self, pos: &RoadPosition) -> (usize, usize) {
        let lane = self.lane_of(pos);
        (lane.from, lane.to)
    }

    /// Component index of the road `pos` lies on (lane 0's for a lane out of range).
    pub fn component_of(&self, pos: &RoadPosition) -> usize {
        self.component[self.lane_of(pos).from]
    }

    /// The same point driven the other way, `None` on a one-way edge. A lane out of range
    /// is read as lane 0 and an offset outside the lane is clamped onto it first.
    pub fn reverse(&self, pos: &RoadPosition) -> Option<RoadPosition> {
        let lane = self.lane_of(pos);
        let rev = lane.reverse?;
        Some(RoadPosition {
            lane: rev,
            offset_m: lane.length_m - Self::clamped_offset(lane, pos.offset_m),
        })
    }
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;
    use approx::assert_abs_diff_eq;
    use rand::SeedableRng;
    use rand_pcg::Pcg64;

    /// Two 10 m edges in a line along x, 0 -> 1 -> 2 (one-way or not): the fixture of the
    /// road unit tests.
    pub(crate) fn line(oneway: bool) -> RoadNetwork {
        RoadNetwork::new(
            vec![DVec2::ZERO, DVec2::new(10.0, 0.0), DVec2::new(20.0, 0.0)],
            &[
                RoadEdge {
                    from: 0,
                    to: 1,
                    oneway,
                },
                RoadEdge {
                    from: 1,
                    to: 2,
                    oneway,
                },
            ],
        )
        .unwrap()
    }

    #[test]
    fn debug_is_a_summary() {
        let text = format!("{:?}", line(true));
        assert_eq!(
            text,
            "RoadNetwork { nodes: 3, edges: 2, lanes: 2, intersections: 0, components: 1, reference: None }"
        );
    }

    #[test]
    fn counts_of_a_line() {
        let net = line(false);
        assert_eq!(net.node_count(), 3);
        assert_eq!(net.edge_count(), 2);
        assert_eq!(net.lane_count(), 4);
        assert_eq!(net.intersection_count(), 0);
        assert_eq!(net.dead_end_count(), 2);
        assert_eq!(net.component_count(), 1);
        assert_abs_diff_eq!(net.total_length_m(), 20.0, epsilon = 1e-12);
    }

    #[test]
    fn reverse_keeps_the_point() {
        let net = line(false);
        let pos = net.closest(DVec2::new(13.0, -2.0));
        let rev = net.reverse(&pos).unwrap();
        assert_abs_diff_eq!(net.point(&pos).x, net.point(&rev).x, epsilon = 1e-12);
        assert_eq!(net.direction(&rev), -net.direction(&pos));
        let towards_west = net.closest_towards(DVec2::new(13.0, -2.0), -DVec2::X);
        assert_eq!(towards_west, rev);
    }

    #[test]
    fn degenerate_inputs_are_defined() {
        let net = line(false);
        let mut rng = Pcg64::seed_from_u64(0);
        let pos = net.closest(DVec2::NAN);
        assert_eq!(net.point(&pos), DVec2::ZERO);
        let mut foreign = RoadPosition {
            lane: 99,
            offset_m: f64::NAN,
        };
        assert_eq!(net.point(&foreign), DVec2::ZERO);
        assert_eq!(net.advance(&mut foreign, f64::NAN, 0.0, &mut rng), 0.0);
        assert_eq!(net.advance(&mut foreign, -1.0, 0.0, &mut rng), 0.0);
        assert_eq!(foreign.lane(), 0);
    }

    #[test]
    fn rejects_bad_edges() {
        let nodes = vec![DVec2::ZERO, DVec2::X];
        let e = |from, to| RoadEdge {
            from,
            to,
            oneway: false,
        };
        assert_eq!(
            RoadNetwork::new(nodes.clone(), &[]).unwrap_err(),
            TargetError::NoEdges
        );
        assert!(matches!(
            RoadNetwork::new(nodes.clone(), &[e(0, 2)]),
            Err(TargetError::UnknownNode { edge: 0, .. })
        ));
        assert!(matches!(
            RoadNetwork::new(nodes.clone(), &[e(0, 0)]),
            Err(TargetError::ZeroLengthEdge { .. })
        ));
        assert!(matches!(
            RoadNetwork::new(vec![DVec2::ZERO, DVec2::ZERO], &[e(0, 1)]),
            Err(TargetError::ZeroLengthEdge { .. })
        ));
        assert!(matches!(
            RoadNetwork::new(nodes.clone(), &[e(0, 1), e(1, 0)]),
            Err(TargetError::DuplicateEdge { edge: 1, .. })
        ));
        assert!(matches!(
            RoadNetwork::new(vec![DVec2::ZERO, DVec2::X, DVec2::Y], &[e(0, 1)]),
            Err(TargetError::UnusedNode { .. })
        ));
    }
}
