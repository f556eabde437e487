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
//! - `runs.csv`: `run,point,<swept keys...>,seed,<metrics...>`, one row per run in run
//!   order. Metric columns are the [`crate::Metrics`] field names (alphabetical), prefixed
//!   `<uav name>.` when the scenario has several UAVs; a null metric is an empty cell;
//!   numbers use Rust's shortest round-trip format.
//! - `stats.csv`: `point,<swept keys...>,metric,n,mean,std,ci95_low,ci95_high`, one row
//!   per grid point and metric: `n` non-null values, their mean, sample standard deviation
//!   (`n - 1`) and the 95 % Student-t interval of the mean (`mean -/+ t(0.975, n - 1) std /
//!   sqrt(n)`); cells that need more values than there are (`std` and the interval with
//!   `n < 2`, everything with `n = 0`) are empty. Written only for a complete sweep.
//! - `sweep.json`: the manifest (campaign fingerprint, run count, this shard's range).
//!
//! # Shards
//!
//! [`Shard`] `k` of `n` runs the contiguous slice `[total k / n, total (k + 1) / n)` of the
//! runs. [`merge_shards`] checks that the shards belong to the same campaign and cover every
//! run exactly once, and gives the [`SweepResults`] one machine would have produced: the same
//! `runs.csv`, `stats.csv` and `sweep.json`, byte for byte (every number is parsed back
//! exactly from its shortest round-trip text).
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

use std::fmt::Write as _;
use std::path::Path;

use rayon::prelude::*;
use serde::{Deserialize, Serialize};
use toml::{Table, Value};

use crate::error::ScenarioError;
use crate::metrics::MetricsAcc;
use crate::scenario::Scenario;
use crate::{parse_scenario, run};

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

/// One of `count` disjoint slices of a sweep's runs (`index` from 0).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Shard {
    index: u64,
    count: u64,
}

impl Shard {
    /// The whole sweep: shard 0 of 1.
    pub const WHOLE: Shard = Shard { index: 0, count: 1 };

    /// Shard `index` of `count`; `None` unless `count >= 1` and `index < count`.
    pub fn new(index: u64, count: u64) -> Option<Self> {
        (count >= 1 && index < count).then_some(Self { index, count })
    }

    /// This shard's index, from 0.
    pub fn index(self) -> u64 {
        self.index
    }

    /// The number of shards.
    pub fn count(self) -> u64 {
        self.count
    }

    /// The runs of this shard among `total`: `[total index / count, total (index + 1) /
    /// count)` (empty when there are more shards than runs).
    pub fn runs(self, total: u64) -> std::ops::Range<u64> {
        let at = |i: u64| (u128::from(total) * u128::from(i) / u128::from(self.count)) as u64;
        at(self.index)..at(self.index + 1)
    }
}

/// One grid point: its swept values (as the CSV shows them) and its validated scenario.
#[derive(Debug, Clone)]
struct GridPoint {
    values: Vec<String>,
    scenario: Scenario,
}

/// A validated sweep: every grid point's scenario, the seeds, the output columns.
#[derive(Debug, Clone)]
pub struct SweepPlan {
    name: String,
    fingerprint: String,
    keys: Vec<String>,
    points: Vec<GridPoint>,
    seeds: Seeds,
    metric_columns: Vec<String>,
}

impl SweepPlan {
    /// Scenario name.
    pub fn name(&self) -> &str {
        &self.name
    }

    /// The swept keys (dotted paths), in grid order.
    pub fn keys(&self) -> &[String] {
        &self.keys
    }

    /// Number of grid points.
    pub fn grid_points(&self) -> u64 {
        self.points.len() as u64
    }

    /// Number of seeds run at every grid point.
    pub fn seed_count(&self) -> u64 {
        self.seeds.len()
    }

    /// The `i`-th seed of every grid point (`None` for `i >= seed_count()`).
    pub fn seed(&self, i: u64) -> Option<u64> {
        self.seeds.get(i)
    }

    /// Grid points times seeds.
    pub fn total_runs(&self) -> u64 {
        self.points.len() as u64 * self.seeds.len()
    }

    /// The scenario of run `run` (its grid point's scenario with its seed); `None` past the
    /// last run.
    pub fn scenario_of_run(&self, run: u64) -> Option<Scenario> {
        let n_seeds = self.seeds.len();
        let point = self.points.get(usize::try_from(run / n_seeds).ok()?)?;
        let seed = self.seeds.get(run % n_seeds)?;
        Some(point.scenario.clone().with_seed(seed))
    }

