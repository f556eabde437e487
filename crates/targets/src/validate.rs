//! Private parameter checks shared by the constructors.

use glam::DVec2;

use crate::TargetError;

/// `value` must be finite.
pub(crate) fn finite(name: &'static str, value: f64) -> Result<f64, TargetError> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(TargetError::InvalidParameter {
            name,
            value,
            reason: "must be finite",
        })
    }
}

/// `value` must be finite and `>= 0`.
pub(crate) fn non_negative(name: &'static str, value: f64) -> Result<f64, TargetError> {
    if value.is_finite() && value >= 0.0 {
        Ok(value)
    } else {
        Err(TargetError::InvalidParameter {
            name,
            value,
            reason: "must be finite and >= 0",
        })
    }
}

/// `value` must be a probability in `[0, 1]`.
pub(crate) fn probability(name: &'static str, value: f64) -> Result<f64, TargetError> {
    if (0.0..=1.0).contains(&value) {
        Ok(value)
    } else {
        Err(TargetError::InvalidParameter {
            name,
            value,
            reason: "must be a probability in [0, 1]",
        })
    }
}

/// `p` must have finite coordinates; `name` says which point it is.
pub(crate) fn point(name: impl FnOnce() -> String, p: DVec2) -> Result<DVec2, TargetError> {
    if p.is_finite() {
        Ok(p)
    } else {
        Err(TargetError::NonFinitePoint {
            name: name(),
            x: p.x,
            y: p.y,
        })
    }
}
