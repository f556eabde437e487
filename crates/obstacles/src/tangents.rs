//! Directed tangent lines, arc lengths and interior-crossing tests used by both planners.
//!
//! These are crate-private building blocks. A *direction* on a circle is `+1.0` for
//! counter-clockwise travel (the centre on the left of the motion) and `-1.0` for clockwise
//! travel (the centre on the right). A zero-radius circle is a point (the start or the goal).

use glam::DVec2;
use standoff_geometry::{
    Circle, TurnDirection, bitangent, segment_circle_intersections, segment_closest_param,
    sweep_angle,
};
use std::f64::consts::TAU;

/// Distance tolerance (m) of every blocking test: a path may graze a circle by this much.
pub(crate) const TOL_M: f64 = 1e-6;

/// The line leaving circle `a` (travelled in direction `sa`) tangentially and arriving
/// tangentially on circle `b` (travelled in direction `sb`), as `(departure, arrival)`:
/// [`standoff_geometry::bitangent`] with the direction given as a sign. Equal signs give the
/// outer bitangents, opposite signs the inner ones; with a zero radius they reduce to the
/// point-to-circle tangents of eq. 5.
///
/// `None` when no such line exists (one circle inside the other, or inner tangents of
/// overlapping circles) or the centres coincide; a point on a circle up to rounding gets the
/// zero-length tangent at itself.
pub(crate) fn directed_tangent(a: &Circle, sa: f64, b: &Circle, sb: f64) -> Option<(DVec2, DVec2)> {
    bitangent(a, turn(sa), b, turn(sb))
}

fn turn(sign: f64) -> TurnDirection {
    if sign < 0.0 {
        TurnDirection::Cw
    } else {
        TurnDirection::Ccw
    }
}

/// Turning angle (rad, in `[0, 2 pi)`) from `from` to `to` about `center` in direction `dir`
/// ([`standoff_geometry::sweep_angle`]); angles within `1e-12` of a full turn count as `0`
/// (the same point, up to rounding).
pub(crate) fn arc_angle(center: DVec2, from: DVec2, to: DVec2, dir: f64) -> f64 {
    let a = sweep_angle(center, from, to, turn(dir));
    if a > TAU - 1e-12 { 0.0 } else { a }
}

/// [`arc_angle`] without normalising the radii first (`atan2` of the cross and dot products is
/// scale-free): the same result for points on the circle, for the planner's inner loop.
pub(crate) fn fast_arc_angle(center: DVec2, from: DVec2, to: DVec2, dir: f64) -> f64 {
    let (u, v) = (from - center, to - center);
    let mut a = (dir * u.perp_dot(v)).atan2(u.dot(v));
    if a < 0.0 {
        a += TAU;
    }
    if a > TAU - 1e-12 || !a.is_finite() {
        0.0
    } else {
        a
    }
}

/// Whether the segment `a -> b` passes through the interior of `c` by more than [`TOL_M`];
/// returns the parameter in `[0, 1]` of the point of the segment closest to the centre.
///
/// This is the crossing test of eq. 20 (a real solution of the line-circle system inside the
/// segment, with the chord longer than the tolerance), computed as a closest-point distance.
pub(crate) fn segment_blocked_by(a: DVec2, b: DVec2, c: &Circle) -> Option<f64> {
    let r = c.radius - TOL_M;
    if r <= 0.0 {
        return None;
    }
    // Cheap bounding-box rejection first: most circles are nowhere near a given leg.
    let (lo, hi) = (a.min(b), a.max(b));
    if c.center.x + r < lo.x
        || c.center.x - r > hi.x
        || c.center.y + r < lo.y
        || c.center.y - r > hi.y
    {
        return None;
    }
    let t = segment_closest_param(a, b, c.center);
    (a.lerp(b, t).distance_squared(c.center) < r * r).then_some(t)
}

/// Parameter in `[0, 1]` where the segment `a -> b` enters the disc `c` (eq. 20: the smaller
/// root of `|a + t (b - a) - c|^2 = r^2`, clamped to 0 when `a` is already inside).
///
/// Only meaningful when [`segment_blocked_by`] reported a crossing; used to order crossings
/// along the path-line (the nearest crossed obstacle is the most effective one).
pub(crate) fn entry_parameter(a: DVec2, b: DVec2, c: &Circle) -> f64 {
    if c.signed_distance(a) <= 0.0 {
        return 0.0;
    }
    segment_circle_intersections(a, b, c)
        .first()
        .copied()
        .unwrap_or_else(|| segment_closest_param(a, b, c.center))
}

