//! Scenarios shared by the planning-cycle bench and the `cycle_timing` example: one full
//! planning cycle (predict, update, resample, estimate, sample and score M candidates,
//! pick) with N = 10^5 particles and M = 10^3 candidates.
//!
//! - `road_tracking`: a target driving on a 7 x 7 street grid (100 m blocks), tracked for
//!   five cycles (detections, sigma = 3 m), the UAV 40 m from it: the whole cloud is in view
//!   of every candidate (80 m field of view).
//! - `road_edge_of_view`: the same cloud with the UAV placed so that the field-of-view
//!   boundary of the candidates runs through the cloud (the expensive case for exact
//!   counting), and a miss (negative information) as the observation.
//! - `road_junction_edge`: the hard case. Particles leave a junction on all four streets
//!   (two seconds of prediction, no update yet); the UAV, 80 m south of the junction, sees
//!   nothing (a miss), and the candidates' field-of-view boundaries cross the streets, where
//!   the particles lie densely on lines: many particles near the boundary need exact tests.
//! - `free_space`: nearly-constant-velocity particles after five detections.

#![allow(dead_code)]

use std::f64::consts::FRAC_PI_2;
use std::sync::Arc;

use glam::DVec2;
use rand::SeedableRng;
use rand_pcg::Pcg64;
use standoff_predict::coverage_index::brute_force_weight_within;
use standoff_predict::{
    CoverageIndex, FreeSpaceMotion, Observation, ParticlePredictor, Planner, PredictorConfig,
    ReachLimits, ReachableModel, ReachableRegion, SensorModel, TargetPrior, choose_destination,
};
use standoff_targets::{
    NcvParams, NearlyConstantVelocity, RoadMotion, RoadNetwork, RoadWalker, TargetModel,
};

#[path = "../../tests/it/grid.rs"]
mod grid;

/// Particles.
pub const N: usize = 100_000;
/// Candidates.
pub const M: usize = 1_000;
/// Field-of-view radius, m.
pub const FOV_M: f64 = 80.0;

/// Everything one cycle needs, cloned per iteration.
#[derive(Clone)]
pub struct Cycle {
    pub pf: ParticlePredictor,
    pub sensor: SensorModel,
    pub region: ReachableRegion,
    pub observation: Observation,
    pub rng: Pcg64,
}

/// A 7 x 7 grid of two-way streets, 100 m blocks.
pub fn grid_network() -> Arc<RoadNetwork> {
    let (nodes, edges) = grid::grid(7, 100.0);
    Arc::new(RoadNetwork::new(nodes, &edges).expect("valid grid"))
}

fn region_at(uav_pos: DVec2, heading_rad: f64) -> ReachableRegion {
    let limits = ReachLimits {
        speed_min_m_s: 10.0,
        speed_max_m_s: 14.0,
        turn_rate_max_rad_s: 30f64.to_radians(),
        min_turn_radius_m: None,
    };
    ReachableRegion::new(
        uav_pos,
        heading_rad,
        limits,
        1.0,
        ReachableModel::HeadingThenMove,
    )
    .expect("valid region")
}

/// Tracks a road target for five cycles; returns the cycle state and the target position.
pub fn road_cycle(edge_of_view: bool) -> Cycle {
    let net = grid_network();
    let motion = RoadMotion {
        speed_min_m_s: 5.0,
        speed_max_m_s: 15.0,
        speed_noise_std_m_s: 1.0,
        u_turn_probability: 0.05,
    };
    let mut rng = Pcg64::seed_from_u64(2026);
    let start = DVec2::new(290.0, 300.0);
    let mut target = RoadWalker::new(net.clone(), start, motion, &mut rng).expect("walker");
    let prior = TargetPrior {
        pos: start,
        pos_std_m: 10.0,
        vel: DVec2::ZERO,
        vel_std_m_s: 0.0,
    };
    let config = PredictorConfig {
        particle_count: N,
        ..PredictorConfig::default()
    };
    let mut pf = ParticlePredictor::road(net, motion, &prior, &config, &mut rng).expect("pf");
    let sensor = SensorModel::new(FOV_M, 1.0, 3.0).expect("sensor");
    for _ in 0..5 {
        target.advance(1.0, &mut rng);
        pf.predict(1.0, &mut rng);
        let t = target.state().pos;
        let uav = t - DVec2::new(0.0, 40.0);
        let obs = sensor.observe(uav, t, &mut rng);
        pf.update(&sensor, uav, &obs, &mut rng);
        pf.resample_if_needed(&mut rng);
    }
    target.advance(1.0, &mut rng);
    let t = target.state().pos;
    let est = pf.estimate().mean;
    let (uav, observation) = if edge_of_view {
        // Candidates lie 10-14 m ahead (north-east): put the UAV so that they are about
        // FOV_M from the cloud, the boundary through it.
        let uav = est - DVec2::new(0.0, FOV_M + 12.0);
        (uav, Observation::Miss)
    } else {
        let uav = t - DVec2::new(0.0, 40.0);
        (uav, sensor.observe(uav, t, &mut rng))
    };
    Cycle {
        pf,
        sensor,
        region: region_at(uav, FRAC_PI_2),
        observation,
        rng,
    }
}

