//! The air velocity that produces a desired relative velocity within the airspeed band
//! (eq. P1 and P12 of [`crate::plus`]).

use crate::math::sqrt;
use glam::DVec2;

/// Air velocity chosen by [`air_for_rel_vel`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AirSolution {
    /// Air velocity `a` (m/s); its length is within the airspeed band.
    pub air_vel: DVec2,
    /// True when the relative velocity `a + drift` points along the desired one (only its
    /// magnitude had to change, or nothing did); false for the best effort.
    pub course_held: bool,
}

/// The air velocity `a` with `speed_min <= |a| <= speed_max` that makes the relative
/// velocity `a + drift_vel` (eq. P1) match `rel_vel_des` as well as the band allows
/// (eq. P12):
///
/// 1. `a = rel_vel_des - drift_vel` if its length is inside the band (exact);
/// 2. else keep the direction `u` of `rel_vel_des` and take the band edge `V` nearest to
///    that length: the relative speeds along `u` at airspeed `V` are the roots
///    `s = d_u +- sqrt(V^2 - d_perp^2)` (`d_u`, `d_perp` the components of the drift along
///    and across `u`); the positive root nearest `|rel_vel_des|` is taken. The upper root
///    is the usual forward flight, the lower one (when the drift exceeds `V`) flies
///    backwards through the air, heading into the drift;
/// 3. if no positive root exists (the course cannot be flown at all), the radial
///    projection of `rel_vel_des - drift_vel` onto the band, which is the reachable
///    relative velocity closest to the desired one; `course_held = false`.
///
/// Edges: a zero `rel_vel_des` asks for `a = -drift_vel` (stand still relative to the
/// target), clamped to the band; if that is zero too the air velocity points east at
/// `speed_min`. Non-finite inputs count as zero; bounds are used as given (`speed_min`
/// is raised to `speed_max` if larger). The result is always finite.
pub fn air_for_rel_vel(
    rel_vel_des: DVec2,
    drift_vel: DVec2,
    speed_min_m_s: f64,
    speed_max_m_s: f64,
) -> AirSolution {
    let finite = |v: DVec2| if v.is_finite() { v } else { DVec2::ZERO };
    let v_des = finite(rel_vel_des);
    let drift = finite(drift_vel);
    let hi = if speed_max_m_s.is_finite() && speed_max_m_s > 0.0 {
        speed_max_m_s
    } else {
        0.0
    };
    let lo = if speed_min_m_s.is_finite() && speed_min_m_s > 0.0 {
        speed_min_m_s.min(hi)
    } else {
        0.0
    };
    let a0 = v_des - drift;
    let m = a0.length();
    if (lo..=hi).contains(&m) && m.is_finite() {
        return AirSolution {
            air_vel: a0,
            course_held: true,
        };
    }
    let edge = if m < lo { lo } else { hi };
    let radial = || {
        let dir = if m > 0.0 && m.is_finite() {
            a0 / m
        } else {
            DVec2::X
        };
        edge * dir
    };
    let speed_des = v_des.length();
    if speed_des > 0.0 && speed_des.is_finite() {
        let u = v_des / speed_des;
        let d_u = drift.dot(u);
        let d_perp = drift.dot(u.perp());
        let disc = (edge - d_perp.abs()) * (edge + d_perp.abs());
        if disc >= 0.0 {
            let root = sqrt(disc);
            let best = [d_u + root, d_u - root]
                .into_iter()
                .filter(|s| *s > 0.0)
                .min_by(|a, b| (a - speed_des).abs().total_cmp(&(b - speed_des).abs()));
            if let Some(s) = best {
                let air = s * u - drift;
                // Rescale away the rounding so the length is exactly the band edge.
                let len = air.length();
                let air = if len > 0.0 { air * (edge / len) } else { air };
                return AirSolution {
                    air_vel: air,
                    course_held: true,
                };
            }
        }
        return AirSolution {
            air_vel: radial(),
            course_held: false,
        };
    }
    // Asked to stand still but the drift is outside the band: closest reachable.
    AirSolution {
        air_vel: radial(),
        course_held: false,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_abs_diff_eq;

    #[test]
    fn inside_the_band_is_exact() {
        let d = DVec2::new(-3.0, 4.0);
        let v = DVec2::new(10.0, 2.0);
        let sol = air_for_rel_vel(v, d, 10.0, 20.0);
        assert!(sol.course_held);
        assert_abs_diff_eq!((sol.air_vel + d - v).length(), 0.0, epsilon = 1e-12);
    }

    #[test]
    fn too_fast_keeps_the_course_at_max_speed() {
        let d = DVec2::new(0.0, 5.0);
        let v = DVec2::new(40.0, 0.0);
        let sol = air_for_rel_vel(v, d, 10.0, 20.0);
        assert!(sol.course_held);
        assert_abs_diff_eq!(sol.air_vel.length(), 20.0, epsilon = 1e-12);
        let rel = sol.air_vel + d;
        assert_abs_diff_eq!(rel.y, 0.0, epsilon = 1e-12);
        assert_abs_diff_eq!(rel.x, (400.0f64 - 25.0).sqrt(), epsilon = 1e-12);
    }

    #[test]
    fn impossible_course_is_the_closest_reachable_velocity() {
        // Upwind against 30 m/s with at most 20 m/s: no positive root.
        let d = DVec2::new(30.0, 0.0);
        let sol = air_for_rel_vel(DVec2::new(-5.0, 0.0), d, 10.0, 20.0);
        assert!(!sol.course_held);
        assert_abs_diff_eq!(sol.air_vel.x, -20.0, epsilon = 1e-12);
        assert_abs_diff_eq!(sol.air_vel.y, 0.0, epsilon = 1e-12);
        // Brute force: no air velocity in the band comes closer to the desired one.
        let want = DVec2::new(-5.0, 0.0);
        let got = (sol.air_vel + d - want).length();
        for i in 0..=20 {
            for k in 0..360 {
                let speed = 10.0 + 0.5 * i as f64;
                let a = speed * DVec2::from_angle((k as f64).to_radians());
                assert!((a + d - want).length() >= got - 1e-9);
            }
        }
    }

    #[test]
    fn degenerate_inputs_are_finite_and_in_band() {
        for v in [DVec2::ZERO, DVec2::NAN, DVec2::new(1.0, 0.0)] {
            for d in [
                DVec2::ZERO,
                DVec2::splat(f64::INFINITY),
                DVec2::new(50.0, 0.0),
            ] {
                for (lo, hi) in [(10.0, 20.0), (0.0, 0.0), (f64::NAN, 5.0), (30.0, 20.0)] {
                    let sol = air_for_rel_vel(v, d, lo, hi);
                    assert!(sol.air_vel.is_finite());
                    let hi_ok = if hi > 0.0 { hi } else { 0.0 };
                    assert!(sol.air_vel.length() <= hi_ok + 1e-9, "{v} {d} {lo} {hi}");
                }
            }
        }
        let still = air_for_rel_vel(DVec2::ZERO, DVec2::ZERO, 10.0, 20.0);
        assert_abs_diff_eq!(still.air_vel.x, 10.0, epsilon = 1e-12);
    }

    #[test]
    fn air_for_rel_vel_examples() {
        // Hold still in a 13 m/s wind with a 10-20 m/s UAV: head into the wind at 13 m/s.
        let sol = air_for_rel_vel(DVec2::ZERO, DVec2::new(13.0, 0.0), 10.0, 20.0);
        assert!(sol.course_held && (sol.air_vel - DVec2::new(-13.0, 0.0)).length() < 1e-12);
        // Drift backwards at 2 m/s in that wind: 11 m/s is needed, inside the band.
        let sol = air_for_rel_vel(DVec2::new(2.0, 0.0), DVec2::new(13.0, 0.0), 10.0, 20.0);
        assert!((sol.air_vel.x + 11.0).abs() < 1e-12);
        // 5 m/s backwards would need 8 m/s air speed: the slower root at 10 m/s gives 3 m/s.
        let sol = air_for_rel_vel(DVec2::new(5.0, 0.0), DVec2::new(13.0, 0.0), 10.0, 20.0);
        assert!(sol.course_held && (sol.air_vel.x + 10.0).abs() < 1e-12);
    }
}
