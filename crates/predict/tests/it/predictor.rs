//! The particle predictor: road particles stay on the roads, negative information moves
//! mass out of an empty field of view, resampling keeps the distribution, re-initialisation
//! when every weight would vanish, determinism by seed, destination choice.

use std::sync::Arc;

use glam::DVec2;
use rand::SeedableRng;
use rand_pcg::Pcg64;
use standoff_predict::coverage_index::brute_force_weight_within;
use standoff_predict::{
    FreeSpaceMotion, Observation, ParticlePredictor, Planner, PredictorConfig, ReachLimits,
    ReachableModel, ReachableRegion, Reinitialisation, ScoringIndex, SensorModel, TargetPrior,
    choose_destination,
};
use standoff_targets::{RoadNetwork, RoadWalker, TargetModel};

use crate::common::{motion, road_distance, street_grid};

fn config(n: usize) -> PredictorConfig {
    PredictorConfig {
        particle_count: n,
        ..PredictorConfig::default()
    }
}

fn prior(pos: DVec2, std: f64) -> TargetPrior {
    TargetPrior {
        pos,
        pos_std_m: std,
        vel: DVec2::ZERO,
        vel_std_m_s: 0.5,
    }
}

/// `n` road particles on `net` with the tests' motion, drawn about `pos` (`std` m per
/// axis) from `rng`.
fn road_particles(
    net: &Arc<RoadNetwork>,
    pos: DVec2,
    std: f64,
    n: usize,
    rng: &mut Pcg64,
) -> ParticlePredictor {
    ParticlePredictor::road(net.clone(), motion(), &prior(pos, std), &config(n), rng).unwrap()
}

fn weight_in(pf: &ParticlePredictor, c: DVec2, r: f64) -> f64 {
    brute_force_weight_within(pf.positions(), pf.weights(), c, r)
}

#[test]
fn road_particles_stay_on_the_roads() {
    let net = street_grid(5, 80.0);
    let mut rng = Pcg64::seed_from_u64(1);
    let mut target =
        RoadWalker::new(net.clone(), DVec2::new(150.0, 165.0), motion(), &mut rng).unwrap();
    let mut pf = road_particles(&net, DVec2::new(150.0, 165.0), 30.0, 2000, &mut rng);
    let sensor = SensorModel::new(60.0, 0.7, 3.0).unwrap();
    let mut reinits = 0;
    for step in 0..120 {
        target.advance(1.0, &mut rng);
        pf.predict(1.0, &mut rng);
        // The UAV alternates between watching the target and looking elsewhere.
        let uav = if step % 20 < 10 {
            target.state().pos
        } else {
            DVec2::new(-200.0, -200.0)
        };
        let obs = sensor.observe(uav, target.state().pos, &mut rng);
        reinits += usize::from(
            pf.update(&sensor, uav, &obs, &mut rng)
                .reinitialised
                .is_some(),
        );
        pf.resample_if_needed(&mut rng);
        let lanes = pf.road_positions().unwrap();
        for (p, lane) in pf.positions().iter().zip(lanes) {
            assert!(
                road_distance(&net, *p) < 1e-9,
                "step {step}: particle {p} off the road"
            );
            assert_eq!(*p, net.point(lane));
        }
    }
    assert!(reinits < 120, "re-initialised every step");
}

