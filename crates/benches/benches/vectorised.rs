//! Criterion bench: the Rust loop that `standoff.guidance.command` (the Python package,
//! `crates/python`) is measured against: one `GuidanceLaw::command` per state over 10^6
//! states, the commands stored, as the package's loop does.
//!
//! `vectorised_1e6/<law>`: the states of [`states`] (a 1000 x 1000 grid of positions
//! within 300 m of the target, headings spread over the circle, 14 m/s, wind 2 m/s toward
//! -45 deg, target at rest, 1 s step), the same ones `crates/python/bench/bench_command.py`
//! times from Python; L1 forgets its previous `eta` before each state, as the package does.

// criterion_group!/criterion_main! generate undocumented items.
#![allow(missing_docs)]

use std::hint::black_box;

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use glam::DVec2;
use standoff_guidance::{
    GuidanceCommand, GuidanceInput, GuidanceLaw, L1, Lvfg, Npfg, OrbitDirection, TPlusLvfg, Tvfg,
    UavLimits, UavState,
};

const N: usize = 1_000_000;

/// The benchmark's states (see the module docs).
fn states() -> Vec<GuidanceInput> {
    let limits = UavLimits::constant_speed(14.0, 30f64.to_radians());
    let wind = DVec2::new(2.0_f64.sqrt(), -(2.0_f64.sqrt()));
    (0..N)
        .map(|i| {
            let (gx, gy) = ((i % 1000) as f64, (i / 1000) as f64);
            let rel = DVec2::new(-300.0 + 600.0 * gx / 999.0, -300.0 + 600.0 * gy / 999.0);
            let heading =
                (i as f64 * 0.618_034).fract() * std::f64::consts::TAU - std::f64::consts::PI;
            GuidanceInput {
                rel_pos: rel,
                target_vel: DVec2::ZERO,
                wind_vel: wind,
                uav: UavState::new(rel, heading, 14.0),
                limits,
                dt_s: 1.0,
            }
        })
        .collect()
}

/// The commands of `law` for every state, into `out` (headings, speeds, flags, modes).
fn fill(
    law: &dyn Fn(&GuidanceInput) -> GuidanceCommand,
    inputs: &[GuidanceInput],
    out: &mut (Vec<f64>, Vec<f64>, Vec<u8>, Vec<u8>),
) {
    for (i, input) in inputs.iter().enumerate() {
        let c = law(input);
        out.0[i] = c.heading_rad;
        out.1[i] = c.speed_m_s;
        out.2[i] = u8::from(c.feasible);
        out.3[i] = u8::from(c.mode != standoff_guidance::GuidanceMode::Nominal);
    }
}

fn bench_vectorised(c: &mut Criterion) {
    let inputs = states();
    let r = 30.0;
    let dir = OrbitDirection::Ccw;
    let laws: Vec<(&str, Box<dyn GuidanceLaw>)> = vec![
        ("lvfg", Box::new(Lvfg::new(r, dir))),
        ("tvfg", Box::new(Tvfg::new(r, dir))),
        ("tlvfg", Box::new(TPlusLvfg::new(r, dir))),
        ("npfg", Box::new(Npfg::new(r, dir, 14.0))),
    ];
    let l1 = L1::new(r, dir);
    let mut out = (vec![0.0; N], vec![0.0; N], vec![0u8; N], vec![0u8; N]);
    let mut group = c.benchmark_group("vectorised_1e6");
    group.sample_size(10);
    group.throughput(Throughput::Elements(N as u64));
    for (name, law) in &laws {
        group.bench_function(*name, |b| {
            b.iter(|| fill(&|i| law.command(i), black_box(&inputs), &mut out))
        });
    }
    group.bench_function("l1", |b| {
        b.iter(|| {
            fill(
                &|i| {
                    l1.reset();
                    l1.command(i)
                },
                black_box(&inputs),
                &mut out,
            )
        })
    });
    group.finish();
}

criterion_group!(benches, bench_vectorised);
criterion_main!(benches);
