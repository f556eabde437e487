//! Shared fixtures: a small street grid and road motion.

use std::sync::Arc;

use glam::DVec2;
use standoff_geometry::segment_point_distance;
use standoff_targets::{RoadEdge, RoadMotion, RoadNetwork};

use crate::grid::grid;

/// A `k x k` grid of two-way streets with `block_m` blocks, plus one one-way street
/// leaving the top-right corner to the north-east (a one-way dead end).
pub fn street_grid(k: usize, block_m: f64) -> Arc<RoadNetwork> {
    let (mut nodes, mut edges) = grid(k, block_m);
    let corner = k * k - 1;
    nodes.push(nodes[corner] + DVec2::new(0.7, 0.7) * block_m);
    edges.push(RoadEdge {
        from: corner,
        to: k * k,
        oneway: true,
    });
    Arc::new(RoadNetwork::new(nodes, &edges).expect("valid grid"))
}

/// Road motion used in the tests.
pub fn motion() -> RoadMotion {
    RoadMotion {
        speed_min_m_s: 5.0,
        speed_max_m_s: 15.0,
        speed_noise_std_m_s: 1.0,
        u_turn_probability: 0.1,
    }
}

/// Distance from `p` to the nearest road segment.
pub fn road_distance(net: &RoadNetwork, p: DVec2) -> f64 {
    net.segments()
        .map(|(a, b)| segment_point_distance(a, b, p))
        .fold(f64::INFINITY, f64::min)
}
