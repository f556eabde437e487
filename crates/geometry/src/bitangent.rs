//! Common tangent segments of two circles (bitangents): outer, inner, and by turning direction.
//!
//! These are the straight legs of shortest paths around circular obstacles: a path that turns
//! around circle `a`, leaves it along a tangent and joins circle `b`. A zero-radius circle is a
//! point, so the same functions give point-to-circle, circle-to-point and point-to-point legs.

use crate::math::{hypot, sqrt};
use crate::{Circle, TurnDirection};
use glam::DVec2;

/// Relative tolerance on `|rho_b - rho_a| / d` below which circles count as touching.
///
/// Points and circles produced by computation (a tangent point, a UAV placed on an inflated
/// obstacle) sit on a circle only up to rounding, a few `1e-16` relative; `1e-12` absorbs that
/// with a wide margin and is far below any geometric scale of interest.
pub const TOUCH_TOL: f64 = 1e-12;

/// The tangent segment `(on_a, on_b)` that leaves circle `a` while travelling around it in
/// direction `turn_a` and arrives on circle `b` to continue around it in direction `turn_b`.
///
/// Along the segment from `on_a` to `on_b`, a circle travelled counter-clockwise lies on the
/// left and one travelled clockwise on the right. Equal directions give an outer tangent,
/// opposite directions an inner (crossing) one. The radius to each endpoint is perpendicular
/// to the segment.
///
/// With signed radii `rho = +r` (CCW) or `-r` (CW), the unit left normal `n` of the segment
/// solves `(c_b - c_a) . n = rho_b - rho_a`; then `on_a = c_a - rho_a n`, `on_b = c_b - rho_b n`.
///
/// Edge cases:
/// - A zero-radius circle (also a negative or NaN radius) is its centre; its direction does
///   not matter. With `a` a point and `turn_b = Ccw` this is the segment from `a.center` to the
///   CCW point of [`crate::tangent_points`]`(a.center, b)`.
/// - `None` when the tangent does not exist: `|rho_b - rho_a| > d (1 + TOUCH_TOL)` (for an
///   outer tangent one circle is strictly inside the other; for an inner one the circles
///   overlap).
/// - Touching circles (`|rho_b - rho_a| = d`, within the relative tolerance [`TOUCH_TOL`]):
///   the segment has zero length, both endpoints at the point of contact. So a point lying on
///   a circle up to rounding gets the zero-length tangent at itself rather than `None`.
/// - `None` for coincident centres (`d = 0`): concentric circles have no common tangent, and
///   equal circles or coincident points have no defined one.
/// - `None` for non-finite input or a result that overflows.
///
/// ```
/// use standoff_geometry::{bitangent, Circle, TurnDirection};
/// use glam::DVec2;
/// let a = Circle::new(DVec2::ZERO, 1.0);
/// let b = Circle::new(DVec2::new(10.0, 0.0), 1.0);
/// // Both circles on the left: the outer tangent below them, heading east.
/// let (p, q) = bitangent(&a, TurnDirection::Ccw, &b, TurnDirection::Ccw).unwrap();
/// assert!((p - DVec2::new(0.0, -1.0)).length() < 1e-12);
/// assert!((q - DVec2::new(10.0, -1.0)).length() < 1e-12);
/// ```
pub fn bitangent(
    a: &Circle,
    turn_a: TurnDirection,
    b: &Circle,
    turn_b: TurnDirection,
) -> Option<(DVec2, DVec2)> {
    let rho_a = a.effective_radius() * turn_a.sign();
    let rho_b = b.effective_radius() * turn_b.sign();
    let delta = b.center - a.center;
    let d = hypot(delta.x, delta.y);
    if !(d.is_finite() && d > 0.0) {
        return None;
    }
    let e = delta / d;
    let mut k = (rho_b - rho_a) / d;
    // `k` is NaN only for inf - inf radii; the comparison rejects it.
    if k.abs() <= 1.0 + TOUCH_TOL {
        // Within rounding of contact: clamp to exact contact (zero-length segment).
        k = k.clamp(-1.0, 1.0);
        let h = sqrt((1.0 - k) * (1.0 + k));
        let n = e * k + e.perp() * h;
        let on_a = a.center - n * rho_a;
        let on_b = b.center - n * rho_b;
        (on_a.is_finite() && on_b.is_finite()).then_some((on_a, on_b))
    } else {
        None
    }
}

