//! Criterion bench: a Monte Carlo sweep ([`standoff_sim::sweep::run_sweep`]) of 64 runs
//! (64 seeds) of the 600-step benchmark scenario on 1 and 2 threads (rayon pools of that
//! size); the speed-up is the ratio of the two.

// criterion_group!/criterion_main! generate undocumented items.
#![allow(missing_docs)]

use std::hint::black_box;
use std::path::Path;

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use standoff_benches::scenario_toml;
use standoff_sim::sweep::{Shard, plan_sweep, run_sweep};

const RUNS: u64 = 64;

fn bench_sweep(c: &mut Criterion) {
    let text = scenario_toml("tlvfg", 600, RUNS, false);
    let plan = plan_sweep(&text, Path::new("bench.toml")).expect("the bench sweep is valid");
    assert_eq!(plan.total_runs(), RUNS);
    let mut group = c.benchmark_group("sweep_64x600");
    group.throughput(Throughput::Elements(RUNS));
    group.sample_size(20);
    for threads in [1usize, 2] {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .expect("a rayon pool");
        group.bench_function(format!("threads_{threads}"), |b| {
            b.iter(|| pool.install(|| run_sweep(black_box(&plan), Shard::WHOLE, &|| {}).len()))
        });
    }
    group.finish();
}

criterion_group!(benches, bench_sweep);
criterion_main!(benches);
