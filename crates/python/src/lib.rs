//! The native module `standoff._standoff` of the `standoff` Python package: scenarios from
//! TOML files or dicts, runs and sweeps of `standoff-sim` (the GIL released, Ctrl-C
//! honoured), and the guidance laws over numpy arrays.
//!
//! The Python package (`python/standoff`) wraps this module: it turns the raw columns into
//! numpy arrays, adds `to_pandas` and the progress bar, and holds the docstrings users read
//! with `help(standoff)`. Only that package is the public API; `_standoff.pyi` types this
//! module for it.

// PyO3's macros expand to unsafe code (FFI glue); this crate writes no unsafe block itself.
#![allow(unsafe_code)]

mod convert;
mod interrupt;
mod laws;
mod run;
mod scenario;
mod sweep;

use pyo3::prelude::*;

pyo3::create_exception!(
    _standoff,
    ScenarioError,
    pyo3::exceptions::PyValueError,
    "A scenario that cannot be loaded: its message lists every problem, one per line, as \
     `<file>: <key>: <what is wrong> (line N)`; `problems` holds them as dicts with the \
     keys `file`, `line`, `key` and `message`."
);

/// The native module.
#[pymodule]
fn _standoff(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add("ScenarioError", m.py().get_type::<ScenarioError>())?;
    m.add_class::<scenario::PyScenario>()?;
    m.add_class::<run::PyRun>()?;
    m.add_class::<sweep::PySweep>()?;
    m.add_function(wrap_pyfunction!(scenario::load_scenario, m)?)?;
    m.add_function(wrap_pyfunction!(run::run, m)?)?;
    m.add_function(wrap_pyfunction!(sweep::sweep, m)?)?;
    m.add_function(wrap_pyfunction!(laws::command, m)?)?;
    m.add_function(wrap_pyfunction!(laws::field, m)?)?;
    m.add_function(wrap_pyfunction!(laws::coverage_probability, m)?)?;
    m.add("LAWS", laws::law_keys())?;
    m.add("MODES", laws::MODE_KEYS.to_vec())?;
    Ok(())
}
