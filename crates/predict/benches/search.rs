//! Criterion bench of one planning cycle of the search for a lost road target: the paper's
//! one-cycle choice (the cloud predicted to the end of the cycle, M candidates scored, as
//! standoff-sim's tracker does it) against the horizon search (`HorizonSearch::plan`), at
//! the paper's sizes (N = 100 particles, M = 50) and at N = 10^5, M = 10^3.
//!
//! The cloud: 100 m street grid (`common::grid_network`), particles spread for 20 s from a
//! junction without a detection, the UAV 150 m away.
//!
//! `*_full` adds what the simulator's tracker does every cycle before planning: predict by
//! 1 s, a missed look, resampling if needed, the estimate (and the modes for the horizon
//! search).
//!
//! `*_joint_team3` is the joint choice of a team of three (eq. J1-J2, issue 22's bar: at
//! most 1.5x the single-UAV plan per UAV): the three members' plans in order, each given
//! the paths the members before it chose; `*_joint2` is the last member's plan alone (two
//! teammates' views, the dearest).
//!
//! Run: `cargo bench -p standoff-predict --bench search`

// criterion_group!/criterion_main! generate undocumented items.
#![allow(missing_docs)]

mod common;

use std::hint::black_box;

use criterion::{BatchSize, Criterion, criterion_group, criterion_main};
use glam::DVec2;
use rand::SeedableRng;
use rand_pcg::Pcg64;
use standoff_predict::{
    HorizonSearch, Modes, Observation, ParticlePredictor, Planner, PredictorConfig, ReachLimits,
    ReachableModel, ReachableRegion, SearchSettings, SearchUav, SensorModel, TargetPrior,
    TeammateView,
};
use standoff_targets::RoadMotion;

use common::grid_network;

/// A cloud of `n` road particles spread for 20 s from the junction at (300, 300) m.
fn lost_cloud(n: usize) -> (ParticlePredictor, Pcg64) {
    let motion = RoadMotion {
        speed_min_m_s: 4.0,
        speed_max_m_s: 10.0,
        speed_noise_std_m_s: 0.5,
        u_turn_probability: 0.05,
    };
    let mut rng = Pcg64::seed_from_u64(16);
    let prior = TargetPrior {
        pos: DVec2::new(300.0, 300.0),
        pos_std_m: 10.0,
        vel: DVec2::ZERO,
        vel_std_m_s: 0.0,
    };
    let config = PredictorConfig {
        particle_count: n,
        ..PredictorConfig::default()
    };
    let mut pf =
        ParticlePredictor::road(grid_network(), motion, &prior, &config, &mut rng).expect("pf");
    for _ in 0..20 {
        pf.predict(1.0, &mut rng);
    }
    (pf, rng)
}

