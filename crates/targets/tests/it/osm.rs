//! The OpenStreetMap extract of Kouvola: counts checked against an independent count from
//! the raw JSON, and an hour of random driving that stays on the roads and obeys one-ways.
//! Data (c) OpenStreetMap contributors, ODbL 1.0.

use std::collections::{BTreeMap, BTreeSet, HashMap};
use std::sync::Arc;

use glam::DVec2;
use serde_json::Value;
use standoff_targets::{LocalProjection, RoadMotion, RoadNetwork, RoadWalker, TargetModel};

use crate::{KOUVOLA_GEOJSON, rng, segment_distance};

/// A vertex as the exact bits of its (lon, lat).
type Vertex = (u64, u64);

/// One way's (lon, lat) vertices and its `oneway` tag.
type RawWay = (Vec<(f64, f64)>, Option<String>);

/// The extract read straight from serde_json.
struct RawWays {
    ways: Vec<RawWay>,
}

impl RawWays {
    fn load() -> Self {
        let doc: Value = serde_json::from_str(KOUVOLA_GEOJSON).unwrap();
        let ways = doc["features"]
            .as_array()
            .unwrap()
            .iter()
            .map(|f| {
                assert_eq!(f["geometry"]["type"], "LineString");
                let coords = f["geometry"]["coordinates"]
                    .as_array()
                    .unwrap()
                    .iter()
                    .map(|c| (c[0].as_f64().unwrap(), c[1].as_f64().unwrap()))
                    .collect();
                (
                    coords,
                    f["properties"]["oneway"].as_str().map(str::to_string),
                )
            })
            .collect();
        Self { ways }
    }

    fn vertex(c: (f64, f64)) -> Vertex {
        (c.0.to_bits(), c.1.to_bits())
    }

    /// Undirected neighbour sets of every vertex.
    fn adjacency(&self) -> BTreeMap<Vertex, BTreeSet<Vertex>> {
        let mut adj: BTreeMap<Vertex, BTreeSet<Vertex>> = BTreeMap::new();
        for (coords, _) in &self.ways {
            for pair in coords.windows(2) {
                let (a, b) = (Self::vertex(pair[0]), Self::vertex(pair[1]));
                if a != b {
                    adj.entry(a).or_default().insert(b);
                    adj.entry(b).or_default().insert(a);
                }
            }
        }
        adj
    }

    /// Vertices shared by two or more ways or visited twice by one.
    fn shared_vertices(&self) -> BTreeSet<Vertex> {
        let mut visits: HashMap<Vertex, usize> = HashMap::new();
        for (coords, _) in &self.ways {
            for &c in coords {
                *visits.entry(Self::vertex(c)).or_default() += 1;
            }
        }
        visits
            .into_iter()
            .filter(|&(_, n)| n >= 2)
            .map(|(v, _)| v)
            .collect()
    }
}

fn components(adj: &BTreeMap<Vertex, BTreeSet<Vertex>>) -> usize {
    let mut seen = BTreeSet::new();
    let mut count = 0;
    for &v in adj.keys() {
        if !seen.insert(v) {
            continue;
        }
        count += 1;
        let mut stack = vec![v];
        while let Some(x) = stack.pop() {
            for &y in &adj[&x] {
                if seen.insert(y) {
                    stack.push(y);
                }
            }
        }
    }
    count
}

#[test]
fn counts_match_an_independent_count_of_the_raw_json() {
    let raw = RawWays::load();
    let adj = raw.adjacency();
    let nodes = adj.len();
    let edges = adj.values().map(BTreeSet::len).sum::<usize>() / 2;
    let intersections = adj.values().filter(|n| n.len() >= 3).count();
    let dead_ends = adj.values().filter(|n| n.len() == 1).count();
    let comps = components(&adj);

    let net = RoadNetwork::from_geojson_str(KOUVOLA_GEOJSON, None).unwrap();
    assert_eq!(net.node_count(), nodes);
    assert_eq!(net.edge_count(), edges);
    assert_eq!(net.intersection_count(), intersections);
    assert_eq!(net.dead_end_count(), dead_ends);
    assert_eq!(net.component_count(), comps);
    // The same numbers, as counted once more by a separate Python script over the file.
    assert_eq!(
        (nodes, edges, intersections, dead_ends, comps),
        (749, 781, 139, 109, 7)
    );
}

