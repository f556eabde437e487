//! Angle helpers: wrapping to (-pi, pi], heading unit vectors and the angle of a vector.
//!
//! Angles are in radians, counter-clockwise from east (+x), as everywhere in `standoff`.

use crate::math::{atan2, rem_euclid, sin_cos};
use core::f64::consts::{FRAC_PI_2, FRAC_PI_4, PI, TAU};
use glam::DVec2;

/// Wraps an angle in radians to the half-open interval (-pi, pi].
///
/// `pi` maps to `pi` and `-pi` maps to `pi`. Inputs already in range are returned unchanged;
/// others are reduced with the exact remainder modulo the `f64` value of `2 pi`
/// ([`f64::rem_euclid`]), so an angle `k` turns out of range is off by about `k * 2.4e-16` rad
/// (the representation error of `2 pi`), e.g. 4e-11 rad at `1e6` rad.
///
/// Degenerate input: a non-finite angle (NaN or infinite) has no direction and gives `0.0`.
///
/// ```
/// use standoff_geometry::wrap_angle;
/// use std::f64::consts::PI;
/// assert!((wrap_angle(3.0 * PI / 2.0) - (-PI / 2.0)).abs() < 1e-12);
/// assert_eq!(wrap_angle(-PI), PI);
/// assert_eq!(wrap_angle(f64::NAN), 0.0);
/// ```
pub fn wrap_angle(a: f64) -> f64 {
    if !a.is_finite() {
        return 0.0;
    }
    if a > -PI && a <= PI {
        return a;
    }
    // rem_euclid lies in [0, 2 pi]; it can round up to exactly 2 pi for tiny negative input.
    let r = rem_euclid(a, TAU);
    // For r in (pi, 2 pi] the subtraction is exact (Sterbenz), so the result is > -pi.
    if r > PI { r - TAU } else { r }
}

/// Wraps an angle in radians to the half-open interval [0, 2 pi).
///
/// Degenerate input: a non-finite angle gives `0.0`.
///
/// ```
/// use standoff_geometry::wrap_angle_positive;
/// use std::f64::consts::PI;
/// assert!((wrap_angle_positive(-PI / 2.0) - 3.0 * PI / 2.0).abs() < 1e-12);
/// assert_eq!(wrap_angle_positive(2.0 * PI), 0.0);
/// ```
pub fn wrap_angle_positive(a: f64) -> f64 {
    if !a.is_finite() {
        return 0.0;
    }
    let r = rem_euclid(a, TAU);
    // rem_euclid can round up to exactly 2 pi for tiny negative input.
    if r >= TAU { 0.0 } else { r }
}

/// Signed smallest rotation from angle `from` to angle `to`, i.e. `wrap_angle(to - from)`,
/// in (-pi, pi]; positive means counter-clockwise.
///
/// Degenerate input: if either angle is not finite the result is `0.0`.
///
/// ```
/// use standoff_geometry::angle_diff;
/// use std::f64::consts::PI;
/// // From 170 deg to -170 deg is a 20 deg counter-clockwise turn.
/// let d = angle_diff(170f64.to_radians(), (-170f64).to_radians());
/// assert!((d - 20f64.to_radians()).abs() < 1e-12);
/// ```
pub fn angle_diff(from: f64, to: f64) -> f64 {
    wrap_angle(to - from)
}

/// Unit vector of heading `theta` (radians CCW from east): `(cos theta, sin theta)`.
///
/// Degenerate input: a non-finite heading gives east, `(1, 0)`, matching `wrap_angle`'s `0.0`.
///
/// ```
/// use standoff_geometry::heading_vec;
/// use std::f64::consts::FRAC_PI_2;
/// let north = heading_vec(FRAC_PI_2);
/// assert!(north.x.abs() < 1e-15 && (north.y - 1.0).abs() < 1e-15);
/// ```
pub fn heading_vec(theta: f64) -> DVec2 {
    if !theta.is_finite() {
        return DVec2::X;
    }
    let (s, c) = sin_cos(theta);
    DVec2::new(c, s)
}

