//! Criterion bench: one simulator step, the guidance-only simulator and a whole 600-step
//! scenario.
//!
//! - `guidance_only/<law>`: 600 steps of `law.command` + `UavState::step`
//!   ([`fly_guidance_only`]); throughput in UAV steps per second.
//! - `step/<law>`: one such step.
//! - `scenario_600/<law>`: [`standoff_sim::run`] of the 600-step benchmark scenario (sensor,
//!   metrics, moving target, wind, every sample recorded), parsed once outside the loop;
//!   throughput in UAV steps per second.
//! - `tracking_fig14/particles_<n>`: [`standoff_sim::run`] of `scenarios/fig14-kouvola.toml`
//!   (a road target on the Kouvola map tracked through the particle predictor, 300 steps,
//!   a planning cycle every step, 50 candidates) with its 100 particles and with 10^4.
//! - `obstacles_fig15a/<wind>`: [`standoff_sim::run`] of `scenarios/fig15a.toml` (three
//!   no-fly circles, 300 steps, the exact planner every step and the obstacle guard every
//!   sample) in calm air, where the guard never overrides, and as `fig15a-wind3` (3 m/s
//!   toward 90 deg), where it does.

// criterion_group!/criterion_main! generate undocumented items.
#![allow(missing_docs)]

use std::hint::black_box;
use std::path::{Path, PathBuf};

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use standoff_benches::{LAWS, fly_guidance_only, law, limits, scenario_toml, start_state};

fn bench_simulator(c: &mut Criterion) {
    let lim = limits();
    let mut group = c.benchmark_group("guidance_only");
    group.throughput(Throughput::Elements(600));
    for key in LAWS {
        let l = law(key);
        group.bench_function(key, |b| {
            b.iter(|| fly_guidance_only(&*l, black_box(start_state()), &lim, 600))
        });
    }
    group.finish();

    let mut group = c.benchmark_group("step");
    for key in LAWS {
        let l = law(key);
        group.bench_function(key, |b| {
            b.iter(|| fly_guidance_only(&*l, black_box(start_state()), &lim, 1))
        });
    }
    group.finish();

    let mut group = c.benchmark_group("scenario_600");
    group.throughput(Throughput::Elements(600));
    for key in LAWS {
        let text = scenario_toml(key, 600, 1, false);
        let scenario = standoff_sim::parse_scenario(&text, Path::new("bench.toml"))
            .expect("the bench scenario is valid");
        group.bench_function(key, |b| b.iter(|| standoff_sim::run(black_box(&scenario))));
    }
    group.finish();

    let (path, text) = shipped("fig14-kouvola");
    let mut group = c.benchmark_group("tracking_fig14");
    group.sample_size(20);
    group.throughput(Throughput::Elements(300));
    for particles in [100, 10_000] {
        let text = text.replace("particles = 100\n", &format!("particles = {particles}\n"));
        let scenario =
            standoff_sim::parse_scenario(&text, &path).expect("the fig14 scenario is valid");
        assert_eq!(scenario.predictor().map(|p| p.particles), Some(particles));
        group.bench_function(format!("particles_{particles}"), |b| {
            b.iter(|| standoff_sim::run(black_box(&scenario)))
        });
    }
    group.finish();

    let mut group = c.benchmark_group("obstacles_fig15a");
    group.sample_size(20);
    group.throughput(Throughput::Elements(300));
    for (name, file) in [("calm", "fig15a"), ("wind3_toward90", "fig15a-wind3")] {
        let (path, text) = shipped(file);
        let scenario = standoff_sim::parse_scenario(&text, &path).expect("the scenario is valid");
        group.bench_function(name, |b| b.iter(|| standoff_sim::run(black_box(&scenario))));
    }
    group.finish();
}

/// The path and text of `scenarios/<name>.toml`.
fn shipped(name: &str) -> (PathBuf, String) {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../scenarios")
        .join(format!("{name}.toml"));
    let text = std::fs::read_to_string(&path)
        .unwrap_or_else(|e| panic!("scenarios/{name}.toml is not readable: {e}"));
    (path, text)
}

criterion_group!(benches, bench_simulator);
criterion_main!(benches);
