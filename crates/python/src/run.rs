//! `run`: one simulation without the GIL, stopped by Ctrl-C, and its results: the summary
//! JSON, the trajectory as typed columns, and the CLI's files.

use std::path::PathBuf;
use std::sync::Arc;

use pyo3::prelude::*;
use pyo3::types::PyBytes;

use crate::interrupt::Watch;
use crate::scenario::{self, PyScenario};
use standoff_sim::{RunResult, UavSample};

/// Steps between two looks at the clock (the run checks Python's signals every
/// [`crate::interrupt::CHECK_EVERY`]).
const POLL_EVERY_STEPS: u64 = 16;

/// The results of one run.
#[pyclass(name = "RunResult", module = "standoff", frozen)]
pub struct PyRun {
    result: Arc<RunResult>,
}

/// One column of the trajectory: its values in the dtype numpy reads them as.
enum Column {
    F64(Vec<f64>),
    Bool(Vec<bool>),
    I64(Vec<i64>),
    Str(Vec<&'static str>),
}

impl Column {
    /// `(kind, data)`: `f8`, `?` or `i8` with the native-endian bytes, or `U` with a list of
    /// strings.
    fn into_py(self, py: Python<'_>) -> PyResult<(&'static str, Py<PyAny>)> {
        Ok(match self {
            Self::F64(v) => {
                let bytes: Vec<u8> = v.iter().flat_map(|x| x.to_ne_bytes()).collect();
                ("f8", PyBytes::new(py, &bytes).into_any().unbind())
            }
            Self::Bool(v) => {
                let bytes: Vec<u8> = v.iter().map(|&b| u8::from(b)).collect();
                ("?", PyBytes::new(py, &bytes).into_any().unbind())
            }
            Self::I64(v) => {
                let bytes: Vec<u8> = v.iter().flat_map(|x| x.to_ne_bytes()).collect();
                ("i8", PyBytes::new(py, &bytes).into_any().unbind())
            }
            Self::Str(v) => ("U", v.into_pyobject(py)?.into_any().unbind()),
        })
    }
}

/// The trajectory's columns: the CSV's (`standoff_sim::trajectory_csv`, same names, same
/// units, the same optional groups) at full precision, NaN where the CSV has an empty field,
/// plus `uav<i>_cmd_speed_m_s`, `uav<i>_heading_rad` and `uav<i>_cmd_heading_rad`.
fn columns(result: &RunResult) -> Vec<(String, Column)> {
    let t = &result.trajectory;
    let n = t.uav_count();
    let first = t.first();
    let tracked = first.is_some_and(|s| s.uavs.iter().any(|u| u.track.is_some()));
    let cloud_modes = first.is_some_and(|s| {
        s.uavs
            .iter()
            .any(|u| u.track.is_some_and(|t| t.modes.is_some()))
    });
    let obstacles = !result.plot.obstacles.is_empty();
    let modes = result.summary.uavs.iter().any(|u| u.law == "tlvfg-plus");
    let team = result.summary.team.is_some();
    let mut cols: Vec<(String, Column)> = Vec::new();
    let head = |f: &dyn Fn(&standoff_sim::Sample<'_>) -> f64| -> Column {
        Column::F64(t.iter().map(|s| f(&s)).collect())
    };
    cols.push(("t_s".into(), head(&|s| s.t_s)));
    cols.push(("target_x_m".into(), head(&|s| s.target_pos.x)));
    cols.push(("target_y_m".into(), head(&|s| s.target_pos.y)));
    cols.push(("target_vx_m_s".into(), head(&|s| s.target_vel.x)));
    cols.push(("target_vy_m_s".into(), head(&|s| s.target_vel.y)));
    for i in 0..n {
        let f = |g: &dyn Fn(&UavSample) -> f64| Column::F64(t.uav(i).map(g).collect());
        let b = |g: &dyn Fn(&UavSample) -> bool| Column::Bool(t.uav(i).map(g).collect());
        let track = |g: &dyn Fn(&standoff_sim::TrackSample) -> Option<f64>| {
            Column::F64(
                t.uav(i)
                    .map(|u| u.track.as_ref().and_then(g).unwrap_or(f64::NAN))
                    .collect(),
            )
        };
        let name = |c: &str| format!("uav{i}_{c}");
        cols.push((name("x_m"), f(&|u| u.pos.x)));
        cols.push((name("y_m"), f(&|u| u.pos.y)));
        cols.push((name("heading_deg"), f(&|u| u.heading_rad.to_degrees())));
        cols.push((name("speed_m_s"), f(&|u| u.speed_m_s)));
        cols.push((name("range_m"), f(&|u| u.range_m)));
        cols.push((name("in_fov"), b(&|u| u.in_fov)));
        cols.push((name("detected"), b(&|u| u.detected)));
        cols.push((
            name("cmd_heading_deg"),
            f(&|u| u.cmd_heading_rad.to_degrees()),
        ));
        cols.push((name("feasible"), b(&|u| u.feasible)));
        cols.push((name("ref_x_m"), f(&|u| u.reference_pos.x)));
        cols.push((name("ref_y_m"), f(&|u| u.reference_pos.y)));
        // Not in the CSV: the commanded speed, and both headings as the loop has them.
        cols.push((name("cmd_speed_m_s"), f(&|u| u.cmd_speed_m_s)));
        cols.push((name("heading_rad"), f(&|u| u.heading_rad)));
        cols.push((name("cmd_heading_rad"), f(&|u| u.cmd_heading_rad)));
        if tracked {
            cols.push((name("est_x_m"), track(&|t| Some(t.estimate_pos.x))));
            cols.push((name("est_y_m"), track(&|t| Some(t.estimate_pos.y))));
            cols.push((name("est_spread_m"), track(&|t| Some(t.spread_m))));
            cols.push((name("dest_x_m"), track(&|t| t.destination.map(|d| d.x))));
            cols.push((name("dest_y_m"), track(&|t| t.destination.map(|d| d.y))));
            cols.push((
                name("searching"),
                b(&|u| u.track.is_some_and(|t| t.searching)),
            ));
        }
        if cloud_modes {
            cols.push((name("est_weight"), track(&|t| t.modes.map(|m| m.0))));
            cols.push((
                name("modes"),
                Column::I64(
                    t.uav(i)
                        .map(|u| {
                            u.track
                                .and_then(|t| t.modes)
                                .map_or(0, |m| i64::try_from(m.1).unwrap_or(i64::MAX))
                        })
                        .collect(),
                ),
            ));
        }
        if obstacles {
            cols.push((name("avoiding"), b(&|u| u.avoiding)));
        }
        if modes {
            cols.push((
                name("mode"),
                Column::Str(t.uav(i).map(|u| standoff_sim::mode_key(u.mode)).collect()),
            ));
        }
        if team {
            let member = |g: &dyn Fn(&standoff_sim::TeamSample) -> f64| {
                f(&|u| u.team.as_ref().map_or(f64::NAN, g))
            };
            cols.push((name("phase_deg"), member(&|m| m.phase_deg)));
            cols.push((name("circle_m"), member(&|m| m.circle_m)));
            cols.push((name("alive"), b(&|u| u.team.is_some_and(|m| m.alive))));
        }
    }
    cols
}

#[pymethods]
impl PyRun {
    /// The summary as the CLI's `summary.json` text.
    fn summary_json(&self) -> String {
        standoff_sim::summary_json(&self.result)
    }