fn bench(crit: &mut Criterion) {
    let uav_pos = DVec2::new(150.0, 150.0);
    let heading = 0.0;
    let sensor = SensorModel::new(50.0, 1.0, 2.0).expect("sensor");
    let limits = ReachLimits {
        speed_min_m_s: 10.0,
        speed_max_m_s: 20.0,
        turn_rate_max_rad_s: 30f64.to_radians(),
        min_turn_radius_m: None,
    };
    let region = ReachableRegion::new(
        uav_pos,
        heading,
        limits,
        1.0,
        ReachableModel::HeadingThenMove,
    )
    .expect("region");
    let uav = SearchUav {
        pos: uav_pos,
        heading_rad: heading,
        speed_max_m_s: 20.0,
        turn_rate_max_rad_s: 30f64.to_radians(),
        wind_vel: DVec2::new(3.0, -4.0),
        fov_radius_m: 50.0,
        detection_probability: 1.0,
    };
    let mut group = crit.benchmark_group("search_cycle");
    for (n, m) in [(100usize, 50usize), (100_000, 1_000)] {
        let (pf, rng) = lost_cloud(n);
        group.sample_size(if n > 1000 { 20 } else { 100 });
        let mut planner = Planner::new();
        let mut ahead = pf.clone();
        group.bench_function(format!("n{n}_m{m}/one_cycle"), |b| {
            b.iter_batched_ref(
                || rng.clone(),
                |rng| {
                    ahead.clone_from(&pf);
                    ahead.predict(1.0, rng);
                    black_box(planner.plan(&ahead, &region, m, sensor.fov_radius_m, rng))
                },
                BatchSize::SmallInput,
            )
        });
        let mut search = HorizonSearch::new(SearchSettings::default());
        group.bench_function(format!("n{n}_m{m}/horizon"), |b| {
            b.iter_batched_ref(
                || rng.clone(),
                |rng| black_box(search.plan(&pf, &uav, rng)),
                BatchSize::SmallInput,
            )
        });
        // A team of three 150 m apart around the cloud, planning in order.
        let team = [
            uav,
            SearchUav {
                pos: DVec2::new(450.0, 150.0),
                heading_rad: 2.0,
                ..uav
            },
            SearchUav {
                pos: DVec2::new(300.0, 450.0),
                heading_rad: -1.5,
                ..uav
            },
        ];
        let mut searches = [search.clone(), search.clone(), search.clone()];
        let mut paths: [Vec<DVec2>; 3] = Default::default();
        {
            let mut r = rng.clone();
            for (m, s) in searches.iter_mut().enumerate() {
                let views: Vec<TeammateView<'_>> = paths[..m].iter().map(|p| view(p)).collect();
                s.plan_joint(&pf, &team[m], &views, &mut r);
                paths[m] = s.path().to_vec();
            }
        }
        group.bench_function(format!("n{n}_m{m}/horizon_joint_team3"), |b| {
            b.iter_batched_ref(
                || rng.clone(),
                |rng| {
                    for (k, s) in searches.iter_mut().enumerate() {
                        let views: Vec<TeammateView<'_>> =
                            paths[..k].iter().map(|p| view(p)).collect();
                        black_box(s.plan_joint(&pf, &team[k], &views, rng));
                    }
                },
                BatchSize::SmallInput,
            )
        });
        let two = [view(&paths[0]), view(&paths[1])];
        let mut last = searches[2].clone();
        group.bench_function(format!("n{n}_m{m}/horizon_joint2"), |b| {
            b.iter_batched_ref(
                || rng.clone(),
                |rng| black_box(last.plan_joint(&pf, &team[2], &two, rng)),
                BatchSize::SmallInput,
            )
        });
        // The whole cycle as standoff-sim's tracker runs it: predict by 1 s, a miss, resample
        // if needed, the estimate (and, for the horizon search, the modes), then the plan.
        let look = |pf: &mut ParticlePredictor, rng: &mut Pcg64| {
            pf.predict(1.0, rng);
            pf.update(&sensor, uav_pos, &Observation::Miss, rng);
            pf.resample_if_needed(rng);
            pf.estimate()
        };
        group.bench_function(format!("n{n}_m{m}/one_cycle_full"), |b| {
            b.iter_batched_ref(
                || (pf.clone(), rng.clone()),
                |(cloud, rng)| {
                    black_box(look(cloud, rng));
                    ahead.clone_from(cloud);
                    ahead.predict(1.0, rng);
                    black_box(planner.plan(&ahead, &region, m, sensor.fov_radius_m, rng))
                },
                BatchSize::LargeInput,
            )
        });
        let mut modes = Modes::new();
        group.bench_function(format!("n{n}_m{m}/horizon_full"), |b| {
            b.iter_batched_ref(
                || (pf.clone(), rng.clone()),
                |(cloud, rng)| {
                    black_box(look(cloud, rng));
                    cloud.modes_into(25.0, &mut modes);
                    black_box(modes.main());
                    black_box(search.plan(cloud, &uav, rng))
                },
                BatchSize::LargeInput,
            )
        });
    }
    group.finish();
}

/// A teammate's view along `centres` with a sure 50 m sensor.
fn view(centres: &[DVec2]) -> TeammateView<'_> {
    TeammateView {
        centres,
        fov_radius_m: 50.0,
        detection_probability: 1.0,
    }
}

criterion_group!(benches, bench);
criterion_main!(benches);
