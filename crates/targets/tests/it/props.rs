//! Properties over arbitrary input: no panic, no NaN, positions always on the roads.

use std::sync::Arc;

use glam::DVec2;
use proptest::prelude::*;
use standoff_targets::{
    ConstantVelocity, NcvParams, NearlyConstantVelocity, RoadMotion, RoadNetwork, RoadWalker,
    TargetModel, TimedWaypoints, paper,
};

use crate::{CROSSROADS_TOML, rng, segment_distance};

/// Any f64, weighted towards the awkward ones.
fn any_f64() -> impl Strategy<Value = f64> {
    prop_oneof![
        Just(f64::NAN),
        Just(f64::INFINITY),
        Just(f64::NEG_INFINITY),
        Just(0.0),
        Just(f64::MAX),
        Just(f64::MIN_POSITIVE),
        -1e6..1e6f64,
        any::<f64>(),
    ]
}

fn crossroads() -> Arc<RoadNetwork> {
    Arc::new(RoadNetwork::from_toml_str(CROSSROADS_TOML).unwrap())
}

fn on_crossroads(net: &RoadNetwork, p: DVec2) -> bool {
    net.segments()
        .any(|(a, b)| segment_distance(a, b, p) < 1e-9)
}

proptest! {
    #[test]
    fn road_advance_never_leaves_the_roads(
        x in -1e4..1e4f64,
        y in -1e4..1e4f64,
        steps in prop::collection::vec((any_f64(), any_f64()), 1..20),
        seed in any::<u64>(),
    ) {
        let net = crossroads();
        let mut r = rng(seed);
        let mut pos = net.closest(DVec2::new(x, y));
        for (distance, u) in steps {
            // Bound the work of huge distances: they cap at the lane-change limit anyway.
            let distance = if distance.abs() > 1e5 { distance.signum() * 1e5 } else { distance };
            let driven = net.advance(&mut pos, distance, u, &mut r);
            prop_assert!(driven.is_finite() && driven >= 0.0);
            let p = net.point(&pos);
            prop_assert!(p.is_finite());
            prop_assert!(on_crossroads(&net, p), "{p}");
        }
    }

    #[test]
    fn walker_state_is_always_finite(
        dts in prop::collection::vec(any_f64(), 1..30),
        seed in any::<u64>(),
    ) {
        let motion = RoadMotion {
            speed_min_m_s: 0.0,
            speed_max_m_s: 30.0,
            speed_noise_std_m_s: 5.0,
            u_turn_probability: 0.5,
        };
        let net = crossroads();
        let mut r = rng(seed);
        let mut w = RoadWalker::new(net.clone(), DVec2::new(10.0, 10.0), motion, &mut r).unwrap();
        for dt in dts {
            let dt = if dt.abs() > 1e4 { dt.signum() * 1e4 } else { dt };
            w.advance(dt, &mut r);
            let s = w.state();
            prop_assert!(s.pos.is_finite() && s.vel.is_finite());
            prop_assert!(s.vel.length() <= 30.0 + 1e-9);
            prop_assert!(on_crossroads(&net, s.pos));
        }
    }

    #[test]
    fn free_models_stay_finite(dts in prop::collection::vec(any_f64(), 1..30), seed in any::<u64>()) {
        let mut r = rng(seed);
        let mut models: Vec<Box<dyn TargetModel>> = vec![
            Box::new(ConstantVelocity::new(DVec2::new(1.0, 2.0), 12.0, 0.4).unwrap()),
            Box::new(NearlyConstantVelocity::new(NcvParams::paper_figure_11()).unwrap()),
            Box::new(TimedWaypoints::new(paper::FIGURE_11_WAYPOINTS, paper::FIGURE_11_TIMES_S).unwrap()),
        ];
        for dt in dts {
            for m in models.iter_mut() {
                m.advance(dt, &mut r);
                let s = m.state();
                prop_assert!(s.pos.is_finite() && s.vel.is_finite(), "{m:?}");
            }
        }
        prop_assert!(models[1].state().vel.length() <= 12.0 * (1.0 + 1e-12));
    }

    #[test]
    fn timed_waypoints_state_at_any_time_is_on_the_polyline(t in any_f64()) {
        let pts = paper::FIGURE_11_WAYPOINTS;
        let target = TimedWaypoints::new(pts, paper::FIGURE_11_TIMES_S).unwrap();
        let p = target.state_at(t).pos;
        prop_assert!(p.is_finite());
        prop_assert!(pts.windows(2).any(|w| segment_distance(w[0], w[1], p) < 1e-9));
    }

    #[test]
    fn geojson_loader_never_panics(text in ".{0,200}") {
        let _ = RoadNetwork::from_geojson_str(&text, None);
        let _ = RoadNetwork::from_toml_str(&text);
    }
}

proptest! {
    #[test]
    fn closest_is_the_nearest_road_point(x in -1500.0..1500.0f64, y in -1500.0..1500.0f64) {
        let net = kouvola();
        let p = DVec2::new(x, y);
        let brute = net
            .segments()
            .map(|(a, b)| segment_distance(a, b, p))
            .fold(f64::INFINITY, f64::min);
        let found = net.point(&net.closest(p)).distance(p);
        prop_assert!((found - brute).abs() < 1e-9, "{found} vs {brute}");
    }
}

fn kouvola() -> &'static RoadNetwork {
    static NET: std::sync::OnceLock<RoadNetwork> = std::sync::OnceLock::new();
    NET.get_or_init(|| RoadNetwork::from_geojson_str(crate::KOUVOLA_GEOJSON, None).unwrap())
}
