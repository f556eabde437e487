//! Steps that cross many short edges at once.

use glam::DVec2;
use standoff_targets::{RoadEdge, RoadNetwork};

use crate::rng;

/// A 500 m straight two-way road cut into 1000 pieces of 0.5 m.
fn fine_line() -> RoadNetwork {
    let nodes = (0..=1000)
        .map(|i| DVec2::new(0.5 * i as f64, 0.0))
        .collect();
    let edges: Vec<_> = (0..1000)
        .map(|i| RoadEdge {
            from: i,
            to: i + 1,
            oneway: false,
        })
        .collect();
    RoadNetwork::new(nodes, &edges).unwrap()
}

/// Where a target ends after driving `s` m from x = 0 eastwards, bouncing at both ends.
fn bounce(s: f64) -> f64 {
    let m = s.rem_euclid(1000.0);
    if m <= 500.0 { m } else { 1000.0 - m }
}

#[test]
fn long_steps_cross_many_edges_and_bounce_at_dead_ends() {
    let net = fine_line();
    let mut r = rng(1);
    let mut pos = net.closest_towards(DVec2::new(0.0, 0.0), DVec2::X);
    let step = 37.3;
    for k in 1..=200 {
        let driven = net.advance(&mut pos, step, 0.0, &mut r);
        assert_eq!(driven, step);
        let x = net.point(&pos).x;
        approx::assert_abs_diff_eq!(x, bounce(k as f64 * step), epsilon = 1e-9);
        assert_eq!(net.point(&pos).y, 0.0);
    }
    // One step longer than the whole road, twice over.
    let mut pos = net.closest_towards(DVec2::new(0.0, 0.0), DVec2::X);
    net.advance(&mut pos, 1234.5, 0.0, &mut r);
    approx::assert_abs_diff_eq!(net.point(&pos).x, bounce(1234.5), epsilon = 1e-9);
}
