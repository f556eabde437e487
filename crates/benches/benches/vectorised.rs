//! Criterion bench: the Rust loop that `standoff.guidance.command` (the Python package,
//! `crates/python`) is measured against: one `GuidanceLaw::command` per state over 10^6
//! states, the commands stored, as the package's loop does.
//!
//! `vectorised_1e6/<law>`: the states of [`standoff_benches::vectorised::states`], the same
//! ones `crates/python/bench/bench_command.py` times from Python.

// criterion_group!/criterion_main! generate undocumented items.
#![allow(missing_docs)]

use std::hint::black_box;

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use standoff_benches::vectorised::{LAWS, N, fill, law, outputs, states};

fn bench_vectorised(c: &mut Criterion) {
    let inputs = states();
    let mut out = outputs(N);
    let mut group = c.benchmark_group("vectorised_1e6");
    group.sample_size(10);
    group.throughput(Throughput::Elements(N as u64));
    for key in LAWS {
        let Some(command) = law(key) else { continue };
        group.bench_function(key, |b| {
            b.iter(|| fill(&*command, black_box(&inputs), &mut out))
        });
    }
    group.finish();
}

criterion_group!(benches, bench_vectorised);
criterion_main!(benches);