    /// Warnings of the grid points' scenarios, each once, prefixed with the point.
    pub fn warnings(&self) -> Vec<String> {
        let mut out: Vec<String> = Vec::new();
        for (i, p) in self.points.iter().enumerate() {
            for w in &p.scenario.warnings {
                out.push(format!("sweep point {i}: {w}"));
            }
        }
        out
    }
}

/// Reads the `[sweep]` table of the scenario `text` (named `path` in messages, the base of
/// relative map paths) and validates the scenario of every grid point.
///
/// Errors: the base scenario's own problems ([`SweepError::Scenario`]); a malformed
/// `[sweep]` table: no such table, a value that is not a non-empty array, a bad path, bad
/// `seeds`, more than [`MAX_GRID_POINTS`] points or [`MAX_RUNS`] runs
/// ([`SweepError::Table`]); the first grid point whose scenario is invalid
/// ([`SweepError::Point`]).
pub fn plan_sweep(text: &str, path: &Path) -> Result<SweepPlan, SweepError> {
    let base = parse_scenario(text, path)?;
    let file = path.display().to_string();
    let mut doc: Table = toml::from_str(text)
        .map_err(|e| SweepError::Table(vec![format!("{file}: {}", e.message().trim())]))?;
    let sweep = match doc.remove("sweep") {
        Some(Value::Table(t)) => t,
        _ => {
            return Err(SweepError::Table(vec![format!(
                "{file}: sweep: the scenario has no [sweep] table"
            )]));
        }
    };
    let mut problems = Vec::new();
    let mut keys = Vec::new();
    let mut lists: Vec<Vec<Value>> = Vec::new();
    let mut seeds = Seeds::Range {
        first: base.sim().seed,
        count: 1,
    };
    // Sorted whatever map type the toml crate is built with.
    let mut entries: Vec<(String, Value)> = sweep.into_iter().collect();
    entries.sort_by(|a, b| a.0.cmp(&b.0));
    for (key, value) in entries {
        if key == "seeds" {
            match parse_seeds(&value, base.sim().seed) {
                Ok(s) => seeds = s,
                Err(m) => problems.push(format!("{file}: sweep.seeds: {m}")),
            }
            continue;
        }
        if let Err(m) = parse_path(&key) {
            problems.push(format!("{file}: sweep.\"{key}\": {m}"));
            continue;
        }
        match value {
            Value::Array(values) if !values.is_empty() => {
                keys.push(key);
                lists.push(values);
            }
            other => problems.push(format!(
                "{file}: sweep.\"{key}\": must be a non-empty array of values, got {}",
                short(&other)
            )),
        }
    }
    let grid_points = lists
        .iter()
        .try_fold(1u64, |acc, l| acc.checked_mul(l.len() as u64));
    match grid_points {
        Some(g) if g <= MAX_GRID_POINTS => {
            if g.checked_mul(seeds.len()).is_none_or(|r| r > MAX_RUNS) {
                problems.push(format!(
                    "{file}: sweep: {g} grid points x {} seeds exceed the limit of {MAX_RUNS} runs",
                    seeds.len()
                ));
            }
        }
        _ => problems.push(format!(
            "{file}: sweep: more than the limit of {MAX_GRID_POINTS} grid points"
        )),
    }
    if !problems.is_empty() {
        return Err(SweepError::Table(problems));
    }
    let n_points = grid_points.unwrap_or(1);
    let mut points = Vec::with_capacity(n_points as usize);
    for point in 0..n_points {
        // Odometer: the last key varies fastest.
        let mut rest = point;
        let mut choice = vec![0usize; lists.len()];
        for (i, l) in lists.iter().enumerate().rev() {
            choice[i] = (rest % l.len() as u64) as usize;
            rest /= l.len() as u64;
        }
        let mut doc_p = doc.clone();
        let mut values = Vec::with_capacity(keys.len());
        for (i, key) in keys.iter().enumerate() {
            let value = &lists[i][choice[i]];
            set_path(&mut doc_p, key, value.clone())
                .map_err(|m| SweepError::Table(vec![format!("{file}: sweep.\"{key}\": {m}")]))?;
            values.push(cell_text(value));
        }
        let described = || {
            keys.iter()
                .zip(&values)
                .map(|(k, v)| format!("{k} = {v}"))
                .collect::<Vec<_>>()
                .join(", ")
        };
        let text_p = toml::to_string(&doc_p).map_err(|e| SweepError::Point {
            point,
            values: described(),
            error: ScenarioError::Invalid(vec![crate::Problem {
                file: path.to_path_buf(),
                line: None,
                key: String::new(),
                message: format!("cannot write the document: {e}"),
            }]),
        })?;
        let scenario = parse_scenario(&text_p, path).map_err(|error| SweepError::Point {
            point,
            values: described(),
            error: without_lines(error),
        })?;
        points.push(GridPoint { values, scenario });
    }
    let metric_columns = metric_columns(&points)?;
    Ok(SweepPlan {
        name: base.name.clone(),
        fingerprint: format!("{:016x}", fnv1a64(text.as_bytes())),
        keys,
        points,
        seeds,
        metric_columns,
    })
}

