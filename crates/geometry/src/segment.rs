//! Point-to-segment distance and the signed clearance of a segment from a circle.

use crate::Circle;
use crate::math::hypot;
use glam::DVec2;

/// Parameter `t` in [0, 1] of the point `a + t (b - a)` of segment `ab` closest to `p`.
///
/// Edge cases: a zero-length segment (`a == b`) gives `0`; non-finite input, or a segment
/// whose length overflows, gives `0`.
///
/// ```
/// use standoff_geometry::segment_closest_param;
/// use glam::DVec2;
/// let t = segment_closest_param(DVec2::ZERO, DVec2::new(4.0, 0.0), DVec2::new(1.0, 3.0));
/// assert!((t - 0.25).abs() < 1e-15);
/// assert_eq!(segment_closest_param(DVec2::ZERO, DVec2::X, DVec2::new(-5.0, 1.0)), 0.0);
/// ```
pub fn segment_closest_param(a: DVec2, b: DVec2, p: DVec2) -> f64 {
    let dir = b - a;
    let len = hypot(dir.x, dir.y);
    if !(len > 0.0 && len.is_finite() && p.is_finite()) {
        return 0.0;
    }
    let along = (p - a).dot(dir / len);
    let t = along / len;
    if t.is_nan() { 0.0 } else { t.clamp(0.0, 1.0) }
}

/// Euclidean distance (m) from point `p` to the closed segment `ab`.
///
/// Inside the segment's span the distance is the perpendicular one, computed from a cross
/// product (accurate far from the endpoints); otherwise the distance to the nearer endpoint.
///
/// Edge cases: a zero-length segment gives `|p - a|`; non-finite input gives `+inf`; a
/// segment whose length overflows `f64` (endpoints near `+-f64::MAX`) is measured from `a`
/// alone.
///
/// ```
/// use standoff_geometry::segment_point_distance;
/// use glam::DVec2;
/// let (a, b) = (DVec2::ZERO, DVec2::new(10.0, 0.0));
/// assert_eq!(segment_point_distance(a, b, DVec2::new(5.0, 3.0)), 3.0);
/// assert_eq!(segment_point_distance(a, b, DVec2::new(13.0, 4.0)), 5.0);
/// assert_eq!(segment_point_distance(a, a, DVec2::new(3.0, 4.0)), 5.0);
/// ```
pub fn segment_point_distance(a: DVec2, b: DVec2, p: DVec2) -> f64 {
    if !(a.is_finite() && b.is_finite() && p.is_finite()) {
        return f64::INFINITY;
    }
    let dir = b - a;
    let len = hypot(dir.x, dir.y);
    let ap = p - a;
    let dist = if len > 0.0 && len.is_finite() {
        let u = dir / len;
        let along = ap.dot(u);
        if along <= 0.0 {
            hypot(ap.x, ap.y)
        } else if along >= len {
            let bp = p - b;
            hypot(bp.x, bp.y)
        } else {
            u.perp_dot(ap).abs()
        }
    } else {
        hypot(ap.x, ap.y)
    };
    if dist.is_nan() { f64::INFINITY } else { dist }
}