/// The two outer common tangents of `a` and `b`, each as a segment `(on_a, on_b)`.
///
/// `[0]` has both circles on its left (travel counter-clockwise around both:
/// `bitangent(a, Ccw, b, Ccw)`), `[1]` has both on its right (`bitangent(a, Cw, b, Cw)`).
///
/// Edge cases:
/// - `None` when one circle lies strictly inside the other (`d < |r_a - r_b|`, beyond the
///   relative tolerance [`TOUCH_TOL`]), for coincident
///   centres (`d = 0`: concentric, equal or coincident point circles), and for non-finite input.
/// - Internally touching circles (`d = |r_a - r_b| > 0`): both tangents degenerate to the
///   zero-length segment at the point of contact.
/// - Equal radii: the two tangents are parallel to the line of centres.
/// - Zero radius: a point circle is its centre; if both are points both entries are the
///   segment `(a.center, b.center)`.
///
/// ```
/// use standoff_geometry::{outer_tangents, Circle};
/// use glam::DVec2;
/// let a = Circle::new(DVec2::ZERO, 2.0);
/// let b = Circle::new(DVec2::new(10.0, 0.0), 2.0);
/// let [left, right] = outer_tangents(&a, &b).unwrap();
/// assert!((left.0 - DVec2::new(0.0, -2.0)).length() < 1e-12);
/// assert!((right.1 - DVec2::new(10.0, 2.0)).length() < 1e-12);
/// ```
pub fn outer_tangents(a: &Circle, b: &Circle) -> Option<[(DVec2, DVec2); 2]> {
    use TurnDirection::{Ccw, Cw};
    Some([bitangent(a, Ccw, b, Ccw)?, bitangent(a, Cw, b, Cw)?])
}

