//! The `f64` maths of the crate: the `std` methods with the `std` feature (bit-identical to
//! calling them directly), `libm` without it.
//!
//! Every transcendental call of the library code goes through these functions, so a
//! `#![no_std]` build needs nothing else. Results without `std` may differ from those with
//! it in the last bits (a different maths library), never in the edge cases (NaN, zero,
//! infinity), which both follow IEEE 754 / C99.

#[cfg(feature = "std")]
mod imp {
    #[inline(always)]
    pub(crate) fn sqrt(x: f64) -> f64 {
        x.sqrt()
    }
    #[inline(always)]
    pub(crate) fn sin(x: f64) -> f64 {
        x.sin()
    }
    #[inline(always)]
    pub(crate) fn sin_cos(x: f64) -> (f64, f64) {
        x.sin_cos()
    }
    #[inline(always)]
    pub(crate) fn atan2(y: f64, x: f64) -> f64 {
        y.atan2(x)
    }
    #[inline(always)]
    pub(crate) fn hypot(x: f64, y: f64) -> f64 {
        x.hypot(y)
    }
    #[inline(always)]
    pub(crate) fn rem_euclid(x: f64, m: f64) -> f64 {
        x.rem_euclid(m)
    }
}

#[cfg(not(feature = "std"))]
mod imp {
    #[inline(always)]
    pub(crate) fn sqrt(x: f64) -> f64 {
        libm::sqrt(x)
    }
    #[inline(always)]
    pub(crate) fn sin(x: f64) -> f64 {
        libm::sin(x)
    }
    /// `(sin x, cos x)`, as `f64::sin_cos` (two calls, not `libm::sincos`).
    #[inline(always)]
    pub(crate) fn sin_cos(x: f64) -> (f64, f64) {
        (libm::sin(x), libm::cos(x))
    }
    #[inline(always)]
    pub(crate) fn atan2(y: f64, x: f64) -> f64 {
        libm::atan2(y, x)
    }
    #[inline(always)]
    pub(crate) fn hypot(x: f64, y: f64) -> f64 {
        libm::hypot(x, y)
    }
    /// `f64::rem_euclid`, with the same expression as `std`'s.
    #[inline(always)]
    pub(crate) fn rem_euclid(x: f64, m: f64) -> f64 {
        let r = x % m;
        if r < 0.0 { r + m.abs() } else { r }
    }
}

pub(crate) use imp::*;
