//! The grid plan: [`plan_sweep`] reads the `[sweep]` table, writes every grid point's
//! values into the scenario document and validates it; [`SweepPlan`] holds the result.

use std::path::Path;

use toml::{Table, Value};

use super::columns::Columns;
use super::manifest::fingerprint;
use super::path::{cell_text, parse_path, set_path, short};
use super::{MAX_GRID_POINTS, MAX_RUNS, SweepError};
use crate::error::ScenarioError;
use crate::parse_scenario;
use crate::scenario::Scenario;

/// One grid point: its swept values (as the CSV shows them) and its validated scenario.
#[derive(Debug, Clone)]
pub(super) struct GridPoint {
    pub(super) values: Vec<String>,
    pub(super) scenario: Scenario,
}

/// A validated sweep: every grid point's scenario, the seeds, the output columns.
#[derive(Debug, Clone)]
pub struct SweepPlan {
    pub(super) name: String,
    pub(super) fingerprint: String,
    pub(super) keys: Vec<String>,
    pub(super) points: Vec<GridPoint>,
    pub(super) seeds: Seeds,
    pub(super) columns: Columns,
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
    let Some(Value::Table(sweep)) = doc.remove("sweep") else {
        return Err(SweepError::Table(vec![format!(
            "{file}: sweep: the scenario has no [sweep] table"
        )]));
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
        points.push(grid_point(&doc, &keys, &lists, point, path)?);
    }
    let columns = columns(&points)?;
    Ok(SweepPlan {
        name: base.name.clone(),
        fingerprint: fingerprint(text),
        keys,
        points,
        seeds,
        columns,
    })
}

/// Grid point `point` of the `keys` and their value `lists`: the document `doc` with the
/// point's values written in, validated.
fn grid_point(
    doc: &Table,
    keys: &[String],
    lists: &[Vec<Value>],
    point: u64,
    path: &Path,
) -> Result<GridPoint, SweepError> {
    let file = path.display();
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
    let point_error = |error: ScenarioError| SweepError::Point {
        point,
        values: keys
            .iter()
            .zip(&values)
            .map(|(k, v)| format!("{k} = {v}"))
            .collect::<Vec<_>>()
            .join(", "),
        error,
    };
    let text_p = toml::to_string(&doc_p).map_err(|e| {
        point_error(ScenarioError::Invalid(vec![crate::Problem {
            file: path.to_path_buf(),
            line: None,
            key: String::new(),
            message: format!("cannot write the document: {e}"),
        }]))
    })?;
    let scenario = parse_scenario(&text_p, path).map_err(|e| point_error(without_lines(e)))?;
    Ok(GridPoint { values, scenario })
}

/// The seeds of every grid point, without materialising `seeds = N`.
#[derive(Debug, Clone, PartialEq, Eq)]
pub(super) enum Seeds {
    /// `first, first + 1, ...` (wrapping), `count` of them.
    Range { first: u64, count: u64 },
    /// An explicit list.
    List(Vec<u64>),
}

impl Seeds {
    /// How many seeds.
    pub(super) fn len(&self) -> u64 {
        match self {
            Self::Range { count, .. } => *count,
            Self::List(l) => l.len() as u64,
        }
    }

    /// The `i`-th seed.
    pub(super) fn get(&self, i: u64) -> Option<u64> {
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

/// The flag and metric columns, the same for every point.
fn columns(points: &[GridPoint]) -> Result<Columns, SweepError> {
    let Some(first) = points.first().map(|p| Columns::of(&p.scenario)) else {
        return Ok(Columns {
            flags: Vec::new(),
            metrics: Vec::new(),
        });
    };
    for (i, p) in points.iter().enumerate() {
        if Columns::of(&p.scenario) != first {
            return Err(SweepError::Table(vec![format!(
                "{}: sweep: point {i} has other UAVs (names or count) than point 0; \
                 runs.csv needs the same columns for every point",
                p.scenario.source().display()
            )]));
        }
    }
    Ok(first)
}