/// Runs the runs of `shard` in parallel (rayon's global pool) and collects them in run
/// order, calling `on_run_done` after each run (from any thread). The result does not
/// depend on the number of threads.
pub fn run_sweep(plan: &SweepPlan, shard: Shard, on_run_done: &(dyn Fn() + Sync)) -> SweepResults {
    let n_seeds = plan.seeds.len();
    let rows: Vec<RunRow> = shard
        .runs(plan.total_runs())
        .into_par_iter()
        .map(|r| {
            let point = r / n_seeds;
            let seed = plan.seeds.get(r % n_seeds).unwrap_or_default();
            let p = &plan.points[point as usize];
            let result = run(&p.scenario.clone().with_seed(seed));
            let mut metrics = Vec::with_capacity(plan.metric_columns.len());
            for uav in &result.summary.uavs {
                for v in metric_values(&uav.metrics) {
                    metrics.push(v.map(|x| x.to_string()).unwrap_or_default());
                }
            }
            on_run_done();
            RunRow {
                run: r,
                point,
                values: p.values.clone(),
                seed,
                metrics,
            }
        })
        .collect();
    SweepResults {
        manifest: Manifest {
            scenario: plan.name.clone(),
            fingerprint: plan.fingerprint.clone(),
            total_runs: plan.total_runs(),
            grid_points: plan.grid_points(),
            seeds: n_seeds,
            shard: shard.index,
            shards: shard.count,
            first_run: shard.runs(plan.total_runs()).start,
            end_run: shard.runs(plan.total_runs()).end,
            columns: header(&plan.keys, &plan.metric_columns),
        },
        swept: plan.keys.len(),
        rows,
    }
}

/// The runs of one shard (or of the whole sweep), ready to be written.
#[derive(Debug, Clone, PartialEq)]
pub struct SweepResults {
    manifest: Manifest,
    swept: usize,
    rows: Vec<RunRow>,
}

/// One row of `runs.csv`, numbers kept as their CSV text.
#[derive(Debug, Clone, PartialEq)]
struct RunRow {
    run: u64,
    point: u64,
    values: Vec<String>,
    seed: u64,
    metrics: Vec<String>,
}

/// `sweep.json`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct Manifest {
    scenario: String,
    fingerprint: String,
    total_runs: u64,
    grid_points: u64,
    seeds: u64,
    shard: u64,
    shards: u64,
    first_run: u64,
    end_run: u64,
    columns: Vec<String>,
}

impl SweepResults {
    /// Number of runs held.
    pub fn len(&self) -> usize {
        self.rows.len()
    }

    /// Whether no run is held (a shard of more shards than runs).
    pub fn is_empty(&self) -> bool {
        self.rows.is_empty()
    }

    /// Whether these are all runs of the sweep (shard 0 of 1, or a merge of all shards).
    pub fn is_complete(&self) -> bool {
        self.manifest.first_run == 0 && self.manifest.end_run == self.manifest.total_runs
    }

    /// `runs.csv`: header and one row per run, in run order.
    pub fn runs_csv(&self) -> String {
        let mut out = String::new();
        csv_line(&mut out, self.manifest.columns.iter().map(String::as_str));
        for r in &self.rows {
            let run = r.run.to_string();
            let point = r.point.to_string();
            let seed = r.seed.to_string();
            let fields = [run.as_str(), point.as_str()]
                .into_iter()
                .chain(r.values.iter().map(String::as_str))
                .chain([seed.as_str()])
                .chain(r.metrics.iter().map(String::as_str));
            csv_line(&mut out, fields);
        }
        out
    }

