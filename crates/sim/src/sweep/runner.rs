//! [`run_sweep`]: the runs of one shard in parallel, collected in run order.

#[cfg(feature = "parallel")]
use rayon::prelude::*;

use super::columns::run_cells;
use super::manifest::Manifest;
use super::plan::SweepPlan;
use super::results::{RunRow, SweepResults};
use super::shard::Shard;
use crate::run;

/// Runs the runs of `shard` in parallel (rayon's global pool; one after the other without
/// the `parallel` feature) and collects them in run order, calling `on_run_done` after each
/// run (from any thread). The result does not depend on the number of threads.
pub fn run_sweep(plan: &SweepPlan, shard: Shard, on_run_done: &(dyn Fn() + Sync)) -> SweepResults {
    let n_seeds = plan.seeds.len();
    let total = plan.total_runs();
    let indices = 0..shard.run_count(total);
    #[cfg(feature = "parallel")]
    let indices = indices.into_par_iter();
    let rows: Vec<RunRow> = indices
        .map(|j| {
            let r = shard.run(j);
            let point = r / n_seeds;
            let seed = plan.seeds.get(r % n_seeds).unwrap_or_default();
            let p = &plan.points[point as usize];
            let result = run(&p.scenario.clone().with_seed(seed));
            let (flags, metrics) = run_cells(&result.summary);
            on_run_done();
            RunRow {
                run: r,
                point,
                values: p.values.clone(),
                seed,
                flags,
                metrics,
            }
        })
        .collect();
    SweepResults {
        manifest: Manifest {
            scenario: plan.name.clone(),
            fingerprint: plan.fingerprint.clone(),
            total_runs: total,
            grid_points: plan.grid_points(),
            seeds: n_seeds,
            shard: shard.index(),
            shards: shard.count(),
            shard_runs: shard.run_count(total),
            keys: plan.keys.clone(),
            flag_columns: plan.columns.flags.clone(),
            metric_columns: plan.columns.metrics.clone(),
        },
        rows,
    }
}