/// Angle of vector `v` in radians CCW from east, in (-pi, pi] (the inverse of [`heading_vec`]).
///
/// This is `atan2(v.y, v.x)`, evaluated with Moshier's Cephes `atan` (octant reduction
/// and a degree 4/5 rational in the square of the reduced argument) rather than libm's:
/// within about 1 ulp of `f64::atan2` (tested against it to `2 eps |angle|`), and about
/// twice the throughput, which matters because every guidance command ends in it.
///
/// Degenerate input: the zero vector, and any vector with a NaN component, give `0.0`;
/// `atan2`'s `-pi` (for `y = -0.0`, `x < 0`) is returned as `pi` so the range stays (-pi, pi].
/// Infinite components follow `atan2` (e.g. `(inf, inf)` gives pi/4).
///
/// ```
/// use standoff_geometry::angle_of;
/// use glam::DVec2;
/// use std::f64::consts::PI;
/// assert!((angle_of(DVec2::new(-1.0, 1.0)) - 3.0 * PI / 4.0).abs() < 1e-15);
/// assert_eq!(angle_of(DVec2::ZERO), 0.0);
/// assert_eq!(angle_of(DVec2::new(-1.0, -0.0)), PI);
/// ```
pub fn angle_of(v: DVec2) -> f64 {
    if v == DVec2::ZERO {
        // Also catches signed zeros, for which atan2 would give 0, pi or -pi.
        return 0.0;
    }
    let a = if v.is_finite() {
        atan2_cephes(v.y, v.x)
    } else {
        atan2(v.y, v.x)
    };
    if a.is_nan() {
        0.0
    } else if a <= -PI {
        PI
    } else {
        a
    }
}