    /// `stats.csv` (see the module docs); `None` unless the results are complete.
    pub fn stats_csv(&self) -> Option<String> {
        if !self.is_complete() {
            return None;
        }
        let cols = &self.manifest.columns;
        let keys = &cols[2..2 + self.swept];
        let metrics = &cols[3 + self.swept..];
        let mut out = String::new();
        let head = ["point"]
            .into_iter()
            .chain(keys.iter().map(String::as_str))
            .chain(["metric", "n", "mean", "std", "ci95_low", "ci95_high"]);
        csv_line(&mut out, head);
        let mut start = 0;
        while start < self.rows.len() {
            let point = self.rows[start].point;
            let end = start
                + self.rows[start..]
                    .iter()
                    .take_while(|r| r.point == point)
                    .count();
            let group = &self.rows[start..end];
            for (m, name) in metrics.iter().enumerate() {
                let xs: Vec<f64> = group
                    .iter()
                    .filter_map(|r| r.metrics.get(m).and_then(|s| s.parse::<f64>().ok()))
                    .filter(|x| x.is_finite())
                    .collect();
                let s = Stats::of(&xs);
                let point_text = point.to_string();
                let n_text = xs.len().to_string();
                let nums = [s.mean, s.std, s.ci95.map(|c| c.0), s.ci95.map(|c| c.1)]
                    .map(|v| v.map(|x| x.to_string()).unwrap_or_default());
                let fields = [point_text.as_str()]
                    .into_iter()
                    .chain(group[0].values.iter().map(String::as_str))
                    .chain([name.as_str(), n_text.as_str()])
                    .chain(nums.iter().map(String::as_str));
                csv_line(&mut out, fields);
            }
            start = end;
        }
        Some(out)
    }

    /// `sweep.json`: the manifest, pretty JSON with a final newline.
    pub fn manifest_json(&self) -> String {
        let mut s = serde_json::to_string_pretty(&self.manifest)
            .unwrap_or_else(|e| format!("{{\"error\": {:?}}}", e.to_string()));
        s.push('\n');
        s
    }
}

/// Joins shards, each given as its (`sweep.json`, `runs.csv`) texts, into the results one
/// machine would have produced.
///
/// Errors ([`SweepError::Merge`], naming the shard by its position in `shards`): a manifest
/// or CSV that does not parse, shards of different campaigns (fingerprint, run count,
/// columns) or shard counts, a run in two shards, a missing run.
pub fn merge_shards(shards: &[(String, String)]) -> Result<SweepResults, SweepError> {
    let err = |i: usize, m: String| SweepError::Merge(format!("shard {}: {m}", i + 1));
    let mut first: Option<Manifest> = None;
    let mut rows: Vec<RunRow> = Vec::new();
    for (i, (manifest_text, runs_text)) in shards.iter().enumerate() {
        let m: Manifest = serde_json::from_str(manifest_text)
            .map_err(|e| err(i, format!("sweep.json does not parse: {e}")))?;
        if m.columns.len() < 3 || m.columns[..2] != ["run", "point"] {
            return Err(err(i, "sweep.json has no run and point columns".into()));
        }
        if let Some(f) = &first {
            for (what, a, b) in [
                ("fingerprint", &f.fingerprint, &m.fingerprint),
                ("scenario", &f.scenario, &m.scenario),
            ] {
                if a != b {
                    return Err(err(i, format!("{what} {b:?} differs from {a:?}")));
                }
            }
            if (f.total_runs, f.grid_points, f.seeds) != (m.total_runs, m.grid_points, m.seeds)
                || f.columns != m.columns
            {
                return Err(err(
                    i,
                    "a different sweep (runs, grid or columns differ)".into(),
                ));
            }
        }
        let swept = m
            .columns
            .iter()
            .position(|c| c == "seed")
            .filter(|&p| p >= 2)
            .ok_or_else(|| err(i, "sweep.json has no seed column".into()))?
            - 2;
        let records = parse_csv(runs_text).map_err(|e| err(i, format!("runs.csv: {e}")))?;
        let mut records = records.into_iter();
        match records.next() {
            Some(h) if h == m.columns => {}
            _ => return Err(err(i, "runs.csv header differs from sweep.json".into())),
        }
        for (line, rec) in records.enumerate() {
            let bad = |what: &str| err(i, format!("runs.csv line {}: {what}", line + 2));
            if rec.len() != m.columns.len() {
                return Err(bad("wrong number of fields"));
            }
            let num = |s: &str| s.parse::<u64>().map_err(|_| bad("not an integer"));
            let run = num(&rec[0])?;
            if !(m.first_run..m.end_run).contains(&run) {
                return Err(bad("run outside the shard's range"));
            }
            rows.push(RunRow {
                run,
                point: num(&rec[1])?,
                values: rec[2..2 + swept].to_vec(),
                seed: num(&rec[2 + swept])?,
                metrics: rec[3 + swept..].to_vec(),
            });
        }
        first.get_or_insert(m);
    }
    let Some(mut manifest) = first else {
        return Err(SweepError::Merge("no shard given".into()));
    };
    rows.sort_by_key(|r| r.run);
    for (expected, r) in rows.iter().enumerate() {
        if r.run != expected as u64 {
            let what = if r.run < expected as u64 {
                "is in two shards"
            } else {
                "is missing"
            };
            let run = r.run.min(expected as u64);
            return Err(SweepError::Merge(format!("run {run} {what}")));
        }
    }
    if rows.len() as u64 != manifest.total_runs {
        return Err(SweepError::Merge(format!(
            "runs {} to {} are missing",
            rows.len(),
            manifest.total_runs.saturating_sub(1)
        )));
    }
    manifest.shard = 0;
    manifest.shards = 1;
    manifest.first_run = 0;
    manifest.end_run = manifest.total_runs;
    // Checked for every shard above: the columns hold `seed` after `run` and `point`.
    let swept = manifest
        .columns
        .iter()
        .position(|c| c == "seed")
        .map_or(0, |p| p - 2);
    Ok(SweepResults {
        manifest,
        swept,
        rows,
    })
}

