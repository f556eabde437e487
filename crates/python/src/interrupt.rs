//! Long Rust loops without the GIL that still stop on Ctrl-C: the loop calls [`Watch::poll`]
//! often; every [`CHECK_EVERY`] it takes the GIL and runs Python's signal handlers, and a
//! raised exception (`KeyboardInterrupt`) unwinds the loop with [`Interrupted`].

use std::panic::{self, AssertUnwindSafe};
use std::sync::Mutex;
use std::time::{Duration, Instant};

use pyo3::prelude::*;

/// How often a running loop looks at Python's signals.
pub const CHECK_EVERY: Duration = Duration::from_millis(50);

/// The unwinding payload that stops a loop (raised with `resume_unwind`, so no panic
/// message is printed).
struct Interrupted;

/// What a watched loop polls.
pub struct Watch {
    last: Mutex<Instant>,
    error: Mutex<Option<PyErr>>,
}

impl Watch {
    pub fn new() -> Self {
        Self {
            last: Mutex::new(Instant::now()),
            error: Mutex::new(None),
        }
    }

    /// Runs Python's signal handlers if [`CHECK_EVERY`] has passed; unwinds the calling loop
    /// if one raised (or if another thread's poll did).
    pub fn poll(&self) {
        self.poll_flag();
        let due = match self.last.lock() {
            Ok(mut last) if last.elapsed() >= CHECK_EVERY => {
                *last = Instant::now();
                true
            }
            _ => false,
        };
        if due {
            self.check();
        }
    }

    /// Unwinds the calling loop if the watch was stopped (for loops on threads that
    /// cannot run Python's signal handlers: only the main thread can).
    pub fn poll_flag(&self) {
        if self.error.lock().map_or(true, |e| e.is_some()) {
            panic::resume_unwind(Box::new(Interrupted));
        }
    }

    /// Stops the watched loop with `error` (raised by whoever runs it).
    pub fn stop(&self, error: PyErr) {
        if let Ok(mut slot) = self.error.lock() {
            slot.get_or_insert(error);
        }
    }

    /// Runs Python's signal handlers now (with the GIL); unwinds if one raised.
    pub fn check(&self) {
        if let Err(e) = Python::attach(|py| py.check_signals()) {
            self.stop(e);
            panic::resume_unwind(Box::new(Interrupted));
        }
    }

    /// Runs `body` (which polls this watch), returning its value, the exception a signal
    /// handler raised, or a `RuntimeError` for any other panic.
    pub fn run<T>(&self, body: impl FnOnce() -> T) -> PyResult<T> {
        match panic::catch_unwind(AssertUnwindSafe(body)) {
            Ok(v) => Ok(v),
            Err(payload) => Err(self.error_of(payload)),
        }
    }

    /// The Python error for an unwinding `payload`.
    pub fn error_of(&self, payload: Box<dyn std::any::Any + Send>) -> PyErr {
        let raised = self.error.lock().ok().and_then(|mut e| e.take());
        match raised {
            Some(e) => e,
            None => {
                let what = payload
                    .downcast_ref::<&str>()
                    .map(|s| (*s).to_owned())
                    .or_else(|| payload.downcast_ref::<String>().cloned())
                    .unwrap_or_else(|| "a panic".into());
                pyo3::exceptions::PyRuntimeError::new_err(format!("internal error: {what}"))
            }
        }
    }
}