/// Whether the arc of `circle` from `from`, turning `angle` rad in direction `dir`, runs
/// through the interior of `other` (by more than [`TOL_M`]).
///
/// If `other` covers the whole of `circle`, any non-trivial arc is blocked. Otherwise the part
/// of `circle` inside `other` is the angular interval about the direction to `other`'s centre
/// of half-width `acos((r^2 + L^2 - R^2) / (2 r L))`, and the arc is blocked when the two
/// intervals overlap.
pub(crate) fn arc_blocked_by(
    circle: &Circle,
    from: DVec2,
    angle: f64,
    dir: f64,
    other: &Circle,
) -> bool {
    let r = circle.radius;
    let ro = other.radius - TOL_M;
    if angle <= 0.0 || r <= 0.0 || ro <= 0.0 {
        return false;
    }
    let delta = other.center - circle.center;
    let len = delta.length();
    if len >= r + ro || len + ro <= r {
        // Disjoint, or `other` lies inside `circle` and cannot reach its boundary.
        return false;
    }
    if len + r <= ro {
        return true; // `circle` lies inside `other`.
    }
    let cos_half = ((r * r + len * len - ro * ro) / (2.0 * r * len)).clamp(-1.0, 1.0);
    let half = cos_half.acos();
    let u = from - circle.center;
    let mid = {
        let mut m = (dir * u.perp_dot(delta)).atan2(u.dot(delta));
        if m < 0.0 {
            m += TAU;
        }
        m
    };
    let eps = TOL_M / r;
    [mid, mid - TAU, mid + TAU]
        .iter()
        .any(|&m| m - half < angle - eps && m + half > eps)
}