/// Mean, sample standard deviation and 95 % Student-t interval of the mean.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Stats {
    mean: Option<f64>,
    std: Option<f64>,
    ci95: Option<(f64, f64)>,
}

impl Stats {
    fn of(xs: &[f64]) -> Self {
        let n = xs.len();
        if n == 0 {
            return Self {
                mean: None,
                std: None,
                ci95: None,
            };
        }
        let mean = xs.iter().sum::<f64>() / n as f64;
        if n < 2 {
            return Self {
                mean: Some(mean),
                std: None,
                ci95: None,
            };
        }
        let var = xs.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (n - 1) as f64;
        let std = var.sqrt();
        let half = student_t_975(n as u64 - 1) * std / (n as f64).sqrt();
        let finite = |x: f64| x.is_finite().then_some(x);
        Self {
            mean: finite(mean),
            std: finite(std),
            ci95: (half.is_finite() && mean.is_finite()).then_some((mean - half, mean + half)),
        }
    }
}

/// The 0.975 quantile of Student's t distribution with `df >= 1` degrees of freedom.
///
/// Exact table values (to 6 digits) for `df <= 30`, above that the Cornish-Fisher
/// expansion in `1 / df` about the normal quantile 1.959964, which is within 1e-6 there.
fn student_t_975(df: u64) -> f64 {
    const TABLE: [f64; 30] = [
        12.706205, 4.302653, 3.182446, 2.776445, 2.570582, 2.446912, 2.364624, 2.306004, 2.262157,
        2.228139, 2.200985, 2.178813, 2.160369, 2.144787, 2.131450, 2.119905, 2.109816, 2.100922,
        2.093024, 2.085963, 2.079614, 2.073873, 2.068658, 2.063899, 2.059539, 2.055529, 2.051831,
        2.048407, 2.045230, 2.042272,
    ];
    if df == 0 {
        return f64::INFINITY;
    }
    if let Some(t) = TABLE.get(df as usize - 1) {
        return *t;
    }
    let z: f64 = 1.959_963_984_540_054;
    let n = df as f64;
    let (z3, z5, z7) = (z.powi(3), z.powi(5), z.powi(7));
    z + (z3 + z) / (4.0 * n)
        + (5.0 * z5 + 16.0 * z3 + 3.0 * z) / (96.0 * n * n)
        + (3.0 * z7 + 19.0 * z5 + 17.0 * z3 - 15.0 * z) / (384.0 * n * n * n)
}

/// The seeds of every grid point, without materialising `seeds = N`.
#[derive(Debug, Clone, PartialEq, Eq)]
enum Seeds {
    /// `first, first + 1, ...` (wrapping), `count` of them.
    Range { first: u64, count: u64 },
    /// An explicit list.
    List(Vec<u64>),
}

impl Seeds {
    fn len(&self) -> u64 {
        match self {
            Self::Range { count, .. } => *count,
            Self::List(l) => l.len() as u64,
        }
    }

    fn get(&self, i: u64) -> Option<u64> {
        match self {
            Self::Range { first, count } => (i < *count).then(|| first.wrapping_add(i)),
            Self::List(l) => usize::try_from(i).ok().and_then(|i| l.get(i).copied()),
        }
    }
}

