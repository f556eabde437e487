//! The hand-made map: counts by hand, positions on edges, branch and U-turn frequencies.

use std::sync::Arc;

use glam::DVec2;
use standoff_targets::{RoadMotion, RoadNetwork, RoadWalker, TargetModel};

use crate::{CROSSROADS_TOML, rng, segment_distance, within_3_sigma};

fn net() -> RoadNetwork {
    RoadNetwork::from_toml_str(CROSSROADS_TOML).unwrap()
}

/// The map's straight segments, written out by hand from the picture in the file.
fn segments_by_hand() -> Vec<(DVec2, DVec2)> {
    let d = DVec2::new;
    vec![
        (d(0.0, 0.0), d(0.0, 100.0)),
        (d(0.0, 0.0), d(100.0, 0.0)),
        (d(0.0, 0.0), d(0.0, -100.0)),
        (d(0.0, 0.0), d(-100.0, 0.0)),
        (d(0.0, 100.0), d(100.0, 100.0)),
        (d(100.0, 100.0), d(100.0, 0.0)),
        (d(100.0, 0.0), d(200.0, 0.0)),
        (d(500.0, 500.0), d(600.0, 500.0)),
    ]
}

#[test]
fn counts_match_the_hand_count() {
    let net = net();
    assert_eq!(net.node_count(), 9);
    assert_eq!(net.edge_count(), 8);
    assert_eq!(net.lane_count(), 13);
    assert_eq!(net.oneway_count(), 3);
    assert_eq!(net.intersection_count(), 2);
    assert_eq!(net.dead_end_count(), 5);
    assert_eq!(net.component_count(), 2);
    approx::assert_abs_diff_eq!(net.total_length_m(), 800.0, epsilon = 1e-9);
    let c = net.node_by_name("c").unwrap();
    let e = net.node_by_name("e").unwrap();
    assert_eq!((net.node_degree(c), net.node_degree(e)), (4, 3));
    assert_ne!(
        net.node_component(c),
        net.node_component(net.node_by_name("i").unwrap())
    );
    // The plotting iterator yields exactly the hand-made segments.
    let mut got: Vec<_> = net.segments().collect();
    let key = |s: &(DVec2, DVec2)| {
        let (a, b) = if (s.0.x, s.0.y) <= (s.1.x, s.1.y) {
            (s.0, s.1)
        } else {
            (s.1, s.0)
        };
        [a.x, a.y, b.x, b.y].map(|v| (v * 1e6).round() as i64)
    };
    let mut want = segments_by_hand();
    got.sort_by_key(key);
    want.sort_by_key(key);
    assert_eq!(
        got.iter().map(key).collect::<Vec<_>>(),
        want.iter().map(key).collect::<Vec<_>>()
    );
}

#[test]
fn strong_component_drops_the_one_way_dead_end_and_the_island() {
    let core = net().largest_strong_component().unwrap();
    // c, n, (100,100), e, s, p: w is reachable but cannot be left, i-j is unreachable.
    assert_eq!(core.node_count(), 6);
    assert_eq!(core.edge_count(), 6);
    assert_eq!(core.lane_count(), 10);
    assert_eq!(core.intersection_count(), 2);
    assert_eq!(core.dead_end_count(), 2);
    assert_eq!(core.component_count(), 1);
    assert_eq!(core.oneway_count(), 2);
    assert!(core.node_by_name("w").is_none() && core.node_by_name("i").is_none());
    assert_eq!(core.node_degree(core.node_by_name("c").unwrap()), 3);
}

fn motion(u_turn_probability: f64) -> RoadMotion {
    RoadMotion {
        speed_min_m_s: 4.0,
        speed_max_m_s: 16.0,
        speed_noise_std_m_s: 2.0,
        u_turn_probability,
    }
}

#[test]
fn every_sampled_position_lies_on_an_edge_over_10k_runs() {
    let net = Arc::new(net());
    let segments = segments_by_hand();
    let mut worst: f64 = 0.0;
    for seed in 0..10_000u64 {
        let mut r = rng(seed);
        // Start anywhere on the main component.
        let start = DVec2::new(
            (seed % 37) as f64 * 8.0 - 110.0,
            (seed % 29) as f64 * 8.0 - 110.0,
        );
        let mut w = RoadWalker::new(net.clone(), start, motion(0.2), &mut r).unwrap();
        for _ in 0..40 {
            w.advance(1.0, &mut r);
            let p = w.state().pos;
            let d = segments
                .iter()
                .map(|&(a, b)| segment_distance(a, b, p))
                .fold(f64::INFINITY, f64::min);
            worst = worst.max(d);
        }
    }
    assert!(worst < 1e-9, "worst distance to the roads: {worst} m");
}