#[test]
fn negative_information_moves_mass_out_of_an_empty_fov() {
    let mut rng = Pcg64::seed_from_u64(2);
    let motion = FreeSpaceMotion::new(0.1, 12.0).unwrap();
    let mut pf =
        ParticlePredictor::free_space(motion, &prior(DVec2::ZERO, 30.0), &config(20_000), &mut rng)
            .unwrap();
    let fov_centre = DVec2::new(20.0, 0.0);
    let sensor = SensorModel::new(25.0, 0.7, 2.0).unwrap();
    let before = weight_in(&pf, fov_centre, 25.0);
    assert!(before > 0.1 && before < 0.6, "{before}");
    let mean_before = pf.estimate().mean;
    let report = pf.update(&sensor, fov_centre, &Observation::Miss, &mut rng);
    assert_eq!(report.reinitialised, None);
    // Bayes: inside mass s becomes (1 - P_d) s / ((1 - P_d) s + 1 - s).
    let expected = 0.3 * before / (0.3 * before + 1.0 - before);
    let after = weight_in(&pf, fov_centre, 25.0);
    assert!((after - expected).abs() < 1e-9, "{after} vs {expected}");
    // The mean moves away from the empty field of view.
    let mean_after = pf.estimate().mean;
    assert!(
        mean_after.x < mean_before.x - 1.0,
        "{mean_before} -> {mean_after}"
    );
    // Plain particle counting (eq. 19 without weights) does not see the miss at all.
    let count = pf
        .positions()
        .iter()
        .filter(|p| (**p - fov_centre).length() <= 25.0)
        .count();
    assert!((count as f64 / 20_000.0 - before).abs() < 1e-12);
    // With P_d = 1 the field of view empties completely.
    let certain = SensorModel::new(25.0, 1.0, 2.0).unwrap();
    pf.update(&certain, fov_centre, &Observation::Miss, &mut rng);
    assert_eq!(weight_in(&pf, fov_centre, 25.0), 0.0);
    // Resampling then moves the particles themselves out.
    pf.resample(&mut rng);
    assert!(
        pf.positions()
            .iter()
            .all(|p| (*p - fov_centre).length() > 25.0)
    );
}

#[test]
fn negative_information_on_roads_prefers_the_unseen_branch() {
    // Particles leave a junction on several streets; the UAV watches one street and sees
    // nothing: the mass goes to the others.
    let net = street_grid(3, 100.0);
    let mut rng = Pcg64::seed_from_u64(3);
    let mut pf = road_particles(&net, DVec2::new(100.0, 100.0), 1.0, 5000, &mut rng);
    for _ in 0..4 {
        pf.predict(1.0, &mut rng);
    }
    let east = DVec2::new(140.0, 100.0);
    let sensor = SensorModel::new(30.0, 1.0, 2.0).unwrap();
    let before = weight_in(&pf, east, 30.0);
    assert!(before > 0.1, "{before}");
    pf.update(&sensor, east, &Observation::Miss, &mut rng);
    assert_eq!(weight_in(&pf, east, 30.0), 0.0);
    let est = pf.estimate();
    assert!(est.mean.x < 100.0 + 1e-9, "{}", est.mean);
}

#[test]
fn resampling_keeps_the_distribution() {
    let mut rng = Pcg64::seed_from_u64(4);
    let motion = FreeSpaceMotion::new(0.1, 12.0).unwrap();
    let n = 50_000;
    let mut pf =
        ParticlePredictor::free_space(motion, &prior(DVec2::ZERO, 30.0), &config(n), &mut rng)
            .unwrap();
    // A broad likelihood makes strongly unequal weights.
    let sensor = SensorModel::new(500.0, 1.0, 15.0).unwrap();
    pf.update(
        &sensor,
        DVec2::ZERO,
        &Observation::Detection(DVec2::new(20.0, -10.0)),
        &mut rng,
    );
    assert!(pf.effective_sample_size() < 0.5 * n as f64);
    let before = pf.estimate();
    let discs = [
        (DVec2::new(20.0, -10.0), 10.0),
        (DVec2::new(0.0, 0.0), 20.0),
        (DVec2::new(40.0, 0.0), 15.0),
    ];
    let shares: Vec<f64> = discs.iter().map(|&(c, r)| weight_in(&pf, c, r)).collect();
    assert!(pf.resample_if_needed(&mut rng));
    let after = pf.estimate();
    assert!((after.ess - n as f64).abs() < 1e-6);
    for (&(c, r), &s) in discs.iter().zip(&shares) {
        let now = weight_in(&pf, c, r);
        let tol = 4.0 * (s * (1.0 - s) / n as f64).sqrt() + 1e-9;
        assert!((now - s).abs() < tol, "disc {c} r {r}: {s} -> {now}");
    }
    assert!((after.mean - before.mean).length() < 0.3);
    assert!((after.spread_m - before.spread_m).abs() < 0.3);
}

