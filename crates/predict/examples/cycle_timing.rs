//! Wall-clock timing of the planning cycle and its parts: the minimum over repeated runs,
//! which is robust when the machine is shared (criterion's means are not).
//!
//! Run: `cargo run --release -p standoff-predict --example cycle_timing [-- REPEATS
//! [--cycle-only]]` (default 50 repeats). Scenarios: see `benches/common/mod.rs`. With
//! `--cycle-only` it prints only `scenario full_cycle_ms` per line (what
//! `scripts/numpy-cycle/run.py` reads).
//!
//! Each run starts from a fresh clone of the scenario (not timed) and times the phases of
//! one cycle in sequence, so each phase sees the state the previous one left (the plan
//! sees the updated weights). Each column is the minimum over the runs. Also: the build of
//! the index the planner used, on the state after the update, a forced resample on a
//! fresh clone (the cycle resamples only when ESS < N/2) and again on the same predictor,
//! and the cycle with brute-force scoring.

#[path = "../benches/common/mod.rs"]
mod common;

use std::hint::black_box;
use std::time::Instant;

use standoff_predict::{CoverageIndex, Planner, ScoringIndex, SegmentCoverageIndex};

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

/// Milliseconds since `t`, restarting `t`.
fn lap(t: &mut Instant) -> f64 {
    let now = Instant::now();
    let ms = (now - *t).as_secs_f64() * 1e3;
    *t = now;
    ms
}

fn main() {
    let repeats: usize = std::env::args()
        .nth(1)
        .and_then(|a| a.parse().ok())
        .unwrap_or(50);
    if std::env::args().any(|a| a == "--cycle-only") {
        for (name, base) in scenarios() {
            let mut planner = Planner::new();
            let ms = min_ms(&base, repeats, |c| {
                black_box(run_indexed(c, &mut planner));
            });
            println!("{name} {ms:.4}");
        }
        return;
    }
    println!(
        "| scenario | full cycle | predict | update | resample if needed | estimate | plan (sample + index + score + pick) | index, its build | forced resample: fresh, again | brute-force cycle |"
    );
    println!("|---|---|---|---|---|---|---|---|---|---|");
    for (name, base) in scenarios() {
        let mut planner = Planner::new();
        // [predict, update, resample_if_needed, estimate, plan, full]
        let mut best = [f64::INFINITY; 6];
        let mut resampled = false;
        for _ in 0..repeats {
            let mut c = base.clone();
            let start = Instant::now();
            let mut t = start;
            c.pf.predict(1.0, &mut c.rng);
            let predict = lap(&mut t);
            let uav = c.region.uav_pos();
            black_box(c.pf.update(&c.sensor, uav, &c.observation, &mut c.rng));
            let update = lap(&mut t);
            resampled = c.pf.resample_if_needed(&mut c.rng);
            let resample = lap(&mut t);
            black_box(c.pf.estimate());
            let estimate = lap(&mut t);
            black_box(planner.plan(&c.pf, &c.region, M, FOV_M, &mut c.rng));
            let plan = lap(&mut t);
            let full = (t - start).as_secs_f64() * 1e3;
            for (b, x) in best
                .iter_mut()
                .zip([predict, update, resample, estimate, plan, full])
            {
                *b = b.min(x);
            }
        }
        let used = planner.scoring_index();

        // The index build alone, on the state the plan saw.
        let mut after = base.clone();
        after.pf.predict(1.0, &mut after.rng);
        let uav = after.region.uav_pos();
        after
            .pf
            .update(&after.sensor, uav, &after.observation, &mut after.rng);
        after.pf.resample_if_needed(&mut after.rng);
        let (pos, w) = (after.pf.positions(), after.pf.weights());
        let build = match (used, after.pf.road_network(), after.pf.road_positions()) {
            (ScoringIndex::Segments, Some(net), Some(lanes)) => {
                let segments: Vec<_> = net.segments().collect();
                let mut index = SegmentCoverageIndex::default();
                min_ms(&after, repeats, |_| {
                    index.rebuild(pos, w, &segments, |i| net.edge_of(&lanes[i]));
                })
            }
            (ScoringIndex::Grid, ..) => {
                let mut index = CoverageIndex::default();
                min_ms(&after, repeats, |_| {
                    index.rebuild(pos, w, FOV_M, 16.0);
                })
            }
            _ => 0.0,
        };
        let used = match used {
            ScoringIndex::BoundsOnly => "none".to_string(),
            ScoringIndex::Grid => format!("grid {build:.2}"),
            ScoringIndex::Segments => format!("segments {build:.2}"),
        };

        let (mut fresh, mut again) = (f64::INFINITY, f64::INFINITY);
        for _ in 0..repeats {
            let mut c = base.clone();
            let t = Instant::now();
            c.pf.resample(&mut c.rng);
            fresh = fresh.min(t.elapsed().as_secs_f64() * 1e3);
            let t = Instant::now();
            c.pf.resample(&mut c.rng);
            again = again.min(t.elapsed().as_secs_f64() * 1e3);
        }
        let brute = min_ms(&base, 3.min(repeats), |c| {
            black_box(run_brute(c));
        });
        let [predict, update, resample, estimate, plan, full] = best;
        let did = if resampled { "yes" } else { "no" };
        println!(
            "| {name} | {full:.2} ms | {predict:.2} | {update:.2} | {resample:.2} ({did}) | {estimate:.2} | {plan:.2} | {used} | {fresh:.2}, {again:.2} | {brute:.0} ms |"
        );
    }
}
