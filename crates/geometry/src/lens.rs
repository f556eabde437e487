//! Intersection area of two discs (the lens of eq. 13-16) and the circular-segment area.

use crate::Circle;
use crate::intersect::chord;
use crate::math::{atan2, hypot, sin};
use core::f64::consts::{PI, TAU};

/// `theta - sin(theta)`, accurate for small `theta` (series below 0.5, where direct
/// evaluation would cancel).
fn theta_minus_sin(theta: f64) -> f64 {
    if theta < 0.5 {
        let t2 = theta * theta;
        // theta^3/3! - theta^5/5! + ... - theta^13/13!; truncation error < 2e-15 relative.
        let series = 1.0 / 6.0
            - t2 * (1.0 / 120.0
                - t2 * (1.0 / 5040.0
                    - t2 * (1.0 / 362_880.0 - t2 * (1.0 / 39_916_800.0 - t2 / 6_227_020_800.0))));
        theta * t2 * series
    } else {
        theta - sin(theta)
    }
}

/// Area (m^2) of the circular segment cut from a circle of `radius_m` by a chord subtending
/// the central angle `angle_rad`: `r^2 (theta - sin theta) / 2` (the terms of `s_1`, `s_2` in
/// Prop. 4 of the paper).
///
/// Angles above `pi` give the larger segment; `2 pi` gives the whole disc.
///
/// Edge cases: `angle_rad` is clamped to [0, 2 pi] (NaN counts as 0); a negative or NaN
/// radius counts as 0. Accurate for small angles (no cancellation in `theta - sin theta`).
///
/// ```
/// use standoff_geometry::circular_segment_area;
/// use std::f64::consts::PI;
/// // Half the unit disc.
/// assert!((circular_segment_area(1.0, PI) - PI / 2.0).abs() < 1e-15);
/// assert!((circular_segment_area(2.0, 2.0 * PI) - 4.0 * PI).abs() < 1e-12);
/// ```
pub fn circular_segment_area(radius_m: f64, angle_rad: f64) -> f64 {
    let r = radius_m.max(0.0);
    let theta = angle_rad.clamp(0.0, TAU);
    let theta = if theta.is_nan() { 0.0 } else { theta };
    let f = theta_minus_sin(theta);
    if f == 0.0 || r == 0.0 {
        return 0.0;
    }
    0.5 * r * r * f
}

