//! The `f64` maths of the crate: the `std` methods with the `std` feature (bit-identical to
//! calling them directly), `libm` without it.
//!
//! Every transcendental call of the library code (the angle helpers come from
//! `standoff-geometry`, glam's own maths follows the same feature) goes through these functions, so a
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
    pub(crate) fn cbrt(x: f64) -> f64 {
        x.cbrt()
    }
    #[inline(always)]
    pub(crate) fn cos(x: f64) -> f64 {
        x.cos()
    }
    #[inline(always)]
    pub(crate) fn asin(x: f64) -> f64 {
        x.asin()
    }
    #[inline(always)]
    pub(crate) fn acos(x: f64) -> f64 {
        x.acos()
    }
    #[inline(always)]
    pub(crate) fn hypot(x: f64, y: f64) -> f64 {
        x.hypot(y)
    }
    #[inline(always)]
    pub(crate) fn ceil(x: f64) -> f64 {
        x.ceil()
    }
    /// `x^2`, as `x.powi(2)`.
    #[inline(always)]
    pub(crate) fn square(x: f64) -> f64 {
        x.powi(2)
    }
}

#[cfg(not(feature = "std"))]
mod imp {
    #[inline(always)]
    pub(crate) fn sqrt(x: f64) -> f64 {
        libm::sqrt(x)
    }
    #[inline(always)]
    pub(crate) fn cbrt(x: f64) -> f64 {
        libm::cbrt(x)
    }
    #[inline(always)]
    pub(crate) fn cos(x: f64) -> f64 {
        libm::cos(x)
    }
    #[inline(always)]
    pub(crate) fn asin(x: f64) -> f64 {
        libm::asin(x)
    }
    #[inline(always)]
    pub(crate) fn acos(x: f64) -> f64 {
        libm::acos(x)
    }
    #[inline(always)]
    pub(crate) fn hypot(x: f64, y: f64) -> f64 {
        libm::hypot(x, y)
    }
    #[inline(always)]
    pub(crate) fn ceil(x: f64) -> f64 {
        libm::ceil(x)
    }
    /// `x^2` (what `x.powi(2)` computes: one rounded product).
    #[inline(always)]
    pub(crate) fn square(x: f64) -> f64 {
        x * x
    }
}

pub(crate) use imp::*;
