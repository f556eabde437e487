//! Wall-clock timing of the planning cycle and its parts: the minimum over repeated runs,
//! which is robust when the machine is shared (criterion's means are not).
//!
//! Run: `cargo run --release -p standoff-predict --example cycle_timing [-- REPEATS]`
//! (default 50 repeats). Scenarios: see `benches/common/mod.rs`.

#[path = "../benches/common/mod.rs"]
mod common;

use std::hint::black_box;
use std::time::Instant;

use standoff_predict::{CoverageIndex, Planner};

use common::{Cycle, FOV_M, M, run_brute, run_indexed, scenarios};

/// Minimum wall time (ms) of `f` applied to fresh clones of `base`.
fn min_ms(base: &Cycle, repeats: usize, mut f: impl FnMut(&mut Cycle)) -> f64 {
    let mut best = f64::INFINITY;
    for _ in 0..repeats {
        let mut c = base.clone();
        let t = Instant::now();
        f(&mut c);
        best = best.min(t.elapsed().as_secs_f64() * 1e3);
    }
    best
}

fn main() {
    let repeats: usize = std::env::args()
        .nth(1)
        .and_then(|a| a.parse().ok())
        .unwrap_or(50);
    println!(
        "| scenario | full cycle | predict | update | resample | estimate | plan (sample + index + score + pick) | index build | brute-force cycle |"
    );
    println!("|---|---|---|---|---|---|---|---|---|");
    for (name, base) in scenarios() {
        let mut planner = Planner::new();
        let full = min_ms(&base, repeats, |c| {
            black_box(run_indexed(c, &mut planner));
        });
        let predict = min_ms(&base, repeats, |c| c.pf.predict(1.0, &mut c.rng));
        let update = min_ms(&base, repeats, |c| {
            let uav = c.region.uav_pos();
            black_box(c.pf.update(&c.sensor, uav, &c.observation, &mut c.rng));
        });
        let resample = min_ms(&base, repeats, |c| c.pf.resample(&mut c.rng));
        let estimate = min_ms(&base, repeats, |c| {
            black_box(c.pf.estimate());
        });
        let plan = min_ms(&base, repeats, |c| {
            black_box(planner.plan(&c.pf, &c.region, M, FOV_M, &mut c.rng));
        });
        let mut index = CoverageIndex::default();
        let build = min_ms(&base, repeats, |c| {
            index.rebuild(c.pf.positions(), c.pf.weights(), FOV_M, 16.0);
        });
        let brute = min_ms(&base, 3.min(repeats), |c| {
            black_box(run_brute(c));
        });
        println!(
            "| {name} | {full:.2} ms | {predict:.2} | {update:.2} | {resample:.2} | {estimate:.2} | {plan:.2} | {build:.2} | {brute:.0} ms |"
        );
    }
}