#[test]
fn ways_are_split_at_every_shared_vertex() {
    let raw = RawWays::load();
    let adj = raw.adjacency();
    let shared = raw.shared_vertices();
    assert_eq!(shared.len(), 166);
    let net = RoadNetwork::from_geojson_str(KOUVOLA_GEOJSON, None).unwrap();
    let (lon0, lat0) = net.reference().unwrap();
    let proj = LocalProjection::new(lon0, lat0).unwrap();
    // Every shared vertex is one node, joined to all its neighbours in all ways.
    for v in &shared {
        let p = proj.to_local(f64::from_bits(v.0), f64::from_bits(v.1));
        let matches: Vec<usize> = (0..net.node_count())
            .filter(|&i| net.nodes()[i].distance(p) < 1e-6)
            .collect();
        assert_eq!(matches.len(), 1, "vertex {p}");
        assert_eq!(net.node_degree(matches[0]), adj[v].len());
    }
}

#[test]
fn default_reference_is_the_bounding_box_centre() {
    let raw = RawWays::load();
    let all: Vec<(f64, f64)> = raw.ways.iter().flat_map(|w| w.0.iter().copied()).collect();
    let lon = all.iter().map(|c| c.0);
    let lat = all.iter().map(|c| c.1);
    let centre = (
        0.5 * (lon.clone().fold(f64::INFINITY, f64::min) + lon.fold(f64::NEG_INFINITY, f64::max)),
        0.5 * (lat.clone().fold(f64::INFINITY, f64::min) + lat.fold(f64::NEG_INFINITY, f64::max)),
    );
    let net = RoadNetwork::from_geojson_str(KOUVOLA_GEOJSON, None).unwrap();
    assert_eq!(net.reference(), Some(centre));
    // An explicit reference shifts every node by the same vector (to projection accuracy).
    let moved =
        RoadNetwork::from_geojson_str(KOUVOLA_GEOJSON, Some((centre.0 - 0.001, centre.1))).unwrap();
    let shift = moved.nodes()[0] - net.nodes()[0];
    for (a, b) in net.nodes().iter().zip(moved.nodes()) {
        assert!((*b - *a - shift).length() < 1e-6);
    }
}

/// Raw one-way segments in local metres, each in its driving direction.
fn oneway_segments(raw: &RawWays, proj: &LocalProjection) -> Vec<(DVec2, DVec2)> {
    let mut out = Vec::new();
    for (coords, oneway) in &raw.ways {
        let reverse = match oneway.as_deref() {
            Some("yes" | "1" | "true") => false,
            Some("-1") => true,
            _ => continue,
        };
        for pair in coords.windows(2) {
            let (a, b) = (
                proj.to_local(pair[0].0, pair[0].1),
                proj.to_local(pair[1].0, pair[1].1),
            );
            out.push(if reverse { (b, a) } else { (a, b) });
        }
    }
    out
}

/// Drives 8 seeded walkers for an hour each on `net` and checks, against the raw JSON,
/// that they stay on the roads and on their component and never drive against a one-way
/// street. Returns (samples on the inside of one-way segments, runs that ended stuck).
fn drive_an_hour(net: &Arc<RoadNetwork>) -> (usize, usize) {
    let raw = RawWays::load();
    let (lon0, lat0) = net.reference().unwrap();
    let proj = LocalProjection::new(lon0, lat0).unwrap();
    let all_segments: Vec<(DVec2, DVec2)> = raw
        .ways
        .iter()
        .flat_map(|(coords, _)| {
            coords
                .windows(2)
                .map(|p| (proj.to_local(p[0].0, p[0].1), proj.to_local(p[1].0, p[1].1)))
                .collect::<Vec<_>>()
        })
        .collect();
    let oneways = oneway_segments(&raw, &proj);
    assert!(!oneways.is_empty());

    let motion = RoadMotion {
        speed_min_m_s: 5.0,
        speed_max_m_s: 15.0,
        speed_noise_std_m_s: 1.5,
        u_turn_probability: 0.05,
    };
    let mut oneway_samples = 0;
    let mut stuck_runs = 0;
    for seed in 0..8 {
        let mut r = rng(seed);
        let start = DVec2::new(-300.0 + 100.0 * seed as f64, 100.0);
        let mut w = RoadWalker::new(net.clone(), start, motion, &mut r).unwrap();
        let component = net.component_of(&w.position());
        let mut last = w.state().pos;
        for _ in 0..3600 {
            w.advance(1.0, &mut r);
            let s = w.state();
            let d = all_segments
                .iter()
                .map(|&(a, b)| segment_distance(a, b, s.pos))
                .fold(f64::INFINITY, f64::min);
            assert!(d < 1e-9, "seed {seed}: {d} m off the road at {}", s.pos);
            assert_eq!(net.component_of(&w.position()), component);
            // Not faster than the speed limit (the road distance is at least the chord).
            assert!(s.pos.distance(last) <= 15.0 + 1e-9);
            last = s.pos;
            // On the inside of a one-way segment the lane runs in its direction.
            let dir = net.direction(&w.position());
            for &(a, b) in &oneways {
                let inside = segment_distance(a, b, s.pos) < 1e-9
                    && s.pos.distance(a) > 1e-6
                    && s.pos.distance(b) > 1e-6;
                if inside {
                    oneway_samples += 1;
                    assert!(
                        dir.dot(b - a) > 0.0,
                        "seed {seed}: against a one-way at {}",
                        s.pos
                    );
                }
            }
        }
        if net.is_stuck(&w.position()) {
            stuck_runs += 1;
        }
    }
    (oneway_samples, stuck_runs)
}