#[test]
fn reinitialises_when_all_weights_would_vanish() {
    let net = street_grid(4, 100.0);
    let mut rng = Pcg64::seed_from_u64(5);
    let mut pf = road_particles(&net, DVec2::new(0.0, 0.0), 5.0, 1000, &mut rng);
    // A detection 300 m from every particle.
    let sensor = SensorModel::new(80.0, 1.0, 3.0).unwrap();
    let z = DVec2::new(300.0, 200.0);
    let r = pf.update(
        &sensor,
        DVec2::new(300.0, 180.0),
        &Observation::Detection(z),
        &mut rng,
    );
    assert_eq!(r.reinitialised, Some(Reinitialisation::AroundMeasurement));
    let est = pf.estimate();
    assert!((est.mean - z).length() < 5.0, "{}", est.mean);
    assert!(
        pf.positions()
            .iter()
            .all(|&p| road_distance(&net, p) < 1e-9)
    );
    assert!(pf.weights().iter().all(|w| w.is_finite() && *w > 0.0));
    // A certain miss over the whole cloud.
    let wide = SensorModel::new(150.0, 1.0, 3.0).unwrap();
    let r = pf.update(&wide, z, &Observation::Miss, &mut rng);
    assert!(matches!(
        r.reinitialised,
        Some(Reinitialisation::Widened | Reinitialisation::UniformWeights)
    ));
    let total: f64 = pf.weights().iter().sum();
    assert!((total - 1.0).abs() < 1e-9);
    assert!(pf.weights().iter().all(|w| w.is_finite() && *w >= 0.0));
    if r.reinitialised == Some(Reinitialisation::Widened) {
        assert_eq!(weight_in(&pf, z, 150.0), 0.0);
    }
    // A field of view over the whole map: every redrawn particle is in view too.
    let huge = SensorModel::new(1e5, 1.0, 3.0).unwrap();
    let r = pf.update(&huge, z, &Observation::Miss, &mut rng);
    assert_eq!(r.reinitialised, Some(Reinitialisation::UniformWeights));
    assert!((pf.effective_sample_size() - 1000.0).abs() < 1e-6);
}

fn run(seed: u64) -> (Vec<DVec2>, Vec<f64>, Vec<DVec2>) {
    let net = street_grid(5, 80.0);
    let mut rng = Pcg64::seed_from_u64(seed);
    let mut target =
        RoadWalker::new(net.clone(), DVec2::new(160.0, 150.0), motion(), &mut rng).unwrap();
    let mut pf = road_particles(&net, DVec2::new(160.0, 150.0), 10.0, 300, &mut rng);
    let sensor = SensorModel::new(70.0, 0.8, 3.0).unwrap();
    let limits = ReachLimits {
        speed_min_m_s: 10.0,
        speed_max_m_s: 14.0,
        turn_rate_max_rad_s: 0.5,
        min_turn_radius_m: None,
    };
    let mut uav = DVec2::new(100.0, 100.0);
    let mut planner = Planner::new();
    let mut dests = Vec::new();
    for _ in 0..30 {
        target.advance(1.0, &mut rng);
        pf.predict(1.0, &mut rng);
        let obs = sensor.observe(uav, target.state().pos, &mut rng);
        pf.update(&sensor, uav, &obs, &mut rng);
        pf.resample_if_needed(&mut rng);
        let region =
            ReachableRegion::new(uav, 0.3, limits, 1.0, ReachableModel::ConstantTurnRate).unwrap();
        let d = planner
            .plan(&pf, &region, 50, sensor.fov_radius_m, &mut rng)
            .unwrap();
        dests.push(d.pos);
        uav = d.pos;
    }
    (pf.positions().to_vec(), pf.weights().to_vec(), dests)
}

#[test]
fn same_seed_same_result() {
    let a = run(9);
    let b = run(9);
    assert_eq!(a, b);
    let c = run(10);
    assert_ne!(a.2, c.2);
}