/// Area (m^2) of the intersection of the closed discs of `a` and `b` (the lens of eq. 13-16).
///
/// For partial overlap, `|r_a - r_b| < d < r_a + r_b`, the area is the sum of the two circular
/// segments cut by the common chord, `s_1` of Prop. 4:
/// `s_1 = r_a^2 (theta_a - sin theta_a) / 2 + r_b^2 (theta_b - sin theta_b) / 2`, with each
/// central angle `theta = 2 atan2(h, x)` from the chord geometry of
/// [`crate::circle_circle_intersections`] (`h` half chord, `x` signed distance of the centre
/// to the chord). This equals the paper's law-of-cosines angles `2 acos(..)` but stays
/// accurate near tangency, where `acos` of a value near 1 loses half the digits.
///
/// Paper note (Prop. 4, eq. 15-16): with the angles as printed, `theta = 2 acos(..)` with
/// `acos` in [0, pi], `s_1` alone is the lens area in every partial-overlap case; the
/// second branches (`1 - s_2 / (pi R_t^2)` in eq. 15 and `R_c^2 / R_t^2 + s_2 / (pi R_t^2)` in
/// eq. 16) agree with it only if the angle of the smaller circle is read as `2 pi - theta`
/// (the non-reflex angle). Evaluated with the printed formulas they are wrong; the unit tests
/// `paper_second_branch_needs_reflex_complement` (eq. 15) and
/// `paper_eq16_second_branch_needs_reflex_complement` (eq. 16) show it.
///
/// Edge cases (exact values, continuous with the partial-overlap formula):
/// - `d >= r_a + r_b` (apart or externally touching): exactly `0`.
/// - `d <= |r_a - r_b|` (one disc inside the other, internally touching, or concentric):
///   exactly `pi min(r_a, r_b)^2`.
/// - Zero radius (also negative or NaN): `0`. An infinite radius: the other disc's area.
/// - Non-finite centres, or centres so far apart that `d` overflows: `0`.
///
/// The result is symmetric in `a`, `b` bit for bit and clamped to [0, pi min(r_a, r_b)^2].
/// It can overflow to `+inf` only if the smaller disc's area does.
///
/// ```
/// use standoff_geometry::{lens_area, Circle};
/// use glam::DVec2;
/// use std::f64::consts::PI;
/// // Two unit discs whose centres are one radius apart: 2 pi / 3 - sqrt(3) / 2.
/// let a = Circle::new(DVec2::ZERO, 1.0);
/// let b = Circle::new(DVec2::new(1.0, 0.0), 1.0);
/// assert!((lens_area(&a, &b) - (2.0 * PI / 3.0 - 3f64.sqrt() / 2.0)).abs() < 1e-14);
/// assert_eq!(lens_area(&a, &Circle::new(DVec2::new(2.0, 0.0), 1.0)), 0.0);
/// ```
pub fn lens_area(a: &Circle, b: &Circle) -> f64 {
    let (ra, rb) = (a.effective_radius(), b.effective_radius());
    if !(a.center.is_finite() && b.center.is_finite()) {
        return 0.0;
    }
    let delta = b.center - a.center;
    let d = hypot(delta.x, delta.y);
    let r_min = ra.min(rb);
    if !d.is_finite() || r_min == 0.0 {
        return 0.0;
    }
    let full = PI * r_min * r_min;
    if r_min.is_infinite() || d <= (ra - rb).abs() {
        return full;
    }
    if d >= ra + rb {
        return 0.0;
    }
    let c = chord(ra, rb, d);
    let (sa, sb) = (ra / c.scale, rb / c.scale);
    let theta_a = 2.0 * atan2(c.h, c.x_a);
    let theta_b = 2.0 * atan2(c.h, c.x_b);
    let scaled = circular_segment_area(sa, theta_a) + circular_segment_area(sb, theta_b);
    if scaled == 0.0 {
        return 0.0;
    }
    (scaled * c.scale * c.scale).clamp(0.0, full)
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::{assert_abs_diff_eq, assert_relative_eq};
    use glam::DVec2;

    /// Lens area by the midpoint rule over horizontal strips (circles centred on the x axis).
    fn lens_by_strips(ra: f64, rb: f64, d: f64, n: usize) -> f64 {
        let lo = -ra.min(rb);
        let hi = ra.min(rb);
        let dy = (hi - lo) / n as f64;
        (0..n)
            .map(|i| {
                let y = lo + (i as f64 + 0.5) * dy;
                let wa = (ra * ra - y * y).max(0.0).sqrt();
                let wb = (rb * rb - y * y).max(0.0).sqrt();
                let left = (-wa).max(d - wb);
                let right = wa.min(d + wb);
                (right - left).max(0.0) * dy
            })
            .sum()
    }

    #[test]
    fn matches_numerical_integration() {
        for (ra, rb, d) in [
            (1.0, 1.0, 1.0),
            (3.0, 1.0, 2.5),
            (2.0, 5.0, 4.0),
            (1.0, 1.0, 1.9),
        ] {
            let a = Circle::new(DVec2::ZERO, ra);
            let b = Circle::new(DVec2::new(d, 0.0), rb);
            assert_relative_eq!(
                lens_area(&a, &b),
                lens_by_strips(ra, rb, d, 200_000),
                max_relative = 1e-6
            );
        }
    }

    #[test]
    fn tangency_limits_are_exact_and_continuous() {
        let a = Circle::new(DVec2::ZERO, 3.0);
        let b = |d: f64| Circle::new(DVec2::new(d, 0.0), 1.0);
        assert_eq!(lens_area(&a, &b(4.0)), 0.0);
        assert_eq!(lens_area(&a, &b(2.0)), PI);
        assert_eq!(lens_area(&a, &b(0.0)), PI);
        assert!(lens_area(&a, &b(4.0 - 1e-9)) < 1e-12);
        assert_abs_diff_eq!(lens_area(&a, &b(2.0 + 1e-9)), PI, epsilon = 1e-9);
    }

    #[test]
    fn small_lens_keeps_relative_accuracy() {
        // Two unit discs overlapping by eps = 1e-6; the lens is two equal segments.
        let eps = 1e-6;
        let a = Circle::new(DVec2::ZERO, 1.0);
        let b = Circle::new(DVec2::new(2.0 - eps, 0.0), 1.0);
        // Each segment has height eps/2: area = acos(1 - h) - (1 - h) sqrt(2h - h^2),
        // expanded: (4 sqrt(2)/3) h^1.5 (1 - 3h/20 + ...).
        let h: f64 = eps / 2.0;
        let seg = 4.0 * 2f64.sqrt() / 3.0 * h.powf(1.5) * (1.0 - 0.15 * h);
        assert_relative_eq!(lens_area(&a, &b), 2.0 * seg, max_relative = 1e-8);
    }

    #[test]
    fn degenerate_inputs() {
        let a = Circle::new(DVec2::ZERO, 2.0);
        assert_eq!(lens_area(&a, &Circle::point(DVec2::ZERO)), 0.0);
        assert_eq!(lens_area(&a, &Circle::new(DVec2::NAN, 1.0)), 0.0);
        let plane = Circle::new(DVec2::ONE, f64::INFINITY);
        assert_abs_diff_eq!(lens_area(&a, &plane), 4.0 * PI, epsilon = 1e-12);
        assert_eq!(lens_area(&plane, &plane), f64::INFINITY);
        let far = Circle::new(DVec2::new(f64::MAX, 0.0), 1.0);
        let far2 = Circle::new(DVec2::new(-f64::MAX, 0.0), 1.0);
        assert_eq!(lens_area(&far, &far2), 0.0);
        let huge = Circle::new(DVec2::ZERO, 1e300);
        let huge2 = Circle::new(DVec2::new(1e300, 0.0), 1e300);
        assert_eq!(lens_area(&huge, &huge2), f64::INFINITY);
    }

    #[test]
    fn symmetric_bit_for_bit() {
        let a = Circle::new(DVec2::new(0.3, -1.1), 2.7);
        let b = Circle::new(DVec2::new(2.9, 0.4), 1.3);
        assert_eq!(lens_area(&a, &b), lens_area(&b, &a));
    }

    #[test]
    fn segment_area_series_joins_direct_formula() {
        let below = circular_segment_area(1.0, 0.5 - 1e-12);
        let above = circular_segment_area(1.0, 0.5);
        assert_relative_eq!(below, above, max_relative = 1e-10);
        assert_relative_eq!(
            circular_segment_area(1.0, 1e-3),
            0.5 * 1e-9 / 6.0 * (1.0 - 1e-6 / 20.0),
            max_relative = 1e-13
        );
        assert_eq!(circular_segment_area(1.0, f64::NAN), 0.0);
        assert_eq!(circular_segment_area(-1.0, 1.0), 0.0);
        assert_abs_diff_eq!(circular_segment_area(1.0, 10.0), PI, epsilon = 1e-15);
    }

    /// Prop. 4 of the paper evaluated exactly as printed, for R_c >= R_t (eq. 15).
    fn paper_eq15(rc: f64, rt: f64, d0: f64) -> (f64, f64) {
        let th1 = 2.0 * ((rc * rc + d0 * d0 - rt * rt) / (2.0 * rc * d0)).acos();
        let th2 = 2.0 * ((rt * rt + d0 * d0 - rc * rc) / (2.0 * rt * d0)).acos();
        let s1 = 0.5 * (th2 - th2.sin()) * rt * rt + 0.5 * (th1 - th1.sin()) * rc * rc;
        let s2 = 0.5 * (th2 - th2.sin()) * rt * rt - 0.5 * (th1 - th1.sin()) * rc * rc;
        (s1, s2)
    }

    #[test]
    fn paper_s1_is_the_lens_in_both_branches() {
        let (rc, rt) = (10.0, 4.0);
        let uav = Circle::new(DVec2::ZERO, rc);
        for d0 in [7.0, 8.0, 10.0, 12.0] {
            let (s1, _) = paper_eq15(rc, rt, d0);
            let lens = lens_area(&uav, &Circle::new(DVec2::new(d0, 0.0), rt));
            assert_relative_eq!(lens, s1, max_relative = 1e-12);
        }
    }

    #[test]
    fn paper_eq16_second_branch_needs_reflex_complement() {
        // R_c < R_t, d0 = 7 < sqrt(R_t^2 - R_c^2) = 9.17: eq. 16 prescribes
        // Pr = R_c^2 / R_t^2 + s2 / (pi R_t^2); theta_1 (UAV circle) is the reflex one here.
        let (rc, rt, d0) = (4.0, 10.0, 7.0);
        let lens = lens_area(
            &Circle::new(DVec2::ZERO, rc),
            &Circle::new(DVec2::new(d0, 0.0), rt),
        );
        let true_pr = lens / (PI * rt * rt);
        let th1 = 2.0 * ((rc * rc + d0 * d0 - rt * rt) / (2.0 * rc * d0)).acos();
        let th2 = 2.0 * ((rt * rt + d0 * d0 - rc * rc) / (2.0 * rt * d0)).acos();
        let s2 = |th1: f64| 0.5 * (th2 - th2.sin()) * rt * rt - 0.5 * (th1 - th1.sin()) * rc * rc;
        let printed = rc * rc / (rt * rt) + s2(th1) / (PI * rt * rt);
        assert!(
            (printed - true_pr).abs() > 0.05,
            "printed {printed}, true {true_pr}"
        );
        let fixed = rc * rc / (rt * rt) + s2(TAU - th1) / (PI * rt * rt);
        assert_relative_eq!(fixed, true_pr, max_relative = 1e-12);
    }

    #[test]
    fn paper_second_branch_needs_reflex_complement() {
        // d0 = 7 < sqrt(R_c^2 - R_t^2) = 9.17: eq. 15 prescribes Pr = 1 - s2 / (pi R_t^2).
        let (rc, rt, d0) = (10.0, 4.0, 7.0);
        let (_, s2) = paper_eq15(rc, rt, d0);
        let lens = lens_area(
            &Circle::new(DVec2::ZERO, rc),
            &Circle::new(DVec2::new(d0, 0.0), rt),
        );
        let printed = 1.0 - s2 / (PI * rt * rt);
        let true_pr = lens / (PI * rt * rt);
        assert!(
            (printed - true_pr).abs() > 0.1,
            "printed {printed}, true {true_pr}"
        );
        // With theta_2 replaced by 2 pi - theta_2 the branch is right.
        let th1 = 2.0 * ((rc * rc + d0 * d0 - rt * rt) / (2.0 * rc * d0)).acos();
        let th2 = TAU - 2.0 * ((rt * rt + d0 * d0 - rc * rc) / (2.0 * rt * d0)).acos();
        let s2_fixed = 0.5 * (th2 - th2.sin()) * rt * rt - 0.5 * (th1 - th1.sin()) * rc * rc;
        assert_relative_eq!(
            1.0 - s2_fixed / (PI * rt * rt),
            true_pr,
            max_relative = 1e-12
        );
    }
}