/// The seeds of `seeds = N` (`base..base + N`) or `seeds = [..]`.
fn parse_seeds(value: &Value, base: u64) -> Result<Seeds, String> {
    let max = MAX_RUNS as i64;
    match value {
        Value::Integer(n) if (1..=max).contains(n) => Ok(Seeds::Range {
            first: base,
            count: *n as u64,
        }),
        Value::Array(list) if !list.is_empty() => list
            .iter()
            .map(|v| match v {
                Value::Integer(s) if *s >= 0 => Ok(*s as u64),
                other => Err(format!(
                    "every listed seed must be an integer >= 0, got {}",
                    short(other)
                )),
            })
            .collect::<Result<Vec<u64>, String>>()
            .map(Seeds::List),
        other => Err(format!(
            "must be a number of seeds in [1, {MAX_RUNS}] or a non-empty list of seeds, got {}",
            short(other)
        )),
    }
}

/// One step of a dotted path: a key, then zero or more array indices.
#[derive(Debug, Clone, PartialEq, Eq)]
struct PathStep {
    key: String,
    indices: Vec<usize>,
}

/// Parses `a.b[0].c`: keys of letters, digits, `_` and `-`, each followed by `[i]`s.
fn parse_path(path: &str) -> Result<Vec<PathStep>, String> {
    if path.is_empty() {
        return Err("the key path is empty".into());
    }
    path.split('.')
        .map(|part| {
            let (key, mut rest) = part.split_at(part.find('[').unwrap_or(part.len()));
            if key.is_empty()
                || !key
                    .chars()
                    .all(|c| c.is_ascii_alphanumeric() || c == '_' || c == '-')
            {
                return Err(format!("bad key {part:?} in the key path"));
            }
            let mut indices = Vec::new();
            while !rest.is_empty() {
                let close = rest
                    .find(']')
                    .filter(|_| rest.starts_with('['))
                    .ok_or_else(|| format!("bad index in {part:?}: use name[0]"))?;
                let i = rest[1..close]
                    .parse::<usize>()
                    .map_err(|_| format!("bad index in {part:?}: use name[0]"))?;
                indices.push(i);
                rest = &rest[close + 1..];
            }
            Ok(PathStep {
                key: key.to_owned(),
                indices,
            })
        })
        .collect()
}

/// Writes `value` at `path` in `doc`, creating missing tables on the way. An index must
/// name an existing array element.
fn set_path(doc: &mut Table, path: &str, value: Value) -> Result<(), String> {
    let steps = parse_path(path)?;
    let mut table = doc;
    let mut value = Some(value);
    for (n, step) in steps.iter().enumerate() {
        let last = n + 1 == steps.len();
        if last && step.indices.is_empty() {
            table.insert(
                step.key.clone(),
                value.take().unwrap_or(Value::Boolean(false)),
            );
            return Ok(());
        }
        let mut slot = table
            .entry(step.key.clone())
            .or_insert_with(|| Value::Table(Table::new()));
        for (j, &i) in step.indices.iter().enumerate() {
            let Value::Array(items) = slot else {
                return Err(format!("{} is not an array", step.key));
            };
            let len = items.len();
            slot = items
                .get_mut(i)
                .ok_or_else(|| format!("index {i} is past the {len} entries of {}", step.key))?;
            if last && j + 1 == step.indices.len() {
                *slot = value.take().unwrap_or(Value::Boolean(false));
                return Ok(());
            }
        }
        table = match slot {
            Value::Table(t) => t,
            _ => return Err(format!("{} is not a table", step.key)),
        };
    }
    Ok(())
}

/// How a swept value shows in the CSV: strings bare, everything else as TOML.
fn cell_text(value: &Value) -> String {
    match value {
        Value::String(s) => s.clone(),
        other => other.to_string(),
    }
}

/// A value for a message, at most 60 characters.
fn short(value: &Value) -> String {
    let s = value.to_string();
    if s.chars().count() > 60 {
        format!("{}...", s.chars().take(57).collect::<String>())
    } else {
        s
    }
}

/// The problems of `error` without line numbers.
fn without_lines(error: ScenarioError) -> ScenarioError {
    match error {
        ScenarioError::Invalid(problems) => ScenarioError::Invalid(
            problems
                .into_iter()
                .map(|mut p| {
                    p.line = None;
                    p
                })
                .collect(),
        ),
        other => other,
    }
}

