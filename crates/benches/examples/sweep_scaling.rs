//! Sweep scaling check: `cargo run --release -p standoff-benches --example sweep_scaling --
//! THREADS [REPEATS]` runs the 64-run benchmark sweep REPEATS times (default 50) on a rayon
//! pool of THREADS threads and prints the wall time per sweep. Run it under
//! `/usr/bin/time -f "%U user %S sys %e wall"` with 1 and 2 threads: equal CPU time means
//! the sweep adds no work per thread, so its speed-up is bounded only by the free cores.

use std::path::Path;
use std::time::Instant;

use standoff_benches::scenario_toml;
use standoff_sim::sweep::{Shard, plan_sweep, run_sweep};

fn main() {
    let mut args = std::env::args().skip(1);
    let threads: usize = args.next().and_then(|a| a.parse().ok()).unwrap_or(1);
    let repeats: u32 = args.next().and_then(|a| a.parse().ok()).unwrap_or(50);
    let plan = match plan_sweep(
        &scenario_toml("tlvfg", 600, 64, false),
        Path::new("bench.toml"),
    ) {
        Ok(p) => p,
        Err(e) => {
            eprintln!("error: {e}");
            std::process::exit(2);
        }
    };
    let pool = match rayon::ThreadPoolBuilder::new().num_threads(threads).build() {
        Ok(p) => p,
        Err(e) => {
            eprintln!("error: {e}");
            std::process::exit(1);
        }
    };
    let start = Instant::now();
    let mut runs = 0;
    for _ in 0..repeats {
        runs += pool.install(|| run_sweep(&plan, Shard::WHOLE, &|| {}).len());
    }
    let per_sweep_ms = start.elapsed().as_secs_f64() * 1e3 / f64::from(repeats);
    println!("threads {threads}: {runs} runs, {per_sweep_ms:.3} ms per 64-run sweep");
}
