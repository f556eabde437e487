//! Coverage probability of a uniform target-uncertainty disc by a circular field of view
//! (Prop. 4, eq. 13-16), and the formula exactly as the paper prints it, for comparison.
//!
//! # Where the paper is wrong
//!
//! With `R_c` the field-of-view radius, `R_t` the uncertainty radius and `d_0` the distance
//! of the centres (eq. 14), the paper defines (text before Prop. 4)
//!
//! ```text
//! theta_1 = 2 acos((R_c^2 + d_0^2 - R_t^2) / (2 R_c d_0)),
//! theta_2 = 2 acos((R_t^2 + d_0^2 - R_c^2) / (2 R_t d_0)),
//! s_1 = 1/2 [theta_2 - sin theta_2] R_t^2 + 1/2 [theta_1 - sin theta_1] R_c^2,
//! s_2 = 1/2 [theta_2 - sin theta_2] R_t^2 - 1/2 [theta_1 - sin theta_1] R_c^2.
//! ```
//!
//! With the principal value of `acos` (in `[0, pi]`) these angles are the central angles of
//! the two circular segments that make up the lens, and `s_1` *is* the lens area for every
//! `|R_c - R_t| < d_0 < R_c + R_t`: the single expression `Pr = s_1 / (pi R_t^2)` is right
//! in the whole overlapping range. The paper instead switches branches below
//! `sqrt(|R_c^2 - R_t^2|)`, and those "otherwise" branches are wrong as printed:
//!
//! 1. **Eq. 15, second line** (`R_c >= R_t`, `d_0 < sqrt(R_c^2 - R_t^2)`): there
//!    `theta_2 > pi` (the chord passes on the far side of the target centre), and
//!    `1 - s_2 / (pi R_t^2)` equals the true value only at `theta_2 = pi`. Example: `R_c = 10`,
//!    `R_t = 5`, `d_0 = 6` gives 0.166 printed, 0.932 true.
//! 2. **Eq. 16, second line** (`R_c < R_t`, `d_0 < sqrt(R_t^2 - R_c^2)`): there
//!    `theta_1 > pi`, and `R_c^2/R_t^2 + s_2/(pi R_t^2)` is right only at `theta_1 = pi`.
//!    Example: `R_c = 5`, `R_t = 10`, `d_0 = 6` gives 0.042 printed, 0.232 true.
//!
//! Both branches become right if the reflex angle is replaced by its explement, i.e. if
//! `theta_i` is read as `2 acos(|...|)` (the central angle, at most `pi`, of the segment on
//! the *other* side of the chord). So the printed *sign* of `s_2` is right in both branches,
//! but the printed angle definitions do not match them.
//!
//! 3. **Containment of the field of view** (text after eq. 14): "in the case of no real
//!    solution from (13), the coverage probability is either one or zero" and the cases
//!    listed are `d_0 >= R_c + R_t` (zero) and `d_0 <= R_c - R_t` (one). When `R_c < R_t` and
//!    `d_0 <= R_t - R_c` the field of view lies inside the uncertainty disc, (13) has no real
//!    solution, and the coverage is `R_c^2 / R_t^2`, neither zero nor one; the printed `acos`
//!    arguments then leave `[-1, 1]`.
//!
//! [`coverage_probability`] implements the correct value; [`coverage_probability_paper_printed`]
//! keeps the printed one so tests and docs can show the discrepancy.

use glam::DVec2;
use standoff_geometry::{Circle, lens_area};
use std::f64::consts::PI;

