//! Tangent points from a point to a circle (eq. 5 of the paper).

use crate::Circle;
use crate::math::{hypot, sqrt};
use glam::DVec2;

/// Tangent points from `from` to `circle` (eq. 5), returned as `(ccw, cw)`.
///
/// `.0` is the tangent point `t` such that flying from `from` straight to `t` and then
/// continuing along the circle goes counter-clockwise about the centre, i.e.
/// `cross(t - center, t - from) > 0` (the centre is on the left of the flight line); `.1` is the
/// clockwise one. In eq. 5 the CCW point is the upper-sign solution `(x_1, y_1)`.
///
/// Eq. 5 is evaluated in the scaled form `t = c + q^2 d +- q sqrt(1 - q^2) perp(d)` with
/// `d = from - c`, `q = R / |d|`, which is the paper's formula divided through by `r_u^2` and
/// cannot overflow by squaring.
///
/// Edge cases:
/// - `None` when `from` is inside or on the circle (`|from - c| <= R`): no tangent line exists
///   (on the circle the two tangent points would coincide with `from`, a zero-length line).
/// - A zero-radius circle (a point, also a negative or NaN radius): both tangent points are the
///   centre, provided `from` differs from it.
/// - `None` when any input is non-finite or the result overflows.
///
/// ```
/// use standoff_geometry::{tangent_points, Circle};
/// use glam::DVec2;
/// let c = Circle::new(DVec2::ZERO, 5.0);
/// let (ccw, cw) = tangent_points(DVec2::new(10.0, 0.0), &c).unwrap();
/// // The tangent points are at +-60 degrees; the CCW one is north of the x axis.
/// assert!((ccw - DVec2::new(2.5, 75f64.sqrt() / 2.0)).length() < 1e-12);
/// assert!((cw - DVec2::new(2.5, -(75f64.sqrt()) / 2.0)).length() < 1e-12);
/// assert!(tangent_points(DVec2::new(5.0, 0.0), &c).is_none()); // on the circle
/// ```
pub fn tangent_points(from: DVec2, circle: &Circle) -> Option<(DVec2, DVec2)> {
    let r = circle.effective_radius();
    let d = from - circle.center;
    let dist = hypot(d.x, d.y);
    // `r` is never NaN; `dist` is NaN only for NaN input, rejected by `is_finite`.
    if !dist.is_finite() || dist <= r || !circle.center.is_finite() {
        return None;
    }
    let q = r / dist; // in [0, 1)
    let s = sqrt((1.0 - q) * (1.0 + q));
    let along = d * (q * q);
    let across = d.perp() * (q * s);
    let ccw = circle.center + along + across;
    let cw = circle.center + along - across;
    (ccw.is_finite() && cw.is_finite()).then_some((ccw, cw))
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_abs_diff_eq;

    #[test]
    fn tangent_points_textbook_case() {
        let c = Circle::new(DVec2::new(1.0, 1.0), 5.0);
        let from = DVec2::new(11.0, 1.0);
        let (ccw, cw) = tangent_points(from, &c).unwrap();
        let h = 75f64.sqrt() / 2.0;
        assert_abs_diff_eq!(ccw.x, 3.5, epsilon = 1e-12);
        assert_abs_diff_eq!(ccw.y, 1.0 + h, epsilon = 1e-12);
        assert_abs_diff_eq!(cw.x, 3.5, epsilon = 1e-12);
        assert_abs_diff_eq!(cw.y, 1.0 - h, epsilon = 1e-12);
    }

    #[test]
    fn ccw_cw_contract_holds_all_around() {
        let c = Circle::new(DVec2::new(-2.0, 3.0), 4.0);
        for k in 0..16 {
            let from = c.point_at(k as f64 * 0.4) + (c.point_at(k as f64 * 0.4) - c.center) * 0.7;
            let (ccw, cw) = tangent_points(from, &c).unwrap();
            assert!((ccw - c.center).perp_dot(ccw - from) > 0.0);
            assert!((cw - c.center).perp_dot(cw - from) < 0.0);
            for t in [ccw, cw] {
                assert_abs_diff_eq!(c.signed_distance(t), 0.0, epsilon = 1e-12);
                assert_abs_diff_eq!((t - c.center).dot(t - from), 0.0, epsilon = 1e-9);
            }
        }
    }

    #[test]
    fn inside_or_on_circle_has_no_tangent() {
        let c = Circle::new(DVec2::ZERO, 2.0);
        assert!(tangent_points(DVec2::ZERO, &c).is_none());
        assert!(tangent_points(DVec2::new(1.0, 1.0), &c).is_none());
        assert!(tangent_points(DVec2::new(0.0, 2.0), &c).is_none());
        assert!(tangent_points(DVec2::new(0.0, 2.0 + 1e-9), &c).is_some());
    }

    #[test]
    fn zero_radius_circle_is_a_point() {
        let p = DVec2::new(3.0, -1.0);
        let (a, b) = tangent_points(DVec2::ZERO, &Circle::point(p)).unwrap();
        assert_eq!(a, p);
        assert_eq!(b, p);
        let neg = Circle {
            center: p,
            radius: -1.0,
        };
        assert_eq!(tangent_points(DVec2::ZERO, &neg), Some((p, p)));
        assert!(tangent_points(p, &Circle::point(p)).is_none());
    }

    #[test]
    fn non_finite_input_gives_none() {
        let c = Circle::new(DVec2::ZERO, 1.0);
        assert!(tangent_points(DVec2::new(f64::NAN, 3.0), &c).is_none());
        assert!(tangent_points(DVec2::new(f64::INFINITY, 3.0), &c).is_none());
        let nan_c = Circle::new(DVec2::new(f64::NAN, 0.0), 1.0);
        assert!(tangent_points(DVec2::new(5.0, 3.0), &nan_c).is_none());
        let plane = Circle::new(DVec2::ZERO, f64::INFINITY);
        assert!(tangent_points(DVec2::new(5.0, 3.0), &plane).is_none());
    }

    #[test]
    fn large_coordinates_do_not_overflow() {
        let c = Circle::new(DVec2::new(1e200, 0.0), 5e199);
        let (ccw, cw) = tangent_points(DVec2::ZERO, &c).unwrap();
        assert!(ccw.is_finite() && cw.is_finite());
        assert!(ccw.y < 0.0 && cw.y > 0.0);
    }
}
