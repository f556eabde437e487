//! Wind and target motion (eq. 9-10): the relative velocity and the wind-triangle heading
//! that makes it point along a desired course.

use crate::math::{asin, sqrt};
use glam::DVec2;

use crate::uav::non_negative;
use crate::{GuidanceCommand, GuidanceInput};
use standoff_geometry::{angle_of, heading_vec, wrap_angle};

/// Relative velocity of the UAV with respect to the target (eq. 9-10):
/// `V (cos theta, sin theta) + wind_vel - target_vel`, with `air_vel = V (cos theta, sin theta)`.
#[cfg(test)]
pub fn relative_velocity(air_vel: DVec2, wind_vel: DVec2, target_vel: DVec2) -> DVec2 {
    air_vel + wind_vel - target_vel
}

/// Result of the wind-triangle solve [`solve_heading`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HeadingSolution {
    /// Heading (rad, in (-pi, pi]); always finite.
    pub heading_rad: f64,
    /// Relative velocity `V (cos theta, sin theta) + drift_vel` this heading gives (m/s).
    pub rel_vel: DVec2,
    /// True when `rel_vel` points exactly along the requested course (with a positive
    /// speed); false for the best-effort heading.
    pub feasible: bool,
}

/// Solves the wind triangle of eq. 9-10: the heading `theta` such that the relative
/// velocity `V (cos theta, sin theta) + drift_vel` points along `course_dir`, where
/// `drift_vel = wind_vel - target_vel`.
///
/// With `u` the unit course and `u_perp` its left normal, write
/// `drift_vel = c_par u + c_perp u_perp`. The relative speed along the course is
/// `s = c_par + sqrt(V^2 - c_perp^2)` and the air velocity is `s u - drift_vel`; the
/// course is feasible when `|c_perp| <= V` and `s > 0`. This always holds when
/// `|drift_vel| < V`. A drift as fast as the UAV (`|drift_vel| = V` to within 8 ulp of
/// `V^2`) with a component against the course gives `s = 0` exactly, and rounding alone
/// would decide the sign: it counts as infeasible.
///
/// **Infeasible course (best effort).** Then `|drift_vel| >= V` and the reachable
/// relative-velocity directions form a cone about `drift_vel` with half-angle
/// `asin(V / |drift_vel|)`. The returned heading gives the reachable direction closest
/// to `course_dir`: the cone edge on the course's side (the counter-clockwise edge when
/// the course is exactly opposite the drift), whose air velocity is perpendicular to the
/// resulting relative velocity. `feasible` is false.
///
/// Edges: a zero or non-finite `course_dir` gives `fallback_heading_rad` (wrapped, or 0
/// if not finite) and `feasible = true` (nothing is asked); a non-finite `drift_vel`
/// counts as zero; a NaN or negative speed counts as 0 and `+inf` as `f64::MAX`. At zero
/// speed the heading is the fallback and feasible means the drift alone carries the UAV
/// along the course (with no drift either it is infeasible). The computation is scaled
/// by the largest speed involved, so huge values neither overflow nor give NaN
/// (`rel_vel` may be infinite only if the true value exceeds `f64::MAX`).
///
/// ```
/// use glam::DVec2;
/// use standoff_guidance::solve_heading;
/// // Fly north at 10 m/s air speed in a 6 m/s west-to-east wind: crab to the north-west.
/// let sol = solve_heading(DVec2::Y, DVec2::new(6.0, 0.0), 10.0, 0.0);
/// assert!(sol.feasible);
/// assert!((sol.rel_vel - DVec2::new(0.0, 8.0)).length() < 1e-12);
/// // A 15 m/s wind cannot be crossed at 10 m/s: best effort, not feasible.
/// let sol = solve_heading(DVec2::Y, DVec2::new(15.0, 0.0), 10.0, 0.0);
/// assert!(!sol.feasible && sol.heading_rad.is_finite());
/// ```
#[inline]
pub fn solve_heading(
    course_dir: DVec2,
    drift_vel: DVec2,
    speed_m_s: f64,
    fallback_heading_rad: f64,
) -> HeadingSolution {
    let drift = if drift_vel.is_finite() {
        drift_vel
    } else {
        DVec2::ZERO
    };
    let speed = if speed_m_s.is_finite() {
        non_negative(speed_m_s)
    } else if speed_m_s == f64::INFINITY {
        f64::MAX
    } else {
        0.0
    };
    let fallback = wrap_angle(fallback_heading_rad);
    // Only the degenerate branches use it: computed there, not on the common path.
    let fallback_vel = || speed * heading_vec(fallback) + drift;
    let u = unit_or_zero(course_dir);
    if u == DVec2::ZERO {
        return HeadingSolution {
            heading_rad: fallback,
            rel_vel: fallback_vel(),
            feasible: true,
        };
    }
    let largest = speed.max(drift.x.abs()).max(drift.y.abs());
    if largest == 0.0 {
        // No air speed and no drift: the UAV cannot move at all.
        return HeadingSolution {
            heading_rad: fallback,
            rel_vel: DVec2::ZERO,
            feasible: false,
        };
    }
    // Work in units of the largest speed involved when squares could overflow or
    // underflow; ordinary speeds are used as they are (scale 1, no rounding).
    let (scale, v, c) = if (MODERATE_MIN..=MODERATE_MAX).contains(&largest) {
        (1.0, speed, drift)
    } else {
        (largest, speed / largest, drift / largest)
    };
    let c_par = c.dot(u);
    let c_perp = c.dot(u.perp());
    if c_perp.abs() <= v {
        let along = c_par + sqrt((v - c_perp.abs()) * (v + c_perp.abs()));
        // A drift as fast as the UAV (to within 8 ulp in squared speed) against the
        // course leaves no relative speed along it: infeasible, whatever the rounding.
        let no_progress =
            c_par < 0.0 && (v * v - c.length_squared()).abs() <= 8.0 * f64::EPSILON * (v * v);
        if along > 0.0 && !no_progress {
            let heading_rad = if v == 0.0 {
                fallback // the drift alone carries the UAV along the course
            } else {
                angle_of(along * u - c)
            };
            return HeadingSolution {
                heading_rad,
                rel_vel: scale * (along * u),
                feasible: true,
            };
        }
    }
    // Infeasible: here |drift| >= speed (if |drift| < speed the branch above succeeds).
    if v == 0.0 {
        return HeadingSolution {
            heading_rad: fallback,
            rel_vel: fallback_vel(),
            feasible: false,
        };
    }
    let c_len = c.length();
    let axis = c / c_len;
    let side = if axis.perp_dot(u) < 0.0 { -1.0 } else { 1.0 };
    let half = asin((v / c_len).min(1.0));
    let edge = DVec2::from_angle(side * half).rotate(axis);
    let air_dir = side * edge.perp();
    HeadingSolution {
        heading_rad: angle_of(air_dir),
        rel_vel: scale * (v * air_dir + c),
        feasible: false,
    }
}