/// Turning angle along the arc (as in [`arc_blocked_by`]) at which it enters `other`, if it
/// runs through it: `0` when it starts inside.
pub(crate) fn arc_entry_angle(
    circle: &Circle,
    from: DVec2,
    angle: f64,
    dir: f64,
    other: &Circle,
) -> Option<f64> {
    if !arc_blocked_by(circle, from, angle, dir, other) {
        return None;
    }
    let (r, ro) = (circle.radius, other.radius - TOL_M);
    let delta = other.center - circle.center;
    let len = delta.length();
    if len + r <= ro {
        return Some(0.0);
    }
    let half = ((r * r + len * len - ro * ro) / (2.0 * r * len))
        .clamp(-1.0, 1.0)
        .acos();
    let u = from - circle.center;
    let mut mid = (dir * u.perp_dot(delta)).atan2(u.dot(delta));
    if mid < 0.0 {
        mid += TAU;
    }
    // The covered interval [mid - half, mid + half] (mod 2 pi) meets [0, angle]: where first?
    let start = mid - half;
    Some(if start <= 0.0 || mid + half >= TAU {
        0.0
    } else {
        start
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_abs_diff_eq;

    fn check_tangency(a: &Circle, sa: f64, b: &Circle, sb: f64) {
        let (q, t) = directed_tangent(a, sa, b, sb).unwrap();
        assert_abs_diff_eq!(q.distance(a.center), a.radius, epsilon = 1e-9);
        assert_abs_diff_eq!(t.distance(b.center), b.radius, epsilon = 1e-9);
        let u = (t - q).normalize();
        // Centre on the left (ccw) or right (cw) of the motion, at distance r from the line.
        assert_abs_diff_eq!(u.perp_dot(a.center - q), sa * a.radius, epsilon = 1e-9);
        assert_abs_diff_eq!(u.perp_dot(b.center - t), sb * b.radius, epsilon = 1e-9);
    }

    #[test]
    fn all_four_bitangents_touch_both_circles_on_the_requested_sides() {
        let a = Circle::new(DVec2::new(0.0, 0.0), 3.0);
        let b = Circle::new(DVec2::new(10.0, 2.0), 2.0);
        for sa in [1.0, -1.0] {
            for sb in [1.0, -1.0] {
                check_tangency(&a, sa, &b, sb);
            }
        }
    }

    #[test]
    fn point_to_circle_tangent_matches_eq5_length() {
        let p = Circle::new(DVec2::new(10.0, 0.0), 0.0);
        let c = Circle::new(DVec2::ZERO, 5.0);
        let (q, t) = directed_tangent(&p, 1.0, &c, 1.0).unwrap();
        assert_abs_diff_eq!(q.distance(p.center), 0.0, epsilon = 1e-12);
        assert_abs_diff_eq!(q.distance(t), 75f64.sqrt(), epsilon = 1e-9);
        // CCW arrival from the east goes north of the centre line.
        assert!(t.y > 0.0);
    }

    #[test]
    fn inner_tangent_of_overlapping_circles_does_not_exist() {
        let a = Circle::new(DVec2::ZERO, 3.0);
        let b = Circle::new(DVec2::new(4.0, 0.0), 3.0);
        assert!(directed_tangent(&a, 1.0, &b, -1.0).is_none());
        assert!(directed_tangent(&a, 1.0, &b, 1.0).is_some());
        assert!(directed_tangent(&a, 1.0, &a, 1.0).is_none());
    }

    #[test]
    fn fast_arc_angle_agrees_with_geometry() {
        let c = DVec2::new(3.0, -2.0);
        for k in 0..64 {
            let (a, b) = (0.1 * k as f64, 2.9 * k as f64);
            let (p, q) = (
                c + DVec2::from_angle(a) * 7.0,
                c + DVec2::from_angle(b) * 7.0,
            );
            for dir in [1.0, -1.0] {
                assert_abs_diff_eq!(
                    fast_arc_angle(c, p, q, dir),
                    arc_angle(c, p, q, dir),
                    epsilon = 1e-9
                );
            }
        }
    }

    #[test]
    fn arc_angle_respects_direction() {
        let c = DVec2::ZERO;
        let e = DVec2::X;
        let n = DVec2::Y;
        assert_abs_diff_eq!(
            arc_angle(c, e, n, 1.0),
            std::f64::consts::FRAC_PI_2,
            epsilon = 1e-12
        );
        assert_abs_diff_eq!(
            arc_angle(c, e, n, -1.0),
            1.5 * std::f64::consts::PI,
            epsilon = 1e-12
        );
        assert_abs_diff_eq!(arc_angle(c, e, e, 1.0), 0.0, epsilon = 0.0);
    }

    #[test]
    fn segment_blocking_and_entry() {
        let c = Circle::new(DVec2::new(5.0, 0.0), 1.0);
        assert!(segment_blocked_by(DVec2::ZERO, DVec2::new(10.0, 0.0), &c).is_some());
        assert!(segment_blocked_by(DVec2::ZERO, DVec2::new(10.0, 4.0), &c).is_none());
        // Tangent line grazes: not blocked.
        assert!(segment_blocked_by(DVec2::new(0.0, 1.0), DVec2::new(10.0, 1.0), &c).is_none());
        assert_abs_diff_eq!(
            entry_parameter(DVec2::ZERO, DVec2::new(10.0, 0.0), &c),
            0.4,
            epsilon = 1e-12
        );
    }

    #[test]
    fn arc_entry_angle_is_where_the_arc_meets_the_other_disc() {
        let c = Circle::new(DVec2::ZERO, 1.0);
        let other = Circle::new(DVec2::new(0.0, 1.5), 1.0 + TOL_M);
        // Law of cosines: the disc covers the bearings within acos((1 + 1.5^2 - 1) / 3) of north.
        let half = 0.75f64.acos();
        let a = arc_entry_angle(&c, DVec2::X, std::f64::consts::PI, 1.0, &other).unwrap();
        assert_abs_diff_eq!(a, std::f64::consts::FRAC_PI_2 - half, epsilon = 1e-9);
        assert!(arc_entry_angle(&c, DVec2::X, 0.2, 1.0, &other).is_none());
        let north = DVec2::Y;
        assert_eq!(arc_entry_angle(&c, north, 1.0, 1.0, &other), Some(0.0));
    }

    #[test]
    fn arc_blocking_by_overlapping_disc() {
        let c = Circle::new(DVec2::ZERO, 1.0);
        let other = Circle::new(DVec2::new(0.0, 1.5), 1.0); // covers the north of `c`
        let east = DVec2::X;
        assert!(arc_blocked_by(&c, east, std::f64::consts::PI, 1.0, &other));
        assert!(!arc_blocked_by(
            &c,
            east,
            std::f64::consts::PI,
            -1.0,
            &other
        ));
        assert!(!arc_blocked_by(&c, east, 0.3, 1.0, &other));
        let big = Circle::new(DVec2::ZERO, 5.0);
        assert!(arc_blocked_by(&c, east, 0.1, 1.0, &big));
        assert!(!arc_blocked_by(&big, DVec2::new(5.0, 0.0), 1.0, 1.0, &c));
    }
}
