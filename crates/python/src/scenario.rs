//! `load_scenario`: a scenario from a TOML file or a dict, validated by `standoff-sim`, and
//! its errors as `standoff.ScenarioError`.

use std::path::{Path, PathBuf};
use std::sync::Arc;

use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};

use crate::ScenarioError;
use crate::convert;

/// The file name a scenario given as a dict has in messages.
pub const DICT_NAME: &str = "<dict>";

/// A validated scenario and the TOML text it was read from (what a sweep edits).
#[pyclass(name = "Scenario", module = "standoff", frozen)]
pub struct PyScenario {
    pub scenario: Arc<standoff_sim::Scenario>,
    /// The TOML text: the file's, or the dict's keys written as TOML.
    pub text: String,
    /// The file as named by the caller, or `<dict>` (under `base_dir`).
    pub path: PathBuf,
    /// Whether it came from a dict (its messages then carry no line numbers).
    pub from_dict: bool,
}

#[pymethods]
impl PyScenario {
    /// Scenario name.
    #[getter]
    fn name(&self) -> String {
        self.scenario.name.clone()
    }

    /// The file it was read from (`<dict>` for a dict).
    #[getter]
    fn path(&self) -> String {
        self.path.display().to_string()
    }

    /// The TOML text of the scenario.
    #[getter]
    fn toml(&self) -> String {
        self.text.clone()
    }

    /// Seed of the run (`sim.seed`).
    #[getter]
    fn seed(&self) -> u64 {
        self.scenario.sim().seed
    }

    /// Sample period (s).
    #[getter]
    fn dt_s(&self) -> f64 {
        self.scenario.sim().dt_s
    }

    /// Number of steps.
    #[getter]
    fn steps(&self) -> u64 {
        self.scenario.sim().steps
    }

    /// Simulated time (s).
    #[getter]
    fn duration_s(&self) -> f64 {
        self.scenario.sim().duration_s()
    }

    /// The UAVs' names, in scenario order.
    #[getter]
    fn uav_names(&self) -> Vec<String> {
        self.scenario
            .uavs()
            .iter()
            .map(|u| u.name.clone())
            .collect()
    }

    /// The UAVs' law keys, in scenario order.
    #[getter]
    fn laws(&self) -> Vec<&'static str> {
        self.scenario.uavs().iter().map(|u| u.law.key()).collect()
    }

    /// Wind velocity (m/s), `(east, north)`.
    #[getter]
    fn wind_m_s(&self) -> (f64, f64) {
        let w = self.scenario.wind_vel();
        (w.x, w.y)
    }

    /// Validation warnings.
    #[getter]
    fn warnings(&self) -> Vec<String> {
        self.scenario.warnings.clone()
    }

    /// The same scenario with another seed.
    fn with_seed(&self, seed: u64) -> Self {
        Self {
            scenario: Arc::new(standoff_sim::Scenario::clone(&self.scenario).with_seed(seed)),
            text: self.text.clone(),
            path: self.path.clone(),
            from_dict: self.from_dict,
        }
    }

    fn __repr__(&self) -> String {
        format!(
            "Scenario({:?}, {} UAV(s), {} steps of {} s, seed {})",
            self.scenario.name,
            self.scenario.uavs().len(),
            self.scenario.sim().steps,
            self.scenario.sim().dt_s,
            self.scenario.sim().seed
        )
    }
}