#[test]
fn planner_choice_equals_brute_force_choice() {
    let net = street_grid(4, 100.0);
    let mut rng = Pcg64::seed_from_u64(6);
    let mut pf = road_particles(&net, DVec2::new(150.0, 100.0), 20.0, 5000, &mut rng);
    for _ in 0..3 {
        pf.predict(1.0, &mut rng);
    }
    let limits = ReachLimits {
        speed_min_m_s: 10.0,
        speed_max_m_s: 14.0,
        turn_rate_max_rad_s: 0.5,
        min_turn_radius_m: None,
    };
    let fov = 60.0;
    for (k, uav) in [
        DVec2::new(60.0, 40.0),
        DVec2::new(150.0, 20.0),
        DVec2::new(300.0, 300.0),
    ]
    .into_iter()
    .enumerate()
    {
        let region =
            ReachableRegion::new(uav, 1.0, limits, 2.0, ReachableModel::HeadingThenMove).unwrap();
        let mut planner = Planner::new();
        let mut rng_a = Pcg64::seed_from_u64(100 + k as u64);
        let chosen = planner.plan(&pf, &region, 200, fov, &mut rng_a).unwrap();
        // Road particles on a few streets: scored per edge unless the box decides.
        assert_ne!(planner.scoring_index(), ScoringIndex::Grid, "uav {uav}");
        let mut rng_b = Pcg64::seed_from_u64(100 + k as u64);
        let candidates = region.sample(200, &mut rng_b);
        assert_eq!(candidates, planner.candidates());
        let brute = choose_destination(&candidates, uav, |c| {
            brute_force_weight_within(pf.positions(), pf.weights(), c, fov)
        })
        .unwrap();
        if brute.score > 0.0 {
            assert_eq!(chosen.index, brute.index, "uav {uav}");
            assert!((chosen.score - brute.score).abs() < 1e-12);
        } else {
            // Nothing in view from anywhere: the planner heads for the estimate.
            let est = pf.estimate().mean;
            let nearest = candidates
                .iter()
                .map(|c| (*c - est).length())
                .fold(f64::INFINITY, f64::min);
            assert!(((chosen.pos - est).length() - nearest).abs() < 1e-12);
        }
    }
}

#[test]
fn planner_skips_the_index_when_every_view_holds_the_whole_cloud() {
    let net = street_grid(4, 100.0);
    let mut rng = Pcg64::seed_from_u64(7);
    let mut pf = road_particles(&net, DVec2::new(150.0, 100.0), 2.0, 2000, &mut rng);
    pf.predict(1.0, &mut rng);
    let limits = ReachLimits {
        speed_min_m_s: 10.0,
        speed_max_m_s: 14.0,
        turn_rate_max_rad_s: 0.5,
        min_turn_radius_m: None,
    };
    let uav = DVec2::new(140.0, 80.0);
    let region =
        ReachableRegion::new(uav, 0.5, limits, 1.0, ReachableModel::HeadingThenMove).unwrap();
    let mut planner = Planner::new();
    let chosen = planner.plan(&pf, &region, 100, 80.0, &mut rng).unwrap();
    assert!(
        planner.index().is_empty() && planner.segment_index().is_empty(),
        "no index should have been built"
    );
    assert_eq!(planner.scoring_index(), ScoringIndex::BoundsOnly);
    assert_eq!(chosen.score, 1.0);
    // All candidates tie at 1: eq. 20 picks the one nearest the UAV.
    let nearest = planner
        .candidates()
        .iter()
        .map(|c| (*c - uav).length())
        .fold(f64::INFINITY, f64::min);
    assert_eq!(chosen.distance_m, nearest);
    let brute = choose_destination(planner.candidates(), uav, |c| {
        brute_force_weight_within(pf.positions(), pf.weights(), c, 80.0)
    })
    .unwrap();
    assert_eq!(chosen.index, brute.index);
}

#[test]
fn planner_uses_the_grid_for_road_particles_on_many_edges() {
    // A 12 x 12 grid of 50 m blocks (265 edges) and a wide prior: particles on more edges
    // than the per-edge index takes.
    let net = street_grid(12, 50.0);
    let mut rng = Pcg64::seed_from_u64(12);
    let pf = road_particles(&net, DVec2::new(275.0, 275.0), 200.0, 20_000, &mut rng);
    let limits = ReachLimits {
        speed_min_m_s: 10.0,
        speed_max_m_s: 14.0,
        turn_rate_max_rad_s: 0.5,
        min_turn_radius_m: None,
    };
    let uav = DVec2::new(250.0, 250.0);
    let region =
        ReachableRegion::new(uav, 0.3, limits, 1.0, ReachableModel::HeadingThenMove).unwrap();
    let mut planner = Planner::new();
    let chosen = planner.plan(&pf, &region, 100, 80.0, &mut rng).unwrap();
    assert_eq!(planner.scoring_index(), ScoringIndex::Grid);
    let brute = choose_destination(planner.candidates(), uav, |c| {
        brute_force_weight_within(pf.positions(), pf.weights(), c, 80.0)
    })
    .unwrap();
    assert_eq!(chosen.index, brute.index);
    assert!((chosen.score - brute.score).abs() < 1e-12);
}
