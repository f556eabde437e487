//! Criterion bench: one guidance-law evaluation of LVFG, TVFG and T+LVFG.
//!
//! `command/<law>` is one full [`GuidanceLaw::command`] (field, wind triangle, speed) on a
//! fixed input outside the circle; `command_spread/<law>` averages it over 1024 inputs
//! spread around the target (every branch); `field/<law>` is the vector field alone.

// criterion_group!/criterion_main! generate undocumented items.
#![allow(missing_docs)]

use std::hint::black_box;

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use glam::DVec2;
use standoff_benches::{LAWS, fixed_guidance_input, guidance_inputs, law};
use standoff_guidance::GuidanceLaw;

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
}

criterion_group!(benches, bench_guidance);
criterion_main!(benches);