/// The Python error of a scenario error: its message, with the problems attached;
/// `drop_lines` drops their line numbers (for a dict they would point into the TOML written
/// from it).
pub fn scenario_error(
    py: Python<'_>,
    err: &standoff_sim::ScenarioError,
    drop_lines: bool,
) -> PyErr {
    let problems: Vec<standoff_sim::Problem> = err
        .problems()
        .iter()
        .cloned()
        .map(|mut p| {
            if drop_lines {
                p.line = None;
            }
            p
        })
        .collect();
    let message = if problems.is_empty() {
        err.to_string()
    } else {
        // As the error displays them: one problem per line.
        problems
            .iter()
            .map(ToString::to_string)
            .collect::<Vec<_>>()
            .join("\n")
    };
    let e = ScenarioError::new_err(message);
    let list = PyList::empty(py);
    for p in &problems {
        let d = PyDict::new(py);
        let filled = d
            .set_item("file", p.file.display().to_string())
            .and_then(|()| d.set_item("line", p.line))
            .and_then(|()| d.set_item("key", &p.key))
            .and_then(|()| d.set_item("message", &p.message))
            .and_then(|()| list.append(d));
        if filled.is_err() {
            break;
        }
    }
    // An exception instance takes attributes; if this fails the message still says it all.
    let _ = e.value(py).setattr("problems", list);
    e
}

/// A `ScenarioError` of one problem.
pub fn one_problem(py: Python<'_>, file: &Path, key: &str, message: &str) -> PyErr {
    scenario_error(
        py,
        &standoff_sim::ScenarioError::Invalid(vec![standoff_sim::Problem {
            file: file.to_path_buf(),
            line: None,
            key: key.to_owned(),
            message: message.to_owned(),
        }]),
        false,
    )
}

/// The name a dict scenario has in messages, under `base_dir` if given.
pub fn dict_path(base_dir: Option<PathBuf>) -> PathBuf {
    base_dir.map_or_else(|| PathBuf::from(DICT_NAME), |d| d.join(DICT_NAME))
}

/// A dict as TOML text, or the `ScenarioError` naming the key that cannot be TOML.
pub fn dict_text(py: Python<'_>, dict: &Bound<'_, PyAny>, path: &Path) -> PyResult<String> {
    let table = convert::table(dict, "").map_err(|e| one_problem(py, path, &e.key, &e.message))?;
    toml::to_string(&table).map_err(|e| one_problem(py, path, "", &e.to_string()))
}

/// Loads `source`: a `Scenario` (returned as is), a dict, or a path.
pub fn load(
    py: Python<'_>,
    source: &Bound<'_, PyAny>,
    base_dir: Option<PathBuf>,
) -> PyResult<Py<PyScenario>> {
    if let Ok(s) = source.cast::<PyScenario>() {
        return Ok(s.clone().unbind());
    }
    let loaded = if source.is_instance_of::<PyDict>() {
        let path = dict_path(base_dir);
        let text = dict_text(py, source, &path)?;
        let scenario =
            standoff_sim::parse_scenario(&text, &path).map_err(|e| scenario_error(py, &e, true))?;
        PyScenario {
            scenario: Arc::new(scenario),
            text,
            path,
            from_dict: true,
        }
    } else {
        let path: PathBuf = source.extract().map_err(|_| {
            pyo3::exceptions::PyTypeError::new_err(format!(
                "a scenario is a path, a dict or a standoff.Scenario, got {}",
                source
                    .get_type()
                    .name()
                    .map_or_else(|_| "?".into(), |n| n.to_string())
            ))
        })?;
        let path = match base_dir {
            Some(d) if path.is_relative() => d.join(path),
            _ => path,
        };
        let scenario =
            standoff_sim::load_scenario(&path).map_err(|e| scenario_error(py, &e, false))?;
        // Read again for sweeps: the text that was validated (it was just read whole).
        let text = std::fs::read_to_string(&path).map_err(|e| {
            scenario_error(
                py,
                &standoff_sim::ScenarioError::Read {
                    path: path.clone(),
                    source: e,
                },
                false,
            )
        })?;
        PyScenario {
            scenario: Arc::new(scenario),
            text,
            path,
            from_dict: false,
        }
    };
    Py::new(py, loaded)
}

/// Loads a scenario from a TOML file or a dict (see the package docs).
#[pyfunction]
#[pyo3(signature = (source, base_dir=None))]
pub fn load_scenario(
    py: Python<'_>,
    source: &Bound<'_, PyAny>,
    base_dir: Option<PathBuf>,
) -> PyResult<Py<PyScenario>> {
    load(py, source, base_dir)
}
