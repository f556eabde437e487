//! `sweep`: the Monte Carlo grid of `standoff-sim` on a thread pool without the GIL, with a
//! progress callback and Ctrl-C, its results as the CLI's texts.

use std::path::PathBuf;
use std::sync::atomic::{AtomicU64, Ordering};
use std::time::Duration;

use pyo3::prelude::*;
use standoff_sim::sweep::{
    Shard, SweepError, SweepPlan, SweepResults, merge_shards, plan_sweep, run_sweep,
};

use crate::interrupt::{CHECK_EVERY, Watch};
use crate::scenario::{self, PyScenario};

/// The results of a sweep.
#[pyclass(name = "SweepResult", module = "standoff", frozen)]
pub struct PySweep {
    results: SweepResults,
}

#[pymethods]
impl PySweep {
    /// `runs.csv` as `standoff sweep` writes it.
    fn runs_csv(&self) -> String {
        self.results.runs_csv()
    }

    /// `stats.csv` as `standoff sweep` writes it.
    fn stats_csv(&self) -> Option<String> {
        self.results.stats_csv()
    }

    /// `sweep.json` (the manifest) as `standoff sweep` writes it.
    fn manifest_json(&self) -> String {
        self.results.manifest_json()
    }

    /// Writes `runs.csv`, `sweep.json` and `stats.csv` into `out_dir`, atomically.
    fn write(&self, out_dir: PathBuf) -> PyResult<Vec<String>> {
        let runs = self.results.runs_csv();
        let manifest = self.results.manifest_json();
        let stats = self.results.stats_csv();
        let mut files: Vec<(&str, &[u8])> = vec![
            ("runs.csv", runs.as_bytes()),
            ("sweep.json", manifest.as_bytes()),
        ];
        if let Some(s) = &stats {
            files.push(("stats.csv", s.as_bytes()));
        }
        crate::run::write_files(&out_dir, &files)
    }
}

/// The TOML text of the sweep: the scenario's, with `grid` as its `[sweep]` table if given.
fn sweep_text(
    py: Python<'_>,
    loaded: &PyScenario,
    grid: Option<&Bound<'_, PyAny>>,
) -> PyResult<String> {
    let Some(grid) = grid else {
        return Ok(loaded.text.clone());
    };
    let grid = crate::convert::table(grid, "sweep")
        .map_err(|e| scenario::one_problem(py, &loaded.path, &e.key, &e.message))?;
    let mut doc: toml::Table = toml::from_str(&loaded.text)
        .map_err(|e| scenario::one_problem(py, &loaded.path, "", e.message()))?;
    doc.insert("sweep".into(), toml::Value::Table(grid));
    toml::to_string(&doc).map_err(|e| scenario::one_problem(py, &loaded.path, "", &e.to_string()))
}

/// Runs per shard and thread: a sweep runs shard after shard (merged at the end into the
/// same results, byte for byte) so that Ctrl-C stops it within a few runs per thread.
const RUNS_PER_THREAD_AND_SHARD: u64 = 4;

/// Runs every run of `plan` on the current rayon pool, shard after shard, polling `watch`
/// between shards and after each run.
fn run_in_shards(
    plan: &SweepPlan,
    watch: &Watch,
    done: &AtomicU64,
) -> Result<SweepResults, SweepError> {
    let total = plan.total_runs();
    let per_shard = RUNS_PER_THREAD_AND_SHARD * rayon::current_num_threads() as u64;
    let shards = total.div_ceil(per_shard.max(1)).max(1);
    let on_run_done = || {
        done.fetch_add(1, Ordering::Relaxed);
        watch.poll_flag();
    };
    if shards == 1 {
        return Ok(run_sweep(plan, Shard::WHOLE, &on_run_done));
    }
    let mut parts = Vec::new();
    for shard in (0..shards).filter_map(|k| Shard::new(k, shards)) {
        watch.poll_flag();
        let part = run_sweep(plan, shard, &on_run_done);
        parts.push((part.manifest_json(), part.runs_csv()));
    }
    merge_shards(&parts)
}

/// A sweep error as a `ScenarioError`.
fn sweep_error(py: Python<'_>, err: &SweepError, loaded_from_dict: bool) -> PyErr {
    match err {
        SweepError::Scenario(e) => scenario::scenario_error(py, e, loaded_from_dict),
        other => crate::ScenarioError::new_err(other.to_string()),
    }
}

/// Runs the sweep of `scenario` (its `[sweep]` table, or `grid`) on `threads` threads
/// (default: one per core), calling `progress(done, total)` about every 0.1 s from the
/// calling thread.
#[pyfunction]
#[pyo3(signature = (scenario, grid=None, threads=None, progress=None, base_dir=None))]
pub fn sweep(
    py: Python<'_>,
    scenario: &Bound<'_, PyAny>,
    grid: Option<&Bound<'_, PyAny>>,
    threads: Option<usize>,
    progress: Option<&Bound<'_, PyAny>>,
    base_dir: Option<PathBuf>,
) -> PyResult<PySweep> {
    let loaded = scenario::load(py, scenario, base_dir)?;
    let loaded: &PyScenario = loaded.get();
    let text = sweep_text(py, loaded, grid)?;
    let plan = plan_sweep(&text, &loaded.path)
        .map_err(|e| sweep_error(py, &e, loaded.from_dict || grid.is_some()))?;
    let total = plan.total_runs();
    let mut builder = rayon::ThreadPoolBuilder::new();
    if let Some(n) = threads {
        if n == 0 {
            return Err(pyo3::exceptions::PyValueError::new_err(
                "threads must be at least 1",
            ));
        }
        builder = builder.num_threads(n);
    }
    let pool = builder
        .build()
        .map_err(|e| pyo3::exceptions::PyRuntimeError::new_err(e.to_string()))?;
    let progress: Option<Py<PyAny>> = progress.map(|p| p.clone().unbind());
    let done = AtomicU64::new(0);
    let watch = Watch::new();
    let report = |n: u64| -> PyResult<()> {
        match &progress {
            Some(cb) => cb.bind(py).call1((n, total)).map(drop),
            None => Ok(()),
        }
    };
    report(0)?;
    let outcome = py.detach(|| {
        std::thread::scope(|s| {
            let worker =
                s.spawn(|| pool.install(|| watch.run(|| run_in_shards(&plan, &watch, &done))));
            // This (the calling) thread watches Python's signals and reports progress.
            let mut last_reported = 0;
            while !worker.is_finished() {
                std::thread::sleep(CHECK_EVERY.min(Duration::from_millis(100)));
                let n = done.load(Ordering::Relaxed);
                let stop = Python::attach(|py| {
                    py.check_signals()?;
                    if let Some(cb) = progress.as_ref().filter(|_| n != last_reported) {
                        cb.bind(py).call1((n, total))?;
                    }
                    Ok::<(), PyErr>(())
                });
                last_reported = n;
                if let Err(e) = stop {
                    watch.stop(e);
                }
            }
            worker.join()
        })
    });
    let results = match outcome {
        Ok(r) => r?.map_err(|e| sweep_error(py, &e, false))?,
        Err(payload) => return Err(watch.error_of(payload)),
    };
    report(done.load(Ordering::Relaxed))?;
    Ok(PySweep { results })
}