/// One UAV's metrics as (field name, value) in alphabetical order of the names (null and
/// non-finite -> `None`).
fn metric_pairs(metrics: &crate::Metrics) -> Vec<(String, Option<f64>)> {
    let mut pairs: Vec<(String, Option<f64>)> = match serde_json::to_value(metrics) {
        Ok(serde_json::Value::Object(map)) => map
            .into_iter()
            .map(|(k, v)| (k, v.as_f64().filter(|x| x.is_finite())))
            .collect(),
        _ => Vec::new(),
    };
    pairs.sort_by(|a, b| a.0.cmp(&b.0));
    pairs
}

/// The metric field names, alphabetical (the order of `metric_values`).
fn metric_names() -> Vec<String> {
    let sample = MetricsAcc::new(1.0, 1.0, 0.0, 1.0).finish();
    metric_pairs(&sample).into_iter().map(|p| p.0).collect()
}

/// One UAV's metric values in `metric_names` order.
fn metric_values(metrics: &crate::Metrics) -> Vec<Option<f64>> {
    metric_pairs(metrics).into_iter().map(|p| p.1).collect()
}

/// Metric columns: `metric`, or `<uav>.metric` with several UAVs; the same for every point.
fn metric_columns(points: &[GridPoint]) -> Result<Vec<String>, SweepError> {
    let names = metric_names();
    let columns_of = |s: &Scenario| -> Vec<String> {
        let uavs = s.uavs();
        if uavs.len() == 1 {
            names.clone()
        } else {
            uavs.iter()
                .flat_map(|u| names.iter().map(move |m| format!("{}.{m}", u.name)))
                .collect()
        }
    };
    let first = points
        .first()
        .map(|p| columns_of(&p.scenario))
        .unwrap_or_default();
    for (i, p) in points.iter().enumerate() {
        if columns_of(&p.scenario) != first {
            return Err(SweepError::Table(vec![format!(
                "{}: sweep: point {i} has other UAVs (names or count) than point 0; \
                 runs.csv needs the same columns for every point",
                p.scenario.source().display()
            )]));
        }
    }
    Ok(first)
}

/// `runs.csv` columns.
fn header(keys: &[String], metric_columns: &[String]) -> Vec<String> {
    ["run", "point"]
        .into_iter()
        .map(str::to_owned)
        .chain(keys.iter().cloned())
        .chain(["seed".to_owned()])
        .chain(metric_columns.iter().cloned())
        .collect()
}

/// Appends one CSV record (RFC 4180: fields with `,`, `"` or a line break are quoted).
fn csv_line<'a>(out: &mut String, fields: impl IntoIterator<Item = &'a str>) {
    for (i, f) in fields.into_iter().enumerate() {
        if i > 0 {
            out.push(',');
        }
        if f.contains([',', '"', '\n', '\r']) {
            let _ = write!(out, "\"{}\"", f.replace('"', "\"\""));
        } else {
            out.push_str(f);
        }
    }
    out.push('\n');
}

/// Parses CSV written by `csv_line` (RFC 4180 quoting, `\n` record ends).
fn parse_csv(text: &str) -> Result<Vec<Vec<String>>, String> {
    let mut records = Vec::new();
    let mut record = Vec::new();
    let mut field = String::new();
    let mut chars = text.chars().peekable();
    let mut quoted = false;
    let mut line = 1;
    while let Some(c) = chars.next() {
        if quoted {
            match c {
                '"' if chars.peek() == Some(&'"') => {
                    chars.next();
                    field.push('"');
                }
                '"' => quoted = false,
                '\n' => {
                    line += 1;
                    field.push(c);
                }
                _ => field.push(c),
            }
            continue;
        }
        match c {
            '"' if field.is_empty() => quoted = true,
            ',' => record.push(std::mem::take(&mut field)),
            '\n' => {
                record.push(std::mem::take(&mut field));
                records.push(std::mem::take(&mut record));
                line += 1;
            }
            '\r' if chars.peek() == Some(&'\n') => {}
            _ => field.push(c),
        }
    }
    if quoted {
        return Err(format!("unterminated quote at line {line}"));
    }
    if !field.is_empty() || !record.is_empty() {
        record.push(field);
        records.push(record);
    }
    Ok(records)
}