/// Signed clearance (m) of segment `ab` from `circle`: the least signed distance from a point
/// of the segment to the circle, `segment_point_distance(a, b, center) - radius`.
///
/// Positive: the segment stays outside the disc by that much; zero: it touches the circle;
/// negative: it enters the disc (the value is minus the depth of the deepest point).
///
/// Edge cases: a zero-length segment gives the signed distance of `a`; a zero-radius circle
/// gives the distance to its centre; non-finite input gives `+inf` (see
/// [`Circle::signed_distance`]).
///
/// ```
/// use standoff_geometry::{segment_circle_clearance, Circle};
/// use glam::DVec2;
/// let c = Circle::new(DVec2::new(5.0, 2.0), 1.0);
/// let (a, b) = (DVec2::ZERO, DVec2::new(10.0, 0.0));
/// assert!((segment_circle_clearance(a, b, &c) - 1.0).abs() < 1e-12);
/// assert!(segment_circle_clearance(a, b, &c.inflated(2.0)) < 0.0);
/// ```
pub fn segment_circle_clearance(a: DVec2, b: DVec2, circle: &Circle) -> f64 {
    let d = segment_point_distance(a, b, circle.center);
    let s = d - circle.effective_radius();
    if s.is_nan() { f64::INFINITY } else { s }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_abs_diff_eq;

    #[test]
    fn distance_regions() {
        let a = DVec2::new(1.0, 1.0);
        let b = DVec2::new(4.0, 5.0); // length 5, direction (0.6, 0.8)
        // Perpendicular offset 2 at the midpoint.
        let mid = (a + b) / 2.0 + DVec2::new(-0.8, 0.6) * 2.0;
        assert_abs_diff_eq!(segment_point_distance(a, b, mid), 2.0, epsilon = 1e-12);
        // Beyond b, and before a.
        let beyond = b + DVec2::new(0.6, 0.8) * 3.0;
        assert_abs_diff_eq!(segment_point_distance(a, b, beyond), 3.0, epsilon = 1e-12);
        assert_abs_diff_eq!(
            segment_point_distance(a, b, a - DVec2::X),
            1.0,
            epsilon = 1e-12
        );
        // On the segment.
        assert_abs_diff_eq!(
            segment_point_distance(a, b, (a + b) / 2.0),
            0.0,
            epsilon = 1e-12
        );
    }

    #[test]
    fn distance_degenerate() {
        let a = DVec2::new(2.0, 2.0);
        assert_abs_diff_eq!(
            segment_point_distance(a, a, DVec2::new(5.0, 6.0)),
            5.0,
            epsilon = 1e-12
        );
        assert_eq!(segment_point_distance(a, DVec2::NAN, a), f64::INFINITY);
        assert_eq!(
            segment_point_distance(a, a, DVec2::new(f64::INFINITY, 0.0)),
            f64::INFINITY
        );
        // Overflowing segment length: falls back to the distance to `a`.
        let d = segment_point_distance(
            DVec2::new(-f64::MAX, 0.0),
            DVec2::new(f64::MAX, 0.0),
            DVec2::ZERO,
        );
        assert!(!d.is_nan());
    }

    #[test]
    fn closest_param_clamps() {
        let (a, b) = (DVec2::ZERO, DVec2::new(2.0, 0.0));
        assert_eq!(segment_closest_param(a, b, DVec2::new(3.0, 1.0)), 1.0);
        assert_eq!(segment_closest_param(a, b, DVec2::new(-3.0, 1.0)), 0.0);
        assert_abs_diff_eq!(
            segment_closest_param(a, b, DVec2::new(0.5, 7.0)),
            0.25,
            epsilon = 1e-15
        );
        assert_eq!(segment_closest_param(a, a, DVec2::ONE), 0.0);
        assert_eq!(segment_closest_param(a, b, DVec2::NAN), 0.0);
    }

    #[test]
    fn clearance_sign() {
        let c = Circle::new(DVec2::new(0.0, 3.0), 3.0);
        let (a, b) = (DVec2::new(-5.0, 0.0), DVec2::new(5.0, 0.0));
        assert_abs_diff_eq!(segment_circle_clearance(a, b, &c), 0.0, epsilon = 1e-12);
        assert_abs_diff_eq!(
            segment_circle_clearance(a, b, &c.inflated(0.5)),
            -0.5,
            epsilon = 1e-12
        );
        assert_abs_diff_eq!(
            segment_circle_clearance(a, a, &c),
            34f64.sqrt() - 3.0,
            epsilon = 1e-12
        );
        assert_eq!(
            segment_circle_clearance(a, b, &Circle::new(DVec2::NAN, 1.0)),
            f64::INFINITY
        );
    }
}
