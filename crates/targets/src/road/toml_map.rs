//! Road networks from the crate's TOML map format (see the crate docs for the format).

use std::collections::HashMap;
use std::fmt;

use glam::DVec2;
use serde::Deserialize;

use super::network::{EdgeDirs, MIN_EDGE_LENGTH_M, RoadNetwork};
use crate::{TargetError, validate};

/// A node id: an integer or a string (`1` and `"1"` are different ids).
#[derive(Debug, Clone, PartialEq, Eq, Hash, Deserialize)]
#[serde(untagged)]
enum NodeId {
    Int(i64),
    Str(String),
}

impl fmt::Display for NodeId {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            NodeId::Int(i) => write!(f, "{i}"),
            NodeId::Str(s) => write!(f, "{s:?}"),
        }
    }
}

impl NodeId {
    /// The name used by [`RoadNetwork::node_by_name`]: integers as decimal, strings as is.
    fn name(&self) -> String {
        match self {
            NodeId::Int(i) => i.to_string(),
            NodeId::Str(s) => s.clone(),
        }
    }
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct MapFile {
    #[serde(default)]
    nodes: Vec<NodeRow>,
    #[serde(default)]
    edges: Vec<EdgeRow>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct NodeRow {
    id: NodeId,
    x_m: f64,
    y_m: f64,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct EdgeRow {
    from: NodeId,
    to: NodeId,
    #[serde(default)]
    oneway: bool,
    /// Interior polyline vertices `[x_m, y_m]`, in order from `from` to `to`.
    #[serde(default)]
    points: Vec<[f64; 2]>,
}

impl RoadNetwork {
    /// A road network from a TOML map (format in the crate docs): `[[nodes]]` with `id`,
    /// `x_m`, `y_m` and `[[edges]]` with `from`, `to`, optional `oneway` (default false) and
    /// optional `points` (interior vertices of a polyline, `[[x_m, y_m], ...]`).
    ///
    /// A polyline edge becomes a chain of straight edges through new unnamed nodes at its
    /// interior points, so [`RoadNetwork::edge_count`] counts straight segments. Topology
    /// comes from ids only: interior points never join other edges, even where they
    /// coincide with another point (a bridge).
    ///
    /// # Errors
    /// [`TargetError::Toml`] for text that does not parse or has unknown keys or wrong
    /// types; [`TargetError::DuplicateNode`]; [`TargetError::UnknownNode`] for an edge that
    /// names a missing node; [`TargetError::NonFinitePoint`]; [`TargetError::ZeroLengthEdge`]
    /// for an edge (or a polyline piece) of length <= 1e-6 m; [`TargetError::DuplicateEdge`]
    /// for two straight edges between the same two nodes; [`TargetError::UnusedNode`];
    /// [`TargetError::NoEdges`].
    ///
    /// ```
    /// use standoff_targets::RoadNetwork;
    ///
    /// let net = RoadNetwork::from_toml_str(r#"
    ///     [[nodes]]
    ///     id = "a"
    ///     x_m = 0.0
    ///     y_m = 0.0
    ///     [[nodes]]
    ///     id = "b"
    ///     x_m = 100.0
    ///     y_m = 0.0
    ///     [[edges]]
    ///     from = "a"
    ///     to = "b"
    ///     oneway = true
    ///     points = [[50.0, 20.0]]
    /// "#)?;
    /// assert_eq!((net.node_count(), net.edge_count(), net.lane_count()), (3, 2, 2));
    /// # Ok::<(), standoff_targets::TargetError>(())
    /// ```
    pub fn from_toml_str(text: &str) -> Result<Self, TargetError> {
        let map: MapFile = toml::from_str(text).map_err(|e| TargetError::Toml {
            message: e.to_string(),
        })?;
        let mut index = HashMap::new();
        let mut nodes = Vec::new();
        let mut names = Vec::new();
        for n in &map.nodes {
            if index.insert(n.id.clone(), nodes.len()).is_some() {
                return Err(TargetError::DuplicateNode {
                    id: n.id.to_string(),
                });
            }
            nodes.push(validate::point(
                || format!("node {}", n.id),
                DVec2::new(n.x_m, n.y_m),
            )?);
            names.push(Some(n.id.name()));
        }
        if map.edges.is_empty() {
            return Err(TargetError::NoEdges);
        }
        let mut edges = Vec::new();
        // File index of each straight piece, for error messages.
        let mut file_edge = Vec::new();
        for (k, e) in map.edges.iter().enumerate() {
            let lookup = |id: &NodeId| {
                index
                    .get(id)
                    .copied()
                    .ok_or_else(|| TargetError::UnknownNode {
                        edge: k,
                        node: id.to_string(),
                    })
            };
            let (from, to) = (lookup(&e.from)?, lookup(&e.to)?);
            let mut chain = vec![from];
            for &[x, y] in &e.points {
                let p = validate::point(|| format!("point of edge {k}"), DVec2::new(x, y))?;
                chain.push(nodes.len());
                nodes.push(p);
                names.push(None);
            }
            chain.push(to);
            for pair in chain.windows(2) {
                let (pa, pb) = (nodes[pair[0]], nodes[pair[1]]);
                let length_m = pa.distance(pb);
                if pair[0] == pair[1] || length_m <= MIN_EDGE_LENGTH_M {
                    return Err(TargetError::ZeroLengthEdge {
                        edge: k,
                        ax: pa.x,
                        ay: pa.y,
                        bx: pb.x,
                        by: pb.y,
                        length_m,
                    });
                }
                edges.push(EdgeDirs {
                    a: pair[0],
                    b: pair[1],
                    forward: true,
                    backward: !e.oneway,
                });
                file_edge.push(k);
            }
        }
        RoadNetwork::checked(nodes, names, edges, None).map_err(|err| match err {
            TargetError::DuplicateEdge { edge, a, b } => TargetError::DuplicateEdge {
                edge: file_edge[edge],
                a,
                b,
            },
            other => other,
        })
    }
}