/// The two inner (crossing) common tangents of `a` and `b`, each as a segment `(on_a, on_b)`.
///
/// `[0]` has `a` on its left and `b` on its right (`bitangent(a, Ccw, b, Cw)`), `[1]` has `a`
/// on its right and `b` on its left (`bitangent(a, Cw, b, Ccw)`).
///
/// Edge cases:
/// - `None` when the discs overlap (`d < r_a + r_b`, beyond the relative tolerance
///   [`TOUCH_TOL`]), for coincident centres and for non-finite input.
/// - Externally touching circles (`d = r_a + r_b > 0`): both tangents degenerate to the
///   zero-length segment at the point of contact.
/// - Zero radius: with one point circle the inner tangents equal the outer ones in swapped
///   order; with two, all four are `(a.center, b.center)`.
///
/// ```
/// use standoff_geometry::{inner_tangents, Circle};
/// use glam::DVec2;
/// let a = Circle::new(DVec2::ZERO, 1.0);
/// let b = Circle::new(DVec2::new(4.0, 0.0), 1.0);
/// let [a_left, _a_right] = inner_tangents(&a, &b).unwrap();
/// // Crosses the line of centres at its midpoint.
/// assert!(a_left.0.y < 0.0 && a_left.1.y > 0.0);
/// assert!(((a_left.0 + a_left.1) / 2.0 - DVec2::new(2.0, 0.0)).length() < 1e-12);
/// ```
pub fn inner_tangents(a: &Circle, b: &Circle) -> Option<[(DVec2, DVec2); 2]> {
    use TurnDirection::{Ccw, Cw};
    Some([bitangent(a, Ccw, b, Cw)?, bitangent(a, Cw, b, Ccw)?])
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::tangent_points;
    use TurnDirection::{Ccw, Cw};
    use approx::assert_abs_diff_eq;

    fn check_tangent(a: &Circle, ta: TurnDirection, b: &Circle, tb: TurnDirection) {
        let (p, q) = bitangent(a, ta, b, tb).unwrap();
        assert_abs_diff_eq!(a.signed_distance(p), 0.0, epsilon = 1e-12);
        assert_abs_diff_eq!(b.signed_distance(q), 0.0, epsilon = 1e-12);
        let u = q - p;
        assert_abs_diff_eq!(u.dot(p - a.center), 0.0, epsilon = 1e-9);
        assert_abs_diff_eq!(u.dot(q - b.center), 0.0, epsilon = 1e-9);
        // Side: CCW circle on the left of travel.
        if a.radius > 0.0 {
            assert_eq!(u.perp_dot(a.center - p).signum(), ta.sign());
        }
        if b.radius > 0.0 {
            assert_eq!(u.perp_dot(b.center - q).signum(), tb.sign());
        }
    }

    #[test]
    fn all_four_tangents_of_separate_circles() {
        let a = Circle::new(DVec2::new(-1.0, 2.0), 1.5);
        let b = Circle::new(DVec2::new(7.0, -3.0), 3.0);
        for ta in [Ccw, Cw] {
            for tb in [Ccw, Cw] {
                check_tangent(&a, ta, &b, tb);
            }
        }
    }

    #[test]
    fn outer_exists_inner_not_for_overlap() {
        let a = Circle::new(DVec2::ZERO, 3.0);
        let b = Circle::new(DVec2::new(4.0, 0.0), 2.0);
        assert!(outer_tangents(&a, &b).is_some());
        assert!(inner_tangents(&a, &b).is_none());
        check_tangent(&a, Ccw, &b, Ccw);
        check_tangent(&a, Cw, &b, Cw);
    }

    #[test]
    fn nested_circles_have_no_tangent() {
        let a = Circle::new(DVec2::ZERO, 5.0);
        let b = Circle::new(DVec2::new(1.0, 0.0), 2.0);
        assert!(outer_tangents(&a, &b).is_none());
        assert!(inner_tangents(&a, &b).is_none());
    }

    #[test]
    fn touching_circles_give_zero_length_segment() {
        // External contact at (2, 0).
        let a = Circle::new(DVec2::ZERO, 2.0);
        let b = Circle::new(DVec2::new(3.0, 0.0), 1.0);
        let [t0, t1] = inner_tangents(&a, &b).unwrap();
        for (p, q) in [t0, t1] {
            assert_abs_diff_eq!((p - DVec2::new(2.0, 0.0)).length(), 0.0, epsilon = 1e-12);
            assert_abs_diff_eq!((q - DVec2::new(2.0, 0.0)).length(), 0.0, epsilon = 1e-12);
        }
        // Internal contact at (2, 0).
        let c = Circle::new(DVec2::new(1.0, 0.0), 1.0);
        let [o0, o1] = outer_tangents(&a, &c).unwrap();
        for (p, q) in [o0, o1] {
            assert_abs_diff_eq!((p - DVec2::new(2.0, 0.0)).length(), 0.0, epsilon = 1e-12);
            assert_abs_diff_eq!((q - DVec2::new(2.0, 0.0)).length(), 0.0, epsilon = 1e-12);
        }
    }

    #[test]
    fn rounding_off_contact_is_contact() {
        let c = Circle::new(DVec2::new(1.0, 2.0), 3.0);
        // A point just inside the circle by rounding: zero-length tangent at itself.
        let p = c.center + DVec2::new(3.0 * (1.0 - 1e-15), 0.0);
        let (s, t) = bitangent(&Circle::point(p), Ccw, &c, Ccw).unwrap();
        assert_eq!(s, p);
        assert_abs_diff_eq!((t - p).length(), 0.0, epsilon = 1e-12);
        // Clearly inside: none.
        let q = c.center + DVec2::new(3.0 * (1.0 - 1e-9), 0.0);
        assert!(bitangent(&Circle::point(q), Ccw, &c, Ccw).is_none());
    }

    #[test]
    fn coincident_centres_give_none() {
        let a = Circle::new(DVec2::ONE, 2.0);
        assert!(outer_tangents(&a, &a).is_none());
        assert!(inner_tangents(&a, &Circle::new(DVec2::ONE, 1.0)).is_none());
        let p = Circle::point(DVec2::ONE);
        assert!(outer_tangents(&p, &p).is_none());
    }

    #[test]
    fn point_circles_match_tangent_points() {
        let p = DVec2::new(-4.0, 1.0);
        let b = Circle::new(DVec2::new(3.0, 2.0), 2.0);
        let (ccw, cw) = tangent_points(p, &b).unwrap();
        let pc = Circle::point(p);
        let (s, t) = bitangent(&pc, Cw, &b, Ccw).unwrap();
        assert_eq!(s, p);
        assert_abs_diff_eq!((t - ccw).length(), 0.0, epsilon = 1e-12);
        let (_, t) = bitangent(&pc, Ccw, &b, Cw).unwrap();
        assert_abs_diff_eq!((t - cw).length(), 0.0, epsilon = 1e-12);
        // Leaving a circle toward a point: the reverse of the point's tangent.
        let (s, q) = bitangent(&b, Ccw, &pc, Ccw).unwrap();
        assert_eq!(q, p);
        assert_abs_diff_eq!((s - cw).length(), 0.0, epsilon = 1e-12);
        // Two points: the straight segment.
        let qc = Circle::point(DVec2::new(1.0, 1.0));
        for [x, y] in [outer_tangents(&pc, &qc), inner_tangents(&pc, &qc)].map(Option::unwrap) {
            assert_eq!(x, (p, qc.center));
            assert_eq!(y, (p, qc.center));
        }
    }

    #[test]
    fn equal_radii_outer_tangents_are_parallel() {
        let a = Circle::new(DVec2::ZERO, 1.0);
        let b = Circle::new(DVec2::new(3.0, 4.0), 1.0);
        let [l, r] = outer_tangents(&a, &b).unwrap();
        for (p, q) in [l, r] {
            assert_abs_diff_eq!((q - p).perp_dot(b.center - a.center), 0.0, epsilon = 1e-12);
        }
    }

    #[test]
    fn non_finite_gives_none() {
        let a = Circle::new(DVec2::ZERO, 1.0);
        let n = Circle::new(DVec2::new(f64::NAN, 0.0), 1.0);
        let big = Circle::new(DVec2::new(5.0, 0.0), f64::INFINITY);
        assert!(outer_tangents(&a, &n).is_none());
        assert!(bitangent(&a, Ccw, &big, Ccw).is_none());
        assert!(bitangent(&big, Ccw, &big.inflated(0.0), Ccw).is_none());
    }
}