/// Drives from `start` (heading `dir`) exactly `to_node_m + 5` m and reports the lane
/// taken after the node, as (from, to) node names.
fn outcome(
    net: &RoadNetwork,
    start: DVec2,
    dir: DVec2,
    to_node_m: f64,
    u: f64,
    seed: u64,
) -> (String, String) {
    let mut pos = net.closest_towards(start, dir);
    net.advance(&mut pos, to_node_m + 5.0, u, &mut rng(seed));
    let (a, b) = net.lane_nodes(&pos);
    let name = |i: usize| {
        ["c", "n", "e", "s", "w", "p", "i", "j"]
            .into_iter()
            .find(|n| net.node_by_name(n) == Some(i))
            .unwrap_or("q")
            .to_string()
    };
    (name(a), name(b))
}

fn frequencies(
    start: DVec2,
    dir: DVec2,
    to_node_m: f64,
    u: f64,
) -> std::collections::HashMap<(String, String), usize> {
    let net = net();
    let mut counts = std::collections::HashMap::new();
    for seed in 0..10_000 {
        *counts
            .entry(outcome(&net, start, dir, to_node_m, u, seed))
            .or_insert(0) += 1;
    }
    counts
}

fn key(a: &str, b: &str) -> (String, String) {
    (a.to_string(), b.to_string())
}

#[test]
fn four_way_branches_equally_and_u_turns_with_its_probability() {
    let n = 10_000;
    let u = 0.2;
    // From 30 m south of c, driving north: 30 m to c.
    let counts = frequencies(DVec2::new(0.0, -30.0), DVec2::Y, 30.0, u);
    assert_eq!(counts.values().sum::<usize>(), n);
    assert_eq!(counts.len(), 4, "{counts:?}");
    let uturn = counts[&key("c", "s")];
    assert!(within_3_sigma(uturn, n, u), "U-turns {uturn}");
    for branch in ["n", "e", "w"] {
        let k = counts[&key("c", branch)];
        assert!(within_3_sigma(k, n, (1.0 - u) / 3.0), "to {branch}: {k}");
    }
}

#[test]
fn three_way_without_u_turns_branches_equally() {
    let n = 10_000;
    let counts = frequencies(DVec2::new(0.0, -30.0), DVec2::Y, 30.0, 0.0);
    assert_eq!(counts.len(), 3, "{counts:?}");
    for branch in ["n", "e", "w"] {
        let k = counts[&key("c", branch)];
        assert!(within_3_sigma(k, n, 1.0 / 3.0), "to {branch}: {k}");
    }
}

#[test]
fn arriving_on_a_one_way_street_never_u_turns() {
    let n = 10_000;
    // On the one-way piece (100,100) -> e, 40 m before e; u = 0.5 must have no effect.
    let counts = frequencies(DVec2::new(100.0, 40.0), -DVec2::Y, 40.0, 0.5);
    assert_eq!(counts.len(), 2, "{counts:?}");
    for branch in ["c", "p"] {
        let k = counts[&key("e", branch)];
        assert!(within_3_sigma(k, n, 0.5), "to {branch}: {k}");
    }
}

#[test]
fn one_way_streets_in_are_not_taken_out() {
    let n = 10_000;
    let u = 0.3;
    // From c east towards e: e -> (100,100) is one-way the other way, so only p or a U-turn.
    let counts = frequencies(DVec2::new(60.0, 0.0), DVec2::X, 40.0, u);
    assert_eq!(counts.len(), 2, "{counts:?}");
    assert!(within_3_sigma(counts[&key("e", "c")], n, u));
    assert!(within_3_sigma(counts[&key("e", "p")], n, 1.0 - u));
}

#[test]
fn dead_end_turns_around_and_one_way_dead_end_stops() {
    let net = net();
    let mut r = rng(0);
    // Towards s (a two-way dead end) from 20 m north of it: back north 30 m later.
    let mut pos = net.closest_towards(DVec2::new(0.0, -80.0), -DVec2::Y);
    assert_eq!(net.advance(&mut pos, 50.0, 0.9, &mut r), 50.0);
    approx::assert_abs_diff_eq!(net.point(&pos).y, -70.0, epsilon = 1e-9);
    assert_eq!(net.direction(&pos), DVec2::Y);
    // Towards w (one-way dead end): stops at w after 20 m and stays.
    let mut pos = net.closest_towards(DVec2::new(-80.0, 0.0), -DVec2::X);
    let driven = net.advance(&mut pos, 50.0, 0.9, &mut r);
    approx::assert_abs_diff_eq!(driven, 20.0, epsilon = 1e-9);
    assert!(net.is_stuck(&pos));
    assert_eq!(net.point(&pos), DVec2::new(-100.0, 0.0));
}

#[test]
fn a_walker_never_leaves_its_component() {
    let net = Arc::new(net());
    for seed in 0..200 {
        let mut r = rng(seed);
        let mut w =
            RoadWalker::new(net.clone(), DVec2::new(550.0, 510.0), motion(0.5), &mut r).unwrap();
        for _ in 0..100 {
            w.advance(2.0, &mut r);
            let p = w.state().pos;
            assert!(segment_distance(DVec2::new(500.0, 500.0), DVec2::new(600.0, 500.0), p) < 1e-9);
        }
    }
}
