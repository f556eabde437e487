//! Errors of the predictor's constructors.

use thiserror::Error;

/// A bad parameter given to a constructor of this crate. Each message names the value and
/// why it is rejected.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum PredictError {
    /// A parameter that must be finite and strictly positive is not.
    #[error("{name} must be finite and > 0, got {value}")]
    NotPositive {
        /// The parameter's name, with its unit.
        name: &'static str,
        /// The rejected value.
        value: f64,
    },
    /// A parameter that must be finite and non-negative is not.
    #[error("{name} must be finite and >= 0, got {value}")]
    Negative {
        /// The parameter's name, with its unit.
        name: &'static str,
        /// The rejected value.
        value: f64,
    },
    /// A probability outside `[0, 1]` (or NaN).
    #[error("{name} must be a probability in [0, 1], got {value}")]
    NotAProbability {
        /// The parameter's name.
        name: &'static str,
        /// The rejected value.
        value: f64,
    },
    /// A lower limit above its upper limit.
    #[error("{name}: minimum {min} is above maximum {max}")]
    EmptyRange {
        /// The limited quantity, with its unit.
        name: &'static str,
        /// The lower limit.
        min: f64,
        /// The upper limit.
        max: f64,
    },
    /// A point or vector with a non-finite coordinate.
    #[error("{name} must have finite coordinates, got ({x}, {y})")]
    NotFinite {
        /// The quantity's name, with its unit.
        name: &'static str,
        /// Its x (east) coordinate.
        x: f64,
        /// Its y (north) coordinate.
        y: f64,
    },
    /// A particle count of zero.
    #[error("particle count must be at least 1, got 0")]
    NoParticles,
    /// Invalid road motion or map data, as reported by `standoff_targets`.
    #[error(transparent)]
    Target(#[from] standoff_targets::TargetError),
}

/// Checks that `value` is finite and `> 0`.
pub(crate) fn positive(name: &'static str, value: f64) -> Result<f64, PredictError> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(PredictError::NotPositive { name, value })
    }
}

/// Checks that `value` is finite and `>= 0`.
pub(crate) fn non_negative(name: &'static str, value: f64) -> Result<f64, PredictError> {
    if value.is_finite() && value >= 0.0 {
        Ok(value)
    } else {
        Err(PredictError::Negative { name, value })
    }
}

/// Checks that `value` is in `[0, 1]`.
pub(crate) fn probability(name: &'static str, value: f64) -> Result<f64, PredictError> {
    if (0.0..=1.0).contains(&value) {
        Ok(value)
    } else {
        Err(PredictError::NotAProbability { name, value })
    }
}

/// Checks that `min <= max` (both already validated).
pub(crate) fn range(name: &'static str, min: f64, max: f64) -> Result<(), PredictError> {
    if min <= max {
        Ok(())
    } else {
        Err(PredictError::EmptyRange { name, min, max })
    }
}

/// Checks that both coordinates of `v` are finite.
pub(crate) fn finite(name: &'static str, v: glam::DVec2) -> Result<glam::DVec2, PredictError> {
    if v.is_finite() {
        Ok(v)
    } else {
        Err(PredictError::NotFinite {
            name,
            x: v.x,
            y: v.y,
        })
    }
}