#[test]
fn an_hour_of_driving_stays_on_the_roads_and_obeys_one_way_streets() {
    let net = Arc::new(RoadNetwork::from_geojson_str(KOUVOLA_GEOJSON, None).unwrap());
    let (oneway_samples, stuck_runs) = drive_an_hour(&net);
    // One-way streets were actually driven. On the full extract some runs end in one of its
    // one-way dead ends (legal: they stop there), but not all of them.
    assert!(oneway_samples > 100, "{oneway_samples}");
    assert!(stuck_runs < 8);
}

#[test]
fn an_hour_on_the_strong_component_never_gets_stuck() {
    let full = RoadNetwork::from_geojson_str(KOUVOLA_GEOJSON, None).unwrap();
    let net = Arc::new(full.largest_strong_component().unwrap());
    let (oneway_samples, stuck_runs) = drive_an_hour(&net);
    assert!(oneway_samples > 100, "{oneway_samples}");
    assert_eq!(stuck_runs, 0);
}

#[test]
fn strong_component_matches_a_naive_count() {
    // Naive strong connectivity from the raw JSON: u and v are strongly connected when each
    // reaches the other along allowed directions (a search per vertex).
    let raw = RawWays::load();
    let mut out: BTreeMap<Vertex, BTreeSet<Vertex>> = BTreeMap::new();
    for (coords, oneway) in &raw.ways {
        for pair in coords.windows(2) {
            let (a, b) = (RawWays::vertex(pair[0]), RawWays::vertex(pair[1]));
            out.entry(a).or_default();
            out.entry(b).or_default();
            match oneway.as_deref() {
                Some("yes") => {
                    out.get_mut(&a).unwrap().insert(b);
                }
                Some("-1") => {
                    out.get_mut(&b).unwrap().insert(a);
                }
                _ => {
                    out.get_mut(&a).unwrap().insert(b);
                    out.get_mut(&b).unwrap().insert(a);
                }
            }
        }
    }
    let reach = |from: Vertex| {
        let mut seen = BTreeSet::from([from]);
        let mut stack = vec![from];
        while let Some(x) = stack.pop() {
            for &y in &out[&x] {
                if seen.insert(y) {
                    stack.push(y);
                }
            }
        }
        seen
    };
    let reach_all: BTreeMap<Vertex, BTreeSet<Vertex>> =
        out.keys().map(|&v| (v, reach(v))).collect();
    let adj = raw.adjacency();
    let mut best: (usize, BTreeSet<Vertex>) = (0, BTreeSet::new());
    for &v in out.keys() {
        let scc: BTreeSet<Vertex> = reach_all[&v]
            .iter()
            .copied()
            .filter(|u| reach_all[u].contains(&v))
            .collect();
        let inside = scc
            .iter()
            .map(|u| adj[u].iter().filter(|w| scc.contains(w)).count())
            .sum::<usize>()
            / 2;
        if inside > best.0 {
            best = (inside, scc);
        }
    }
    let (edges, scc) = best;
    let degree = |u: &Vertex| adj[u].iter().filter(|w| scc.contains(w)).count();
    let intersections = scc.iter().filter(|u| degree(u) >= 3).count();
    let dead_ends = scc.iter().filter(|u| degree(u) == 1).count();

    let core = RoadNetwork::from_geojson_str(KOUVOLA_GEOJSON, None)
        .unwrap()
        .largest_strong_component()
        .unwrap();
    assert_eq!(core.node_count(), scc.len());
    assert_eq!(core.edge_count(), edges);
    assert_eq!(core.intersection_count(), intersections);
    assert_eq!(core.dead_end_count(), dead_ends);
    assert_eq!(core.component_count(), 1);
    // As counted by the separate Python script.
    assert_eq!(
        (scc.len(), edges, intersections, dead_ends),
        (647, 682, 129, 91)
    );
}
