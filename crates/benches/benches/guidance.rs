//! Criterion bench: one guidance-law evaluation of LVFG, TVFG, T+LVFG, NPFG and L1.
//!
//! `command/<law>` is one full [`GuidanceLaw::command`] (field, wind triangle, speed) on a
//! fixed input outside the circle; `command_spread/<law>` averages it over 1024 inputs
//! spread around the target (every branch); `field/<law>` is the vector field alone.
//! `plus/<case>` is one `tlvfg-plus` command averaged over the 150 states of its steady
//! pattern ([`plus_inputs`]): the fig13 5 m/s target with the receding-horizon plan (P15)
//! and with the (P14) start alone, and a hold in 13 m/s wind; `*_with_scratch` the same
//! through `TangentLyapunovPlus::command_with` (the horizon's working memory reused);
//! `*_guarded` with the cruise speed told, as the sim does (P16).

// criterion_group!/criterion_main! generate undocumented items.
#![allow(missing_docs)]

use std::hint::black_box;

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use glam::DVec2;
use standoff_benches::{LAWS, fixed_guidance_input, guidance_inputs, law, plus_inputs};
use standoff_guidance::{
    GuidanceLaw, HorizonScratch, InfeasibleOrbit, OrbitDirection, TangentLyapunovPlus,
};

fn bench_guidance(c: &mut Criterion) {
    let inputs = guidance_inputs(1024);
    let fixed = fixed_guidance_input();
    let mut group = c.benchmark_group("command");
    for key in LAWS {
        let l = law(key);
        group.bench_function(key, |b| b.iter(|| l.command(black_box(&fixed))));
    }
    group.finish();

    let mut group = c.benchmark_group("command_spread");
    group.throughput(Throughput::Elements(inputs.len() as u64));
    for key in LAWS {
        let l = law(key);
        group.bench_function(key, |b| {
            b.iter(|| {
                let mut sum = 0.0;
                for input in black_box(&inputs) {
                    sum += l.command(input).heading_rad;
                }
                sum
            })
        });
    }
    group.finish();

    let mut group = c.benchmark_group("field");
    for key in LAWS {
        let l = law(key);
        let p = DVec2::new(250.0, -120.0);
        group.bench_function(key, |b| b.iter(|| l.field(black_box(p))));
    }
    group.finish();

    let target = 5.0 * DVec2::from_angle(18f64.to_radians());
    let orbit = plus_inputs(target, DVec2::ZERO);
    let hold = plus_inputs(DVec2::ZERO, DVec2::new(13.0, 0.0));
    // The same states commanded at 50 Hz (dt 0.02 s): the plan on its full-turn grid
    // (`plan_dt_s`, 0.5 s here, 24 samples instead of 12).
    let orbit_50hz: Vec<_> = orbit
        .iter()
        .map(|(input, x)| {
            let mut i = *input;
            i.dt_s = 0.02;
            (i, *x)
        })
        .collect();
    let plus = TangentLyapunovPlus::new(30.0, OrbitDirection::Ccw);
    let p14 = plus.with_infeasible_orbit(InfeasibleOrbit::TurnLimited);
    // (P16): told the cruise speed, as the sim tells it, the law also flies T+LVFG at 10
    // airspeeds over the horizon against its own command.
    let guarded = plus.with_cruise_speed(14.0);
    let mut group = c.benchmark_group("plus");
    for (name, law, inputs) in [
        ("receding_orbit", plus, &orbit),
        ("receding_orbit_50hz", plus, &orbit_50hz),
        ("receding_orbit_guarded", guarded, &orbit),
        ("receding_orbit_50hz_guarded", guarded, &orbit_50hz),
        ("turn_limited_orbit", p14, &orbit),
        ("receding_hold", plus, &hold),
        ("plain_hold", p14, &hold),
    ] {
        group.throughput(Throughput::Elements(inputs.len() as u64));
        group.bench_function(name, |b| {
            b.iter(|| {
                let mut sum = 0.0;
                for (input, _) in black_box(inputs) {
                    sum += law.command(input).heading_rad;
                }
                sum
            })
        });
    }
    // The receding horizon with its working memory from the caller (flight code's way,
    // 2 KB of stack): the same commands.
    for (name, inputs) in [
        ("receding_orbit_with_scratch", &orbit),
        ("receding_hold_with_scratch", &hold),
    ] {
        let mut scratch = Box::new(HorizonScratch::new());
        group.throughput(Throughput::Elements(inputs.len() as u64));
        group.bench_function(name, |b| {
            b.iter(|| {
                let mut sum = 0.0;
                for (input, _) in black_box(inputs) {
                    sum += plus.command_with(input, &mut scratch).heading_rad;
                }
                sum
            })
        });
    }
    group.finish();
}

criterion_group!(benches, bench_guidance);
criterion_main!(benches);
