//! Monte Carlo sweeps: the `[sweep]` grid of a scenario, its runs in a fixed order,
//! `runs.csv` / `stats.csv` / `sweep.json`, shards and their merge.
//!
//! # The `[sweep]` table
//!
//! ```toml
//! [sweep]
//! seeds = 10                          # or a list: seeds = [1, 5, 9]
//! "uavs[0].speed_m_s" = [12.0, 14.0]  # any scenario key, by dotted path
//! "wind.speed_m_s" = [0.0, 2.0, 13.0]
//! ```
//!
//! Every key other than `seeds` is a dotted path to a scenario key (`name[i]` indexes an
//! array of tables) and lists its values. The grid is every combination of the values: keys
//! in sorted order, the first key varying slowest. `seeds = N` runs seeds `s, s + 1, ...,
//! s + N - 1` where `s` is the scenario's `sim.seed`; a list runs exactly those seeds; no
//! `seeds` runs the scenario's seed alone. Run `r` is grid point `r / n_seeds` with seed
//! number `r % n_seeds`.
//!
//! Each grid point's values are written into the parsed TOML document before validation,
//! so every key is sweepable (a missing table on the path is created) and every value is
//! validated as in a scenario file; [`plan_sweep`] checks every point before anything runs.
//!
//! # Outputs
//!
//! - `runs.csv`: `run,point,<swept keys...>,seed,<flags...>,<metrics...>`, one row per run
//!   in run order. Flag columns are the names of every [`crate::Flag`]
//!   (`standoff_radius_below_turn_radius`, `wind_at_or_above_airspeed`,
//!   `orbit_infeasible`, `obstacle_unavoidable`), `1` when the run's summary lists the flag
//!   for that UAV, else `0`.
//!   Metric columns are the [`crate::Metrics`] field names (alphabetical). Both are prefixed
//!   `<uav name>.` when the scenario has several UAVs; a null metric is an empty cell;
//!   numbers use Rust's shortest round-trip format.
//! - `stats.csv`: `point,<swept keys...>,metric,n,mean,std,ci95_low,ci95_high`, one row
//!   per grid point and flag or metric column: `n` non-null values, their mean (for a flag:
//!   the share of runs that raised it), sample standard deviation (`n - 1`) and the 95 %
//!   Student-t interval of the mean (`mean -/+ t(0.975, n - 1) std / sqrt(n)`); cells that
//!   need more values than there are (`std` and the interval with `n < 2`, everything with
//!   `n = 0`) are empty. Written only for a complete sweep.
//! - `sweep.json`: the manifest (campaign fingerprint, run count, this shard, the columns).
//!
//! CSV is written and read with the `csv` crate (RFC 4180 quoting, `\n` record ends).
//!
//! # Shards
//!
//! [`Shard`] `k` of `n` runs every `n`-th run from `k`: runs `k, k + n, k + 2n, ...`, so
//! the cheap and the expensive grid points spread evenly over the shards. [`merge_shards`]
//! checks that the shards belong to the same campaign and cover every run exactly once, and
//! gives the [`SweepResults`] one machine would have produced: the same `runs.csv`,
//! `stats.csv` and `sweep.json`, byte for byte (every number is parsed back exactly from
//! its shortest round-trip text).
//!
//! # Modules
//!
//! | Concern | Module |
//! | --- | --- |
//! | The grid plan: `[sweep]` table, seeds, grid points | `plan` |
//! | Flag and metric columns, one run's cells | `columns` |
//! | Dotted-path editing of the TOML document | `path` |
//! | Shards | `shard` |
//! | Running a shard | `runner` |
//! | The results and their CSV/JSON texts | `results` |
//! | CSV records through the `csv` crate | `table` |
//! | Mean, standard deviation, Student-t interval | `stats` |
//! | The manifest and the campaign fingerprint | `manifest` |
//! | Merging shards | `merge` |
//!
//! # Example
//!
//! ```
//! use std::path::Path;
//! use standoff_sim::sweep::{Shard, merge_shards, plan_sweep, run_sweep};
//!
//! let text = r#"
//! [sim]
//! dt_s = 1.0
//! duration_s = 60.0
//! [[uavs]]
//! law = "tlvfg"
//! position_m = [100.0, 100.0]
//! heading_deg = 0.0
//! speed_m_s = 14.0
//! turn_rate_max_deg_s = 30.0
//! standoff_radius_m = 40.0
//! [target]
//! model = "stationary"
//! position_m = [0.0, 0.0]
//! [sweep]
//! seeds = 2
//! "uavs[0].speed_m_s" = [12.0, 14.0]
//! "#;
//! let plan = plan_sweep(text, Path::new("sweep.toml"))?;
//! assert_eq!(plan.total_runs(), 4);
//! let whole = run_sweep(&plan, Shard::WHOLE, &|| {});
//! assert_eq!(whole.runs_csv().lines().count(), 1 + 4);
//!
//! // Two shards merged give the same files.
//! let parts: Vec<_> = (0..2)
//!     .map(|k| run_sweep(&plan, Shard::new(k, 2).unwrap(), &|| {}))
//!     .map(|r| (r.manifest_json(), r.runs_csv()))
//!     .collect();
//! let merged = merge_shards(&parts)?;
//! assert_eq!(merged.runs_csv(), whole.runs_csv());
//! assert_eq!(merged.stats_csv(), whole.stats_csv());
//! # Ok::<(), standoff_sim::sweep::SweepError>(())
//! ```

mod columns;
mod manifest;
mod merge;
mod path;
mod plan;
mod results;
mod runner;
mod shard;
mod stats;
mod table;

use crate::error::ScenarioError;

pub use merge::merge_shards;
pub use plan::{SweepPlan, plan_sweep};
pub use results::SweepResults;
pub use runner::run_sweep;
pub use shard::Shard;

/// Most grid points of one sweep (each is validated up front).
pub const MAX_GRID_POINTS: u64 = 100_000;
/// Most runs of one sweep (grid points times seeds).
pub const MAX_RUNS: u64 = 1_000_000_000;

/// Why a sweep cannot be planned or merged. Every variant is bad input (CLI exit 2).
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum SweepError {
    /// The base scenario (before any sweep value is applied) is invalid or unreadable.
    #[error(transparent)]
    Scenario(#[from] ScenarioError),
    /// The `[sweep]` table is malformed: one line per problem, `<file>: sweep.<key>: ...`.
    #[error("{}", .0.join("\n"))]
    Table(Vec<String>),
    /// A grid point gives an invalid scenario.
    #[error("sweep point {point} ({values}):\n{error}")]
    Point {
        /// Grid point index.
        point: u64,
        /// Its swept values, `key = value, ...`.
        values: String,
        /// The problems (their line numbers, which would point into the rewritten
        /// document, are dropped).
        error: ScenarioError,
    },
    /// Shards that cannot be merged: the reason, naming the shard.
    #[error("cannot merge the shards: {0}")]
    Merge(String),
}