/// Probability that a target uniformly distributed over a disc of radius
/// `uncertainty_radius_m` lies inside a circular field of view of radius `fov_radius_m` whose
/// centre is `distance_m` from the disc's centre (Prop. 4, eq. 13-16, corrected: see the
/// [module docs](self) for where the printed formula is wrong).
///
/// It is the lens area of the two discs divided by `pi R_t^2`, in `[0, 1]`.
///
/// Edge cases (all defined, never NaN):
/// - any NaN input gives `0`;
/// - negative radii count as `0`; the distance is taken by absolute value;
/// - `uncertainty_radius_m == 0` (a known point): `1` if `distance_m <= fov_radius_m`,
///   else `0`;
/// - `fov_radius_m == 0` with a positive uncertainty radius: `0` (a disc of zero area);
/// - infinite values: an infinite field of view covers any finite disc (`1`), an infinite
///   uncertainty disc or distance gives `0` unless the field of view is infinite as well and
///   the distance finite (`1` when both radii are infinite and the distance finite).
///
/// ```
/// use standoff_predict::coverage_probability;
/// // Field of view containing the uncertainty disc.
/// assert_eq!(coverage_probability(50.0, 10.0, 30.0), 1.0);
/// // Disjoint discs.
/// assert_eq!(coverage_probability(50.0, 10.0, 61.0), 0.0);
/// // Field of view inside the uncertainty disc: the area ratio.
/// assert!((coverage_probability(5.0, 10.0, 2.0) - 0.25).abs() < 1e-12);
/// // Equal discs at distance r: 2/3 - sqrt(3)/(2 pi).
/// let p = coverage_probability(1.0, 1.0, 1.0);
/// assert!((p - (2.0 / 3.0 - 3f64.sqrt() / (2.0 * std::f64::consts::PI))).abs() < 1e-12);
/// ```
pub fn coverage_probability(fov_radius_m: f64, uncertainty_radius_m: f64, distance_m: f64) -> f64 {
    if fov_radius_m.is_nan() || uncertainty_radius_m.is_nan() || distance_m.is_nan() {
        return 0.0;
    }
    let r_c = fov_radius_m.max(0.0);
    let r_t = uncertainty_radius_m.max(0.0);
    let d = distance_m.abs();
    if r_t == 0.0 {
        return if d <= r_c { 1.0 } else { 0.0 };
    }
    if r_c.is_infinite() {
        return if d.is_finite() { 1.0 } else { 0.0 };
    }
    if r_t.is_infinite() || d.is_infinite() || r_c == 0.0 {
        return 0.0;
    }
    if d + r_t <= r_c {
        return 1.0;
    }
    if d >= r_c + r_t {
        return 0.0;
    }
    // Scale to the uncertainty radius so the lens area is computed on O(1) numbers.
    let (ratio, d_scaled) = (r_c / r_t, d / r_t);
    if !(ratio.is_finite() && d_scaled.is_finite()) {
        // The disc is negligible against the field of view (ratio beyond f64): a point.
        return if d <= r_c { 1.0 } else { 0.0 };
    }
    // The lens of the two discs (eq. 13-14), by geometry's tangency-stable formula.
    let fov = Circle::new(DVec2::ZERO, ratio);
    let uncertainty = Circle::new(DVec2::new(d_scaled, 0.0), 1.0);
    let p = lens_area(&fov, &uncertainty) / PI;
    if p.is_nan() { 0.0 } else { p.clamp(0.0, 1.0) }
}