/// FNV-1a 64-bit hash: the campaign fingerprint (stable across machines and versions).
fn fnv1a64(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325, |h, &b| {
        (h ^ u64::from(b)).wrapping_mul(0x0100_0000_01b3)
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_abs_diff_eq;

    #[test]
    fn shards_partition_the_runs() {
        for total in [0u64, 1, 5, 10, 11] {
            for count in 1..=6 {
                let mut next = 0;
                for k in 0..count {
                    let r = Shard::new(k, count).unwrap().runs(total);
                    assert_eq!(r.start, next);
                    next = r.end;
                }
                assert_eq!(next, total);
            }
        }
        assert!(Shard::new(3, 3).is_none());
        assert!(Shard::new(0, 0).is_none());
    }

    #[test]
    fn paths_parse_and_set() {
        let mut doc: Table =
            toml::from_str("[[uavs]]\nspeed_m_s = 1.0\n[[uavs]]\nspeed_m_s = 2.0\n").unwrap();
        set_path(&mut doc, "uavs[1].speed_m_s", Value::Float(9.0)).unwrap();
        set_path(&mut doc, "wind.speed_m_s", Value::Float(3.0)).unwrap();
        assert_eq!(doc["uavs"][1]["speed_m_s"].as_float(), Some(9.0));
        assert_eq!(doc["uavs"][0]["speed_m_s"].as_float(), Some(1.0));
        assert_eq!(doc["wind"]["speed_m_s"].as_float(), Some(3.0));
        let e = set_path(&mut doc, "uavs[2].speed_m_s", Value::Float(1.0)).unwrap_err();
        assert!(e.contains("index 2 is past the 2 entries"), "{e}");
        assert!(set_path(&mut doc, "wind.speed_m_s.x", Value::Float(1.0)).is_err());
        assert!(parse_path("a..b").is_err());
        assert!(parse_path("a[x]").is_err());
        assert!(parse_path("a[1").is_err());
        assert_eq!(
            parse_path("a[1][2]").unwrap(),
            vec![PathStep {
                key: "a".into(),
                indices: vec![1, 2]
            }]
        );
    }

    #[test]
    fn csv_round_trips_quoted_fields() {
        let mut out = String::new();
        csv_line(&mut out, ["a", "b,c", "say \"hi\"", "", "x\ny"]);
        csv_line(&mut out, ["1", "2"]);
        let back = parse_csv(&out).unwrap();
        assert_eq!(back[0], ["a", "b,c", "say \"hi\"", "", "x\ny"]);
        assert_eq!(back[1], ["1", "2"]);
        assert!(parse_csv("\"open").is_err());
    }

    #[test]
    fn stats_of_known_values() {
        let s = Stats::of(&[1.0, 2.0, 3.0, 4.0]);
        assert_abs_diff_eq!(s.mean.unwrap(), 2.5, epsilon = 1e-12);
        assert_abs_diff_eq!(s.std.unwrap(), (5.0f64 / 3.0).sqrt(), epsilon = 1e-12);
        let half = 3.182446 * (5.0f64 / 3.0).sqrt() / 2.0;
        let (lo, hi) = s.ci95.unwrap();
        assert_abs_diff_eq!(lo, 2.5 - half, epsilon = 1e-9);
        assert_abs_diff_eq!(hi, 2.5 + half, epsilon = 1e-9);
        assert_eq!(Stats::of(&[]).mean, None);
        let one = Stats::of(&[7.0]);
        assert_eq!((one.mean, one.std, one.ci95), (Some(7.0), None, None));
    }

    #[test]
    fn student_t_expansion_meets_the_table() {
        // t(0.975, 30) = 2.042272 and t(0.975, 60) = 2.000298, t(0.975, 120) = 1.979930.
        // Reference quantiles: t(0.975, 31) = 2.039513, t(0.975, 60) = 2.000298,
        // t(0.975, 120) = 1.979930, the normal 1.959964.
        assert_abs_diff_eq!(student_t_975(30), 2.042272, epsilon = 1e-6);
        assert_abs_diff_eq!(student_t_975(31), 2.039513, epsilon = 2e-6);
        assert_abs_diff_eq!(student_t_975(60), 2.000298, epsilon = 2e-6);
        assert_abs_diff_eq!(student_t_975(120), 1.979930, epsilon = 2e-6);
        assert_abs_diff_eq!(student_t_975(1_000_000), 1.959964, epsilon = 1e-5);
    }

    #[test]
    fn fingerprint_is_fnv1a() {
        // Published FNV-1a 64 test vectors.
        assert_eq!(fnv1a64(b""), 0xcbf2_9ce4_8422_2325);
        assert_eq!(fnv1a64(b"a"), 0xaf63_dc4c_8601_ec8c);
    }

    #[test]
    fn metric_names_match_the_values() {
        let m = MetricsAcc::new(1.0, 1.0, 0.0, 1.0).finish();
        assert_eq!(metric_names().len(), metric_values(&m).len());
        assert!(metric_names().iter().any(|n| n == "standoff_rms_m"));
    }
}