/// Particles spreading from a junction, the UAV south of it with a miss.
pub fn junction_cycle() -> Cycle {
    let net = grid_network();
    let motion = RoadMotion {
        speed_min_m_s: 5.0,
        speed_max_m_s: 15.0,
        speed_noise_std_m_s: 1.0,
        u_turn_probability: 0.05,
    };
    let mut rng = Pcg64::seed_from_u64(7);
    let prior = TargetPrior {
        pos: DVec2::new(300.0, 300.0),
        pos_std_m: 5.0,
        vel: DVec2::ZERO,
        vel_std_m_s: 0.0,
    };
    let config = PredictorConfig {
        particle_count: N,
        ..PredictorConfig::default()
    };
    let mut pf = ParticlePredictor::road(net, motion, &prior, &config, &mut rng).expect("pf");
    pf.predict(1.0, &mut rng);
    let sensor = SensorModel::new(FOV_M, 1.0, 3.0).expect("sensor");
    let uav = DVec2::new(300.0 - 0.3 * 80.0, 300.0 - 80.0);
    Cycle {
        pf,
        sensor,
        region: region_at(uav, 1.2),
        observation: Observation::Miss,
        rng,
    }
}

/// Nearly-constant-velocity particles after five detections.
pub fn free_cycle() -> Cycle {
    let params = NcvParams::paper_figure_11();
    let mut target = NearlyConstantVelocity::new(params).expect("ncv");
    let mut rng = Pcg64::seed_from_u64(11);
    let prior = TargetPrior {
        pos: params.pos,
        pos_std_m: 10.0,
        vel: target.state().vel,
        vel_std_m_s: 1.0,
    };
    let config = PredictorConfig {
        particle_count: N,
        ..PredictorConfig::default()
    };
    let motion = FreeSpaceMotion::from_ncv(&params).expect("motion");
    let mut pf = ParticlePredictor::free_space(motion, &prior, &config, &mut rng).expect("pf");
    let sensor = SensorModel::new(FOV_M, 1.0, 3.0).expect("sensor");
    for _ in 0..5 {
        target.advance(1.0, &mut rng);
        pf.predict(1.0, &mut rng);
        let t = target.state().pos;
        let uav = t - DVec2::new(0.0, 40.0);
        let obs = sensor.observe(uav, t, &mut rng);
        pf.update(&sensor, uav, &obs, &mut rng);
        pf.resample_if_needed(&mut rng);
    }
    target.advance(1.0, &mut rng);
    let t = target.state().pos;
    let uav = t - DVec2::new(0.0, 40.0);
    let observation = sensor.observe(uav, t, &mut rng);
    Cycle {
        pf,
        sensor,
        region: region_at(uav, FRAC_PI_2),
        observation,
        rng,
    }
}

/// One full cycle with the coverage index.
pub fn run_indexed(c: &mut Cycle, planner: &mut Planner) -> DVec2 {
    c.pf.predict(1.0, &mut c.rng);
    let uav = c.region.uav_pos();
    c.pf.update(&c.sensor, uav, &c.observation, &mut c.rng);
    c.pf.resample_if_needed(&mut c.rng);
    let _estimate = c.pf.estimate();
    planner
        .plan(&c.pf, &c.region, M, c.sensor.fov_radius_m, &mut c.rng)
        .expect("candidates")
        .pos
}

/// The same cycle scoring every candidate by brute force (N x M).
pub fn run_brute(c: &mut Cycle) -> DVec2 {
    c.pf.predict(1.0, &mut c.rng);
    let uav = c.region.uav_pos();
    c.pf.update(&c.sensor, uav, &c.observation, &mut c.rng);
    c.pf.resample_if_needed(&mut c.rng);
    let _estimate = c.pf.estimate();
    let candidates = c.region.sample(M, &mut c.rng);
    let (pos, w) = (c.pf.positions(), c.pf.weights());
    let r = c.sensor.fov_radius_m;
    choose_destination(&candidates, uav, |cand| {
        brute_force_weight_within(pos, w, cand, r)
    })
    .expect("candidates")
    .pos
}

/// Prints what the scenario looks like (once, outside the measurements).
pub fn describe(name: &str, base: &Cycle) {
    let mut c = base.clone();
    let mut planner = Planner::new();
    let dest = run_indexed(&mut c, &mut planner);
    let mut b = base.clone();
    let dest_brute = run_brute(&mut b);
    let index = CoverageIndex::build(c.pf.positions(), c.pf.weights(), FOV_M);
    let scores: Vec<f64> = planner
        .candidates()
        .iter()
        .map(|&cand| index.fraction_within(cand, FOV_M))
        .collect();
    let min = scores.iter().copied().fold(1.0, f64::min);
    let max = scores.iter().copied().fold(0.0, f64::max);
    let est = c.pf.estimate();
    let (cell, nx, ny) = index.grid();
    let cell = format!("{cell:.3}");
    eprintln!(
        "{name}: N = {}, M = {M}, spread {:.1} m, ESS {:.0}, candidate scores {min:.3}..{max:.3}, \
         planner index {:?} (grid would be {nx} x {ny} of {cell} m), same pick as brute force: {}",
        c.pf.len(),
        est.spread_m,
        est.ess,
        planner.scoring_index(),
        dest == dest_brute
    );
}

/// The four scenarios, named.
pub fn scenarios() -> [(&'static str, Cycle); 4] {
    [
        ("road_tracking", road_cycle(false)),
        ("road_edge_of_view", road_cycle(true)),
        ("road_junction_edge", junction_cycle()),
        ("free_space", free_cycle()),
    ]
}
