//! Nearly constant velocity and reproducibility of every model.

use std::sync::Arc;

use glam::DVec2;
use standoff_targets::{
    ConstantVelocity, NcvParams, NearlyConstantVelocity, RoadMotion, RoadNetwork, RoadWalker,
    Stationary, TargetModel, TargetState, TimedWaypoints, paper,
};

use crate::{CROSSROADS_TOML, rng};

#[test]
fn ncv_stays_under_its_speed_max() {
    // Large noise so that the limit is hit often.
    let params = NcvParams {
        accel_noise_m_s_per_sqrt_s: 2.0,
        ..NcvParams::paper_figure_11()
    };
    let mut hits = 0;
    for seed in 0..50 {
        let mut t = NearlyConstantVelocity::new(params).unwrap();
        let mut r = rng(seed);
        let mut last = t.state().pos;
        for _ in 0..600 {
            t.advance(1.0, &mut r);
            let s = t.state();
            assert!(s.vel.length() <= 12.0 * (1.0 + 1e-12), "{}", s.vel.length());
            // Mean velocity over the step is under the limit too.
            assert!(s.pos.distance(last) <= 12.0 * (1.0 + 1e-12));
            last = s.pos;
            if s.vel.length() > 12.0 * (1.0 - 1e-9) {
                hits += 1;
            }
        }
    }
    // The clamp was exercised.
    assert!(hits > 100, "{hits}");
}

#[test]
fn ncv_with_paper_noise_stays_near_its_heading() {
    // With the paper's 0.1 noise the velocity wanders by 0.1 sqrt(t) m/s per axis: after
    // 100 s that is 1 m/s, so the speed stays within 5 +- 5 sigma.
    let mut t = NearlyConstantVelocity::new(NcvParams::paper_figure_11()).unwrap();
    let mut r = rng(11);
    for _ in 0..100 {
        t.advance(1.0, &mut r);
    }
    let dv = t.state().vel - 5.0 * DVec2::new(1.0, -1.0).normalize();
    assert!(dv.length() < 5.0 * 1.0 * 2f64.sqrt(), "{dv}");
}

fn trajectory(model: &mut dyn TargetModel, seed: u64) -> Vec<TargetState> {
    let mut r = rng(seed);
    (0..300)
        .map(|_| {
            model.advance(1.0, &mut r);
            model.state()
        })
        .collect()
}

fn models() -> Vec<Box<dyn TargetModel>> {
    let net = Arc::new(RoadNetwork::from_toml_str(CROSSROADS_TOML).unwrap());
    let motion = RoadMotion {
        speed_min_m_s: 3.0,
        speed_max_m_s: 12.0,
        speed_noise_std_m_s: 1.0,
        u_turn_probability: 0.3,
    };
    vec![
        Box::new(Stationary::new(DVec2::new(1.0, 2.0)).unwrap()),
        Box::new(ConstantVelocity::new(DVec2::ZERO, 5.0, 0.3).unwrap()),
        Box::new(NearlyConstantVelocity::new(NcvParams::paper_figure_11()).unwrap()),
        Box::new(
            TimedWaypoints::new(paper::FIGURE_11_WAYPOINTS, paper::FIGURE_11_TIMES_S).unwrap(),
        ),
        Box::new(
            standoff_targets::SpeedWaypoints::new(
                paper::FIGURE_11_WAYPOINTS,
                paper::FIGURE_11_SPEEDS_M_S,
            )
            .unwrap(),
        ),
        Box::new(RoadWalker::new(net, DVec2::new(0.0, -90.0), motion, &mut rng(99)).unwrap()),
    ]
}

#[test]
fn every_model_is_reproducible_by_seed() {
    let (a, b) = (models(), models());
    for (mut a, mut b) in a.into_iter().zip(b) {
        let ta = trajectory(a.as_mut(), 5);
        let tb = trajectory(b.as_mut(), 5);
        assert_eq!(ta, tb, "{a:?}");
    }
}

#[test]
fn random_models_depend_on_the_seed() {
    let mut a = models();
    let mut b = models();
    // NCV (index 2) and the road walker (index 5) are random.
    for i in [2, 5] {
        assert_ne!(trajectory(a[i].as_mut(), 1), trajectory(b[i].as_mut(), 2));
    }
}

#[test]
fn road_walker_start_is_reproducible_by_seed() {
    let net = Arc::new(RoadNetwork::from_toml_str(CROSSROADS_TOML).unwrap());
    let motion = RoadMotion {
        speed_min_m_s: 3.0,
        speed_max_m_s: 12.0,
        speed_noise_std_m_s: 1.0,
        u_turn_probability: 0.3,
    };
    let start = |seed| {
        let w =
            RoadWalker::new(net.clone(), DVec2::new(0.0, -50.0), motion, &mut rng(seed)).unwrap();
        (w.position(), w.base_speed_m_s())
    };
    assert_eq!(start(3), start(3));
    // Both directions occur over seeds.
    let dirs: std::collections::HashSet<_> = (0..20).map(|s| start(s).0.lane()).collect();
    assert_eq!(dirs.len(), 2);
}
