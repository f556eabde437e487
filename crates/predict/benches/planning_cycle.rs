//! Criterion bench of one full planning cycle (predict, update, resample, sample and score
//! M candidates, pick) with N = 10^5 particles and M = 10^3 candidates, against the same
//! cycle with brute-force N x M scoring. Scenarios: see `common/mod.rs`.
//!
//! Run: `cargo bench -p standoff-predict --bench planning_cycle`
//!
//! Each measured iteration starts from a clone of the same state (the clone is not timed).

// criterion_group!/criterion_main! generate undocumented items.
#![allow(missing_docs)]

mod common;

use std::hint::black_box;

use criterion::{BatchSize, Criterion, criterion_group, criterion_main};
use standoff_predict::Planner;

use common::{M, describe, run_brute, run_indexed, scenarios};

fn bench(crit: &mut Criterion) {
    let scenarios = scenarios();
    let mut group = crit.benchmark_group("planning_cycle");
    group.sample_size(30);
    for (name, base) in &scenarios {
        describe(name, base);
        let mut planner = Planner::new();
        group.bench_function(format!("{name}/indexed"), |b| {
            b.iter_batched_ref(
                || base.clone(),
                |c| black_box(run_indexed(c, &mut planner)),
                BatchSize::LargeInput,
            )
        });
    }
    group.finish();

    // The parts of one road_tracking cycle, to show where the time goes.
    let base = &scenarios[0].1;
    let mut parts = crit.benchmark_group("planning_cycle_parts");
    parts.sample_size(30);
    parts.bench_function("road_tracking/predict", |b| {
        b.iter_batched_ref(
            || base.clone(),
            |c| c.pf.predict(1.0, &mut c.rng),
            BatchSize::LargeInput,
        )
    });
    parts.bench_function("road_tracking/update_resample_estimate", |b| {
        b.iter_batched_ref(
            || base.clone(),
            |c| {
                let uav = c.region.uav_pos();
                c.pf.update(&c.sensor, uav, &c.observation, &mut c.rng);
                c.pf.resample_if_needed(&mut c.rng);
                black_box(c.pf.estimate())
            },
            BatchSize::LargeInput,
        )
    });
    let mut planner = Planner::new();
    parts.bench_function("road_edge_of_view/plan", |b| {
        let edge = &scenarios[1].1;
        b.iter_batched_ref(
            || edge.clone(),
            |c| black_box(planner.plan(&c.pf, &c.region, M, c.sensor.fov_radius_m, &mut c.rng)),
            BatchSize::LargeInput,
        )
    });
    parts.bench_function("road_junction_edge/update_plan", |b| {
        let junction = &scenarios[2].1;
        b.iter_batched_ref(
            || junction.clone(),
            |c| {
                let uav = c.region.uav_pos();
                c.pf.update(&c.sensor, uav, &c.observation, &mut c.rng);
                black_box(planner.plan(&c.pf, &c.region, M, c.sensor.fov_radius_m, &mut c.rng))
            },
            BatchSize::LargeInput,
        )
    });
    parts.bench_function("road_tracking/plan", |b| {
        b.iter_batched_ref(
            || base.clone(),
            |c| black_box(planner.plan(&c.pf, &c.region, M, c.sensor.fov_radius_m, &mut c.rng)),
            BatchSize::LargeInput,
        )
    });
    parts.finish();

    let mut brute = crit.benchmark_group("planning_cycle_brute_force");
    brute.sample_size(10);
    for (name, base) in &scenarios {
        brute.bench_function(format!("{name}/brute_force"), |b| {
            b.iter_batched_ref(
                || base.clone(),
                |c| black_box(run_brute(c)),
                BatchSize::LargeInput,
            )
        });
    }
    brute.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
