//! Criterion bench of the road predictor alone: `ParticlePredictor::predict` of road
//! particles by one second, reported in particle-steps per second (criterion's
//! "elements"). A particle-step is one particle's speed draw, drive along the lanes
//! (branching, U-turns) and point.
//!
//! Run: `cargo bench -p standoff-predict --bench road_predictor`
//!
//! Cases: the 7 x 7 street grid of the planning-cycle bench (100 m blocks; 5-15 m/s, so
//! about one particle in ten reaches a junction each step), with the cloud of one target
//! (prior std 10 m) at N = 10^3, 10^5 and 10^6, and a cloud spread over the whole grid
//! (prior std 300 m) at N = 10^5. The predictor keeps predicting between iterations
//! (the particles drive on, as in a run); nothing is cloned in the timed loop.

// criterion_group!/criterion_main! generate undocumented items.
#![allow(missing_docs)]

mod common;

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use glam::DVec2;
use rand::SeedableRng;
use rand_pcg::Pcg64;
use standoff_predict::{ParticlePredictor, PredictorConfig, TargetPrior};
use standoff_targets::RoadMotion;

fn predictor(n: usize, pos_std_m: f64) -> (ParticlePredictor, Pcg64) {
    let motion = RoadMotion {
        speed_min_m_s: 5.0,
        speed_max_m_s: 15.0,
        speed_noise_std_m_s: 1.0,
        u_turn_probability: 0.05,
    };
    let prior = TargetPrior {
        pos: DVec2::new(290.0, 300.0),
        pos_std_m,
        vel: DVec2::ZERO,
        vel_std_m_s: 0.0,
    };
    let config = PredictorConfig {
        particle_count: n,
        ..PredictorConfig::default()
    };
    let mut rng = Pcg64::seed_from_u64(22);
    let pf = ParticlePredictor::road(common::grid_network(), motion, &prior, &config, &mut rng)
        .expect("valid predictor");
    (pf, rng)
}

fn bench(crit: &mut Criterion) {
    let mut group = crit.benchmark_group("road_predictor");
    for (name, n, std) in [
        ("grid7_n1000", 1_000, 10.0),
        ("grid7_n100000", 100_000, 10.0),
        ("grid7_n100000_spread", 100_000, 300.0),
        ("grid7_n1000000", 1_000_000, 10.0),
    ] {
        let (mut pf, mut rng) = predictor(n, std);
        group.throughput(Throughput::Elements(n as u64));
        if n >= 1_000_000 {
            group.sample_size(20);
        }
        group.bench_function(name, |b| b.iter(|| pf.predict(1.0, &mut rng)));
    }
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
