//! Criterion bench: a Monte Carlo sweep of 64 runs of the 600-step benchmark scenario on
//! 1 and 2 threads (rayon pools of that size); the speed-up is the ratio of the two.

// criterion_group!/criterion_main! generate undocumented items.
#![allow(missing_docs)]

use std::hint::black_box;
use std::path::Path;

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use rayon::prelude::*;
use standoff_benches::scenario_toml;

const RUNS: u64 = 64;

fn bench_sweep(c: &mut Criterion) {
    let text = scenario_toml("tlvfg", 600, RUNS, false);
    let scenario = standoff_sim::parse_scenario(&text, Path::new("bench.toml"))
        .expect("the bench scenario is valid");
    let mut group = c.benchmark_group("sweep_64x600");
    group.throughput(Throughput::Elements(RUNS));
    group.sample_size(20);
    for threads in [1usize, 2] {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .expect("a rayon pool");
        group.bench_function(format!("threads_{threads}"), |b| {
            b.iter(|| {
                pool.install(|| {
                    (0..RUNS)
                        .into_par_iter()
                        .map(|seed| {
                            let s = black_box(&scenario).clone().with_seed(seed);
                            standoff_sim::run(&s).summary.steps
                        })
                        .sum::<u64>()
                })
            })
        });
    }
    group.finish();
}

criterion_group!(benches, bench_sweep);
criterion_main!(benches);