    /// The trajectory as the CLI's `trajectory.csv` text.
    fn trajectory_csv(&self) -> String {
        standoff_sim::trajectory_csv(&self.result)
    }

    /// The trajectory columns: `(name, kind, data)` with kind `f8`, `?`, `i8` (data: bytes)
    /// or `U` (data: a list of str).
    fn columns(&self, py: Python<'_>) -> PyResult<Vec<(String, &'static str, Py<PyAny>)>> {
        columns(&self.result)
            .into_iter()
            .map(|(name, col)| {
                let (kind, data) = col.into_py(py)?;
                Ok((name, kind, data))
            })
            .collect()
    }

    /// The standoff radius of each UAV (m).
    fn standoff_radii_m(&self) -> Vec<f64> {
        self.result
            .summary
            .uavs
            .iter()
            .map(|u| u.standoff_radius_m)
            .collect()
    }

    /// The road segments of a road target's map (m): `(x0, y0, x1, y1)` each.
    fn roads_m(&self) -> Vec<(f64, f64, f64, f64)> {
        self.result
            .plot
            .roads
            .iter()
            .map(|(a, b)| (a.x, a.y, b.x, b.y))
            .collect()
    }

    /// Writes `trajectory.csv` and `summary.json` into `out_dir` (created if needed),
    /// atomically: the bytes `standoff run --out` writes for them.
    fn write(&self, py: Python<'_>, out_dir: PathBuf) -> PyResult<Vec<String>> {
        let result = Arc::clone(&self.result);
        let (csv, json) = py.detach(move || {
            (
                standoff_sim::trajectory_csv(&result),
                standoff_sim::summary_json(&result),
            )
        });
        write_files(
            &out_dir,
            &[
                ("trajectory.csv", csv.as_bytes()),
                ("summary.json", json.as_bytes()),
            ],
        )
    }
}

/// Writes `files` into `out_dir` atomically (`standoff_sim::write_outputs_atomic`), returning
/// their paths; an OSError naming the folder otherwise.
pub fn write_files(out_dir: &std::path::Path, files: &[(&str, &[u8])]) -> PyResult<Vec<String>> {
    standoff_sim::write_outputs_atomic(out_dir, files)
        .map(|()| {
            files
                .iter()
                .map(|(n, _)| out_dir.join(n).display().to_string())
                .collect()
        })
        .map_err(|e| {
            pyo3::exceptions::PyOSError::new_err(format!(
                "{}: cannot write the outputs: {e}",
                out_dir.display()
            ))
        })
}

/// Runs a scenario (a `Scenario`, a path or a dict) with `seed` (default: the scenario's).
#[pyfunction]
#[pyo3(signature = (scenario, seed=None, base_dir=None))]
pub fn run(
    py: Python<'_>,
    scenario: &Bound<'_, PyAny>,
    seed: Option<u64>,
    base_dir: Option<PathBuf>,
) -> PyResult<PyRun> {
    let loaded = scenario::load(py, scenario, base_dir)?;
    let loaded: &PyScenario = loaded.get();
    let scenario = match seed {
        Some(s) => Arc::new(standoff_sim::Scenario::clone(&loaded.scenario).with_seed(s)),
        None => Arc::clone(&loaded.scenario),
    };
    let watch = Watch::new();
    let result = py.detach(|| {
        watch.run(|| {
            standoff_sim::run_with_progress(&scenario, &mut |k| {
                if k % POLL_EVERY_STEPS == 0 {
                    watch.poll();
                }
            })
        })
    })?;
    Ok(PyRun {
        result: Arc::new(result),
    })
}