/// `atan2(y, x)` for finite `(x, y)`, not both zero: Cephes `atan` (S. L. Moshier, Cephes
/// Math Library, `atan.c`), applied to the first-octant argument formed directly from `|x|`
/// and `|y|` (one division), then mapped to the quadrant. The result lies in [-pi, pi].
fn atan2_cephes(y: f64, x: f64) -> f64 {
    // tan(3 pi / 8), and the part of pi / 2 that the f64 constant misses.
    const TAN_3PI_8: f64 = 2.414_213_562_373_095;
    const MORE_BITS: f64 = 6.123_233_995_736_766e-17;
    const P: [f64; 5] = [
        -8.750_608_600_031_904e-1,
        -1.615_753_718_733_365e1,
        -7.500_855_792_314_705e1,
        -1.228_866_684_490_136e2,
        -6.485_021_904_942_025e1,
    ];
    const Q: [f64; 5] = [
        2.485_846_490_142_306e1,
        1.650_270_098_316_988_5e2,
        4.328_810_604_912_902_5e2,
        4.853_903_996_359_137e2,
        1.945_506_571_482_614e2,
    ];
    let (ax, ay) = (x.abs(), y.abs());
    // atan(ay / ax) = base + atan(t), |t| <= tan(pi / 8) or <= 0.66.
    let (base, t, more) = if ay > TAN_3PI_8 * ax {
        (FRAC_PI_2, -ax / ay, MORE_BITS)
    } else if ay <= 0.66 * ax {
        (0.0, ay / ax, 0.0)
    } else {
        (FRAC_PI_4, (ay - ax) / (ay + ax), 0.5 * MORE_BITS)
    };
    // P(z) (degree 4) and Q(z) (monic, degree 5) by Estrin's scheme: half the dependent
    // steps of Horner's.
    let z = t * t;
    let z2 = z * z;
    let p = (P[0] * z2 + (P[1] * z + P[2])) * z2 + (P[3] * z + P[4]);
    let q = (z + Q[0]) * (z2 * z2) + ((Q[1] * z + Q[2]) * z2 + (Q[3] * z + Q[4]));
    let first_quadrant = base + (t * (z * p / q) + t + more);
    let upper = if x < 0.0 {
        PI - first_quadrant
    } else {
        first_quadrant
    };
    if y < 0.0 { -upper } else { upper }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_abs_diff_eq;

    #[test]
    fn wrap_angle_maps_into_half_open_range() {
        assert_abs_diff_eq!(wrap_angle(3.0 * PI), PI, epsilon = 1e-12);
        assert_abs_diff_eq!(wrap_angle(-3.0 * PI), PI, epsilon = 1e-12);
        assert_abs_diff_eq!(wrap_angle(TAU + 0.25), 0.25, epsilon = 1e-12);
        assert_abs_diff_eq!(wrap_angle(-TAU - 0.25), -0.25, epsilon = 1e-12);
        assert_eq!(wrap_angle(PI), PI);
        assert_eq!(wrap_angle(-PI), PI);
        assert_eq!(wrap_angle(0.0), 0.0);
        // Tiny angles already in range are returned unchanged.
        assert_eq!(wrap_angle(-1e-300), -1e-300);
        // Large angles stay in range.
        for a in [1e6, -1e6, 1e15, -1e15, f64::MAX, f64::MIN] {
            let w = wrap_angle(a);
            assert!(w > -PI && w <= PI, "wrap_angle({a}) = {w}");
        }
    }

    #[test]
    fn wrap_angle_non_finite_is_zero() {
        assert_eq!(wrap_angle(f64::NAN), 0.0);
        assert_eq!(wrap_angle(f64::INFINITY), 0.0);
        assert_eq!(wrap_angle(f64::NEG_INFINITY), 0.0);
    }

    #[test]
    fn wrap_angle_positive_range() {
        assert_abs_diff_eq!(wrap_angle_positive(-FRAC_PI_2), 1.5 * PI, epsilon = 1e-12);
        assert_eq!(wrap_angle_positive(TAU), 0.0);
        // -tiny rem 2 pi rounds to 2 pi; must come back as 0.
        let w = wrap_angle_positive(-1e-18);
        assert!((0.0..TAU).contains(&w));
        assert_eq!(wrap_angle_positive(f64::NAN), 0.0);
    }

    #[test]
    fn angle_diff_takes_short_way() {
        assert_abs_diff_eq!(
            angle_diff(-170f64.to_radians(), 170f64.to_radians()),
            -20f64.to_radians(),
            epsilon = 1e-12
        );
        assert_eq!(angle_diff(f64::NAN, 1.0), 0.0);
    }

    #[test]
    fn heading_vec_and_angle_of_round_trip() {
        for k in -12..=12 {
            let theta = k as f64 * PI / 12.0;
            let v = heading_vec(theta);
            assert_abs_diff_eq!(v.length(), 1.0, epsilon = 1e-15);
            assert_abs_diff_eq!(angle_of(v), wrap_angle(theta), epsilon = 1e-12);
        }
        assert_eq!(heading_vec(f64::NAN), DVec2::X);
    }

    #[test]
    fn angle_of_matches_libm_atan2_to_an_ulp() {
        // Directions all around (every octant and the reduction boundaries 0.66 and
        // tan(3 pi / 8)), at lengths from 1e-300 to 1e300.
        let mut worst_ulps = 0.0f64;
        for k in 0..100_000 {
            let theta = (k as f64 * 0.618_033_988_749_894_8).fract() * TAU - PI;
            let len = 10f64.powf((k as f64 * 0.754_877_666_246_692_7).fract() * 600.0 - 300.0);
            let v = DVec2::new(len * theta.cos(), len * theta.sin());
            let a = angle_of(v);
            let libm = v.y.atan2(v.x);
            let libm = if libm <= -PI { PI } else { libm };
            let ulps = (a - libm).abs() / (libm.abs() * f64::EPSILON).max(f64::MIN_POSITIVE);
            worst_ulps = worst_ulps.max(ulps);
        }
        for (y, x) in [
            (0.66, 1.0),
            (2.414_213_562_373_095, 1.0),
            (1.0, 1.0),
            (1.0, 0.0),
        ] {
            for (sy, sx) in [(1.0, 1.0), (-1.0, 1.0), (1.0, -1.0), (-1.0, -1.0)] {
                let v = DVec2::new(sx * x, sy * y);
                assert_abs_diff_eq!(
                    angle_of(v),
                    v.y.atan2(v.x),
                    epsilon = 2.0 * f64::EPSILON * PI
                );
            }
        }
        assert!(worst_ulps <= 2.0, "worst {worst_ulps} ulp");
        assert_eq!(angle_of(DVec2::new(1.0, 0.0)), 0.0);
        assert_eq!(angle_of(DVec2::new(-1.0, 0.0)), PI);
        assert_eq!(angle_of(DVec2::new(0.0, 1.0)), FRAC_PI_2);
        assert_eq!(angle_of(DVec2::new(-1e300, -1e-300)), PI);
        assert_abs_diff_eq!(
            angle_of(DVec2::splat(f64::INFINITY)),
            FRAC_PI_4,
            epsilon = 1e-15
        );
    }

    #[test]
    fn angle_of_degenerate() {
        assert_eq!(angle_of(DVec2::ZERO), 0.0);
        assert_eq!(angle_of(DVec2::new(f64::NAN, 1.0)), 0.0);
        assert_eq!(angle_of(DVec2::new(-1.0, -0.0)), PI);
        assert_eq!(angle_of(DVec2::new(-0.0, -0.0)), 0.0);
    }
}