/// Prop. 4 exactly as printed in the paper (eq. 15-16 with the printed `theta_1`, `theta_2`,
/// `s_1`, `s_2`), kept to document the discrepancy; use [`coverage_probability`] instead.
///
/// Outside the overlapping range it follows the paper's text: `0` for `d >= R_c + R_t`, `1`
/// for `d <= R_c - R_t`. For `R_c < R_t` and `d <= R_t - R_c`, a case the paper does not
/// handle (its `acos` arguments leave `[-1, 1]`), this returns `NaN` to show that the
/// printed formula is undefined there. Radii must be positive.
///
/// ```
/// use standoff_predict::coverage::{coverage_probability_paper_printed, coverage_probability};
/// // Outer branch: the printed formula is right.
/// let (rc, rt) = (10.0, 5.0);
/// assert!((coverage_probability_paper_printed(rc, rt, 9.0) - coverage_probability(rc, rt, 9.0)).abs() < 1e-12);
/// // Inner branch of eq. 15: the printed formula is wrong (0.166 instead of 0.932).
/// assert!((coverage_probability_paper_printed(rc, rt, 6.0) - coverage_probability(rc, rt, 6.0)).abs() > 0.7);
/// ```
pub fn coverage_probability_paper_printed(
    fov_radius_m: f64,
    uncertainty_radius_m: f64,
    distance_m: f64,
) -> f64 {
    let (r_c, r_t, d) = (fov_radius_m, uncertainty_radius_m, distance_m);
    if d >= r_c + r_t {
        return 0.0;
    }
    if d <= r_c - r_t {
        return 1.0;
    }
    let theta_1 = 2.0 * ((r_c * r_c + d * d - r_t * r_t) / (2.0 * r_c * d)).acos();
    let theta_2 = 2.0 * ((r_t * r_t + d * d - r_c * r_c) / (2.0 * r_t * d)).acos();
    let seg_t = 0.5 * (theta_2 - theta_2.sin()) * r_t * r_t;
    let seg_c = 0.5 * (theta_1 - theta_1.sin()) * r_c * r_c;
    let s_1 = seg_t + seg_c;
    let s_2 = seg_t - seg_c;
    let disc_t = PI * r_t * r_t;
    if r_c >= r_t {
        if d >= (r_c * r_c - r_t * r_t).sqrt() {
            s_1 / disc_t
        } else {
            1.0 - s_2 / disc_t
        }
    } else if d >= (r_t * r_t - r_c * r_c).sqrt() {
        s_1 / disc_t
    } else {
        r_c * r_c / (r_t * r_t) + s_2 / disc_t
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_abs_diff_eq;

    #[test]
    fn containment_and_disjoint() {
        assert_eq!(coverage_probability(10.0, 4.0, 0.0), 1.0);
        assert_eq!(coverage_probability(10.0, 4.0, 6.0), 1.0);
        assert_eq!(coverage_probability(10.0, 4.0, 14.0), 0.0);
        assert_eq!(coverage_probability(10.0, 4.0, 100.0), 0.0);
        assert_abs_diff_eq!(coverage_probability(4.0, 10.0, 0.0), 0.16, epsilon = 1e-12);
        assert_abs_diff_eq!(coverage_probability(4.0, 10.0, 6.0), 0.16, epsilon = 1e-12);
    }

    #[test]
    fn half_plane_limit_of_a_huge_field_of_view() {
        // A field of view much larger than the disc whose edge passes through the disc centre
        // covers half of it.
        let r_c = 1.0e6;
        assert_abs_diff_eq!(coverage_probability(r_c, 1.0, r_c), 0.5, epsilon = 1e-5);
    }

    #[test]
    fn continuous_across_the_branch_distance() {
        for (r_c, r_t) in [(10.0, 5.0), (5.0, 10.0), (7.0, 7.5)] {
            let d_branch = f64::sqrt(f64::abs(r_c * r_c - r_t * r_t));
            let below = coverage_probability(r_c, r_t, d_branch - 1e-9);
            let above = coverage_probability(r_c, r_t, d_branch + 1e-9);
            assert_abs_diff_eq!(below, above, epsilon = 1e-8);
        }
    }

    #[test]
    fn monotone_non_increasing_in_distance() {
        for (r_c, r_t) in [(10.0, 5.0), (5.0, 10.0), (3.0, 3.0)] {
            let mut prev = 1.0;
            for k in 0..=400 {
                let d = k as f64 * 0.05;
                let p = coverage_probability(r_c, r_t, d);
                assert!(p <= prev + 1e-12, "rc {r_c} rt {r_t} d {d}");
                assert!((0.0..=1.0).contains(&p));
                prev = p;
            }
        }
    }

    #[test]
    fn degenerate_inputs_are_defined() {
        assert_eq!(coverage_probability(f64::NAN, 1.0, 1.0), 0.0);
        assert_eq!(coverage_probability(1.0, f64::NAN, 1.0), 0.0);
        assert_eq!(coverage_probability(1.0, 1.0, f64::NAN), 0.0);
        assert_eq!(coverage_probability(1.0, 0.0, 1.0), 1.0);
        assert_eq!(coverage_probability(1.0, 0.0, 1.5), 0.0);
        assert_eq!(coverage_probability(0.0, 1.0, 0.0), 0.0);
        assert_eq!(coverage_probability(-1.0, 1.0, 0.0), 0.0);
        assert_eq!(coverage_probability(10.0, 4.0, -3.0), 1.0);
        assert_eq!(coverage_probability(f64::INFINITY, 1.0, 1e300), 1.0);
        assert_eq!(coverage_probability(1.0, f64::INFINITY, 0.0), 0.0);
        assert_eq!(coverage_probability(1.0, 1.0, f64::INFINITY), 0.0);
        assert_eq!(coverage_probability(0.0, 0.0, 0.0), 1.0);
        // Ratios beyond f64.
        assert_eq!(coverage_probability(1e300, 1e-300, 1e299), 1.0);
        assert_eq!(coverage_probability(1e300, 1e-300, 2e300), 0.0);
        assert_eq!(coverage_probability(1e-300, 1e300, 0.0), 0.0);
        assert_eq!(
            coverage_probability(f64::MAX, f64::MAX, f64::MAX),
            coverage_probability(1.0, 1.0, 1.0)
        );
    }

    #[test]
    fn paper_printed_agrees_only_in_the_outer_branch() {
        // Outer branches agree.
        for (r_c, r_t, d) in [(10.0, 5.0, 9.0), (5.0, 10.0, 9.0), (10.0, 5.0, 12.0)] {
            assert_abs_diff_eq!(
                coverage_probability_paper_printed(r_c, r_t, d),
                coverage_probability(r_c, r_t, d),
                epsilon = 1e-12
            );
        }
        // Inner branches disagree (values from the module docs).
        assert_abs_diff_eq!(
            coverage_probability_paper_printed(10.0, 5.0, 6.0),
            0.166_291,
            epsilon = 1e-6
        );
        assert_abs_diff_eq!(
            coverage_probability_paper_printed(5.0, 10.0, 6.0),
            0.041_573,
            epsilon = 1e-6
        );
        assert!(coverage_probability_paper_printed(5.0, 10.0, 3.0).is_nan());
    }
}