/// Magnitudes whose squares neither overflow nor lose precision to underflow: within
/// this range vectors are normalised and speeds combined directly, outside it after
/// scaling by the largest component.
const MODERATE_MIN: f64 = 1e-140;
const MODERATE_MAX: f64 = 1e140;

/// `dir / |dir|`, or zero when `dir` is zero or not finite; huge and subnormal
/// directions are pre-scaled so that they normalise too. A direction that is already a
/// unit vector to within `1e-14` in squared length (the laws' fields are) is returned
/// as it is.
pub(crate) fn unit_or_zero(dir: DVec2) -> DVec2 {
    if (dir.length_squared() - 1.0).abs() <= 1e-14 {
        return dir;
    }
    if !dir.is_finite() {
        return DVec2::ZERO;
    }
    let m = dir.x.abs().max(dir.y.abs());
    if (MODERATE_MIN..=MODERATE_MAX).contains(&m) {
        dir.normalize()
    } else if m > 0.0 {
        (dir / m).normalize_or_zero()
    } else {
        DVec2::ZERO
    }
}

/// The command that makes the relative velocity follow `course_dir` (eq. 9-10) at the
/// UAV's current speed clamped to its limits (the laws never change speed): the heading
/// of [`solve_heading`] with `drift_vel = wind_vel - target_vel` and the current heading
/// as fallback.
///
/// Edges: as [`solve_heading`]; a zero `course_dir` keeps the current heading.
#[inline]
pub fn follow_course(course_dir: DVec2, input: &GuidanceInput) -> GuidanceCommand {
    let speed = input.limits.clamp_speed(input.uav.speed_m_s);
    let sol = solve_heading(
        course_dir,
        input.wind_vel - input.target_vel,
        speed,
        input.uav.heading_rad,
    );
    GuidanceCommand {
        heading_rad: sol.heading_rad,
        speed_m_s: speed,
        feasible: sol.feasible,
        mode: Default::default(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_abs_diff_eq;

    /// Angle between two vectors (rad).
    fn angle_between(a: DVec2, b: DVec2) -> f64 {
        a.angle_to(b).abs()
    }

    #[test]
    fn feasible_crosswind_and_moving_target() {
        let course = DVec2::new(1.0, 1.0).normalize();
        let wind = DVec2::new(-3.0, 5.0);
        let target_vel = DVec2::new(2.0, -1.0);
        let sol = solve_heading(course, wind - target_vel, 14.0, 0.0);
        assert!(sol.feasible);
        let rel = relative_velocity(14.0 * heading_vec(sol.heading_rad), wind, target_vel);
        assert_abs_diff_eq!(angle_between(rel, course), 0.0, epsilon = 1e-12);
        assert!(rel.dot(course) > 0.0);
        assert_abs_diff_eq!((rel - sol.rel_vel).length(), 0.0, epsilon = 1e-12);
    }

    #[test]
    fn no_drift_heads_along_course() {
        let sol = solve_heading(DVec2::new(0.0, -2.0), DVec2::ZERO, 10.0, 1.0);
        assert!(sol.feasible);
        assert_abs_diff_eq!(
            sol.heading_rad,
            -std::f64::consts::FRAC_PI_2,
            epsilon = 1e-15
        );
    }

    #[test]
    fn strong_tailwind_is_feasible() {
        // Drift faster than the UAV but along the course: still feasible.
        let sol = solve_heading(DVec2::X, DVec2::new(30.0, 0.0), 10.0, 0.0);
        assert!(sol.feasible);
        assert_abs_diff_eq!(sol.rel_vel.y, 0.0, epsilon = 1e-12);
        assert_abs_diff_eq!(sol.rel_vel.x, 40.0, epsilon = 1e-12);
    }

    #[test]
    fn drift_equal_to_speed_against_the_course_is_infeasible_for_any_rounding() {
        // |drift| = V exactly: every course with an upwind component gives a relative
        // speed of exactly zero along it; rounding must not decide the flag.
        for k in 0..360 {
            let toward = (k as f64).to_radians();
            let drift = 14.0 * heading_vec(toward);
            for j in 1..36 {
                let course = heading_vec(toward + std::f64::consts::FRAC_PI_2 + j as f64 * 0.0873);
                if course.dot(drift) < -1e-9 {
                    let sol = solve_heading(course, drift, 14.0, 0.0);
                    assert!(!sol.feasible, "toward {k} deg, course {j}: {sol:?}");
                }
            }
        }
    }

    #[test]
    fn crosswind_stronger_than_speed_is_infeasible_best_effort() {
        let course = DVec2::Y;
        let drift = DVec2::new(20.0, 0.0);
        let v = 10.0;
        let sol = solve_heading(course, drift, v, 0.0);
        assert!(!sol.feasible);
        assert!(sol.heading_rad.is_finite());
        let rel = v * heading_vec(sol.heading_rad) + drift;
        // Reachable directions lie within asin(V/|c|) = 30 deg of the drift; best effort
        // is the edge toward the course.
        assert_abs_diff_eq!(rel.to_angle(), 30f64.to_radians(), epsilon = 1e-12);
        // No other heading does better.
        for k in 0..3600 {
            let h = k as f64 * std::f64::consts::TAU / 3600.0;
            let other = v * heading_vec(h) + drift;
            assert!(angle_between(other, course) >= angle_between(rel, course) - 1e-12);
        }
    }

    #[test]
    fn headwind_stronger_than_speed_is_infeasible() {
        // c_perp = 0 but s = c_par + V < 0: the UAV is blown backwards.
        let sol = solve_heading(DVec2::X, DVec2::new(-15.0, 0.0), 10.0, 0.0);
        assert!(!sol.feasible);
        assert!(sol.heading_rad.is_finite() && sol.rel_vel.is_finite());
        // Course exactly opposite the drift: the counter-clockwise edge is chosen.
        assert!(DVec2::new(-1.0, 0.0).perp_dot(sol.rel_vel) > 0.0);
        assert_abs_diff_eq!(
            angle_between(sol.rel_vel, DVec2::new(-1.0, 0.0)),
            (10.0f64 / 15.0).asin(),
            epsilon = 1e-12
        );
    }

    #[test]
    fn degenerate_inputs_are_finite() {
        let bad = [f64::NAN, f64::INFINITY, -1.0, 0.0];
        for &v in &bad {
            for dir in [DVec2::ZERO, DVec2::NAN, DVec2::X] {
                for drift in [DVec2::ZERO, DVec2::splat(f64::NAN), DVec2::new(3.0, 0.0)] {
                    let sol = solve_heading(dir, drift, v, f64::NAN);
                    assert!(sol.heading_rad.is_finite());
                    assert!(sol.heading_rad > -std::f64::consts::PI - 1e-15);
                }
            }
        }
        let sol = solve_heading(DVec2::ZERO, DVec2::ZERO, 10.0, 0.7);
        assert!(sol.feasible);
        assert_abs_diff_eq!(sol.heading_rad, 0.7, epsilon = 1e-15);
        let still = solve_heading(DVec2::X, DVec2::ZERO, 0.0, 0.7);
        assert!(!still.feasible);
        assert_eq!(still.rel_vel, DVec2::ZERO);
        let carried = solve_heading(DVec2::X, DVec2::new(3.0, 0.0), 0.0, 0.7);
        assert!(carried.feasible);
        assert_abs_diff_eq!(carried.rel_vel.x, 3.0, epsilon = 1e-15);
    }

    #[test]
    fn huge_speeds_neither_overflow_nor_nan() {
        for (v, drift) in [
            (f64::MAX, DVec2::new(1.0, 0.0)),
            (f64::INFINITY, DVec2::ZERO),
            (1.0, DVec2::new(f64::MAX, -f64::MAX)),
            (f64::MAX, DVec2::new(f64::MAX, f64::MAX)),
        ] {
            for course in [DVec2::X, DVec2::Y, DVec2::new(-1.0, 1.0)] {
                let sol = solve_heading(course, drift, v, 0.0);
                assert!(sol.heading_rad.is_finite());
                assert!(!sol.rel_vel.is_nan(), "{v} {drift} {course}: {sol:?}");
            }
        }
        let tiny = solve_heading(DVec2::new(0.0, 1e-320), DVec2::ZERO, 10.0, 0.0);
        assert_abs_diff_eq!(
            tiny.heading_rad,
            std::f64::consts::FRAC_PI_2,
            epsilon = 1e-15
        );
        let huge = solve_heading(DVec2::new(-1e308, 0.0), DVec2::ZERO, 10.0, 0.0);
        assert_abs_diff_eq!(huge.heading_rad, std::f64::consts::PI, epsilon = 1e-15);
        // Scaling keeps ordinary answers exact.
        let sol = solve_heading(DVec2::Y, DVec2::new(6e150, 0.0), 1e151, 0.0);
        assert!(sol.feasible);
        assert_abs_diff_eq!(sol.rel_vel.y / 8e150, 1.0, epsilon = 1e-12);
    }

    #[test]
    fn relative_velocity_adds_wind_and_subtracts_target() {
        let v = relative_velocity(
            DVec2::new(14.0, 0.0),
            DVec2::new(0.0, 3.0),
            DVec2::new(4.0, 0.0),
        );
        assert_eq!(v, DVec2::new(10.0, 3.0));
    }
}
