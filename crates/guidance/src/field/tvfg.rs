//! Tangent vector field guidance, TVFG (eq. 5-7): fly straight at the tangent point of the
//! standoff circle that matches the orbit direction (Prop. 1).

use crate::math::{hypot, sqrt};
use glam::DVec2;
use standoff_geometry::{Circle, tangent_points, wrap_angle};

use crate::uav::non_negative;
use crate::wind::{follow_course, solve_heading, unit_or_zero};
use crate::{GuidanceCommand, GuidanceInput, GuidanceLaw, OrbitDirection};

/// How a tangent law aims once the tangent point is less than one sample ahead.
///
/// The UAV only changes heading at samples, so within one sample of the tangent point it
/// overshoots along the tangent line. With [`TangentAim::TangentPoint`] (the paper) the
/// sampled orbit settles into a two-cycle whose phase depends on the approach, and its
/// ASB lies between [`crate::asb_bound_tlvfg`] and a larger value (see its derivation).
/// `#[non_exhaustive]`: a later version may add aims.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
#[non_exhaustive]
pub enum TangentAim {
    /// The paper's TVFG: always aim straight at the tangent point (eq. 6-7).
    #[default]
    TangentPoint,
    /// Sample-aware extension (not in the paper): when the tangent point is between half
    /// a step and one step ahead (`L/2 < d < L`, `L` the relative distance flown in one
    /// sample), turn slightly outward so that the next sample lands on the circle of
    /// radius `sqrt(R^2 + L^2/4)`, on the orbit side. From there every chord is tangent
    /// to the standoff circle at its midpoint, the symmetric polygon of Prop. 3(i), so
    /// the ASB is exactly [`crate::asb_bound_tlvfg`] whatever the approach. The
    /// corrected chord stays outside the standoff circle (it is turned outward of the
    /// tangent line); farther out, and for `d <= L/2`, this is the paper's TVFG.
    ChordMidpoint,
}

/// Tangent vector field guidance (eq. 5-7) toward a standoff circle of radius `R_t`.
///
/// Outside the circle the field is the unit vector from the UAV to the tangent point
/// (eq. 5) whose tangent continues in the orbit direction: the CCW point `.0` of
/// [`tangent_points`] for [`OrbitDirection::Ccw`], the CW point `.1` for
/// [`OrbitDirection::Cw`] (Prop. 1: the shortest way onto the orbit in that direction).
///
/// **Eq. 6 as printed** is `phi_r = arctan((y_u - y_o) / (x_u - x_o))`: the direction of
/// `u - o`, from the tangent point *to* the UAV, and as an arctan of a ratio only defined
/// modulo pi. The course toward the tangent point is the opposite one; this crate uses
/// `atan2(y_o - y_u, x_o - x_u)`, i.e. the unit vector `o - u` of eq. 7 with
/// `lambda_2 = 1 / |o - u|`.
///
/// **Inside or on the circle** no tangent exists; as in the paper the plain TVFG keeps
/// the current heading (field zero, command = current heading, `feasible = true`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Tvfg {
    radius_m: f64,
    direction: OrbitDirection,
    aim: TangentAim,
}

impl Tvfg {
    /// TVFG for standoff radius `radius_m` orbiting in `direction`, aiming at the tangent
    /// point ([`TangentAim::TangentPoint`]). A NaN or negative radius counts as 0 (the
    /// field then points at the target).
    pub fn new(radius_m: f64, direction: OrbitDirection) -> Self {
        Self {
            radius_m: non_negative(radius_m),
            direction,
            aim: TangentAim::TangentPoint,
        }
    }

    /// The same law with another [`TangentAim`].
    pub fn with_aim(self, aim: TangentAim) -> Self {
        Self { aim, ..self }
    }

    /// Orbit direction.
    pub fn direction(&self) -> OrbitDirection {
        self.direction
    }

    /// Tangent aim.
    pub fn aim(&self) -> TangentAim {
        self.aim
    }

    /// The tangent point (eq. 5) matching the orbit direction, if `rel_pos` is outside
    /// the circle.
    pub fn tangent_point(&self, rel_pos: DVec2) -> Option<DVec2> {
        let circle = Circle::new(DVec2::ZERO, self.radius_m);
        let (ccw, cw) = tangent_points(rel_pos, &circle)?;
        Some(match self.direction {
            OrbitDirection::Ccw => ccw,
            OrbitDirection::Cw => cw,
        })
    }

    /// Unit course from `rel_pos` toward the tangent point (eq. 5-7) and the distance to
    /// that point, if `rel_pos` is outside the circle (`None` inside, on it, or for
    /// non-finite input).
    ///
    /// With `d = rel_pos`, `D = |d|^2` and the tangent length `L = sqrt(D - R^2)`, eq. 5
    /// gives `t - d = (L / D) (-L d +- R perp(d))`, and `|-L d +- R perp(d)| = D`; so the
    /// course is `(-L d +- R perp(d)) / D` (the sign is the orbit direction's) and the
    /// distance is `L`: one square root and one division, independent of each other.
    /// Positions too large or too small to square fall back to [`tangent_points`]'
    /// scaled form.
    ///
    /// ```
    /// use glam::DVec2;
    /// use standoff_guidance::{OrbitDirection, Tvfg};
    /// let law = Tvfg::new(30.0, OrbitDirection::Ccw);
    /// let (course, len) = law.tangent_course(DVec2::new(50.0, 0.0)).unwrap();
    /// assert!((len - 40.0).abs() < 1e-12); // 30-40-50 triangle
    /// assert!((course - DVec2::new(-0.8, 0.6)).length() < 1e-15);
    /// assert!(law.tangent_course(DVec2::new(30.0, 0.0)).is_none()); // on the circle
    /// ```
    #[inline]
    pub fn tangent_course(&self, rel_pos: DVec2) -> Option<(DVec2, f64)> {
        let dist_sq = rel_pos.length_squared();
        let r_sq = self.radius_m * self.radius_m;
        if !(1e-280..=1e280).contains(&dist_sq) || r_sq > 1e280 {
            let to_t = self.tangent_point(rel_pos)? - rel_pos;
            return Some((unit_or_zero(to_t), hypot(to_t.x, to_t.y)));
        }
        if dist_sq <= r_sq {
            return None;
        }
        let tangent_len = sqrt(dist_sq - r_sq);
        let inv_dist_sq = 1.0 / dist_sq;
        let course = (rel_pos * -tangent_len
            + rel_pos.perp() * (self.direction.sign() * self.radius_m))
            * inv_dist_sq;
        Some((course, tangent_len))
    }

    /// Command outside the circle, given the [`Tvfg::tangent_course`] `(u, tangent_len)`
    /// at `input.rel_pos`: the wind-triangle heading along `u`, with the
    /// [`TangentAim::ChordMidpoint`] correction when that aim is chosen and applies.
    #[inline]
    pub(crate) fn command_along(
        &self,
        input: &GuidanceInput,
        u: DVec2,
        tangent_len: f64,
    ) -> GuidanceCommand {
        let cmd = follow_course(u, input);
        if self.aim == TangentAim::ChordMidpoint
            && cmd.feasible
            && let Some(better) = self.chord_midpoint(input, input.rel_pos, tangent_len, u, cmd)
        {
            return better;
        }
        cmd
    }

    /// [`TangentAim::ChordMidpoint`] correction, or `None` when it does not apply
    /// (tangent point not between half a step and one step ahead, bad `dt_s`, or an
    /// infeasible corrected course).
    fn chord_midpoint(
        &self,
        input: &GuidanceInput,
        p: DVec2,
        d: f64,
        tangent_dir: DVec2,
        tangent_cmd: GuidanceCommand,
    ) -> Option<GuidanceCommand> {
        let dt = input.dt_s;
        if !(dt.is_finite() && dt > 0.0) {
            return None;
        }
        let drift = input.wind_vel - input.target_vel;
        let speed = tangent_cmd.speed_m_s;
        let mut step = solve_heading(tangent_dir, drift, speed, tangent_cmd.heading_rad)
            .rel_vel
            .length()
            * dt;
        if !(step.is_finite() && 0.5 * step < d && d < step) {
            return None;
        }
        let r = p.length();
        let e_r = p / r;
        let e_side = self.direction.sign() * e_r.perp();
        let mut cmd = tangent_cmd;
        // The relative step length depends on the course through the wind triangle:
        // a few fixed-point passes settle it (one suffices without drift).
        for _ in 0..4 {
            let r0_sq = self.radius_m * self.radius_m + 0.25 * step * step;
            // Intersection of |q| = r0 with |q - p| = step, on the orbit side.
            let a = (r * r + r0_sq - step * step) / (2.0 * r);
            let h = sqrt((r0_sq - a * a).max(0.0));
            let q = a * e_r + h * e_side;
            let sol = solve_heading((q - p).normalize_or_zero(), drift, speed, cmd.heading_rad);
            if !sol.feasible {
                return None;
            }
            cmd.heading_rad = sol.heading_rad;
            let new_step = sol.rel_vel.length() * dt;
            if (new_step - step).abs() <= 1e-12 * step {
                break;
            }
            step = new_step;
        }
        Some(cmd)
    }
}

/// The command that keeps the current heading at the current (clamped) speed.
pub(crate) fn keep_heading(input: &GuidanceInput) -> GuidanceCommand {
    let speed = input.limits.clamp_speed(input.uav.speed_m_s);
    GuidanceCommand {
        heading_rad: wrap_angle(input.uav.heading_rad),
        speed_m_s: speed,
        feasible: true,
        mode: Default::default(),
    }
}

impl GuidanceLaw for Tvfg {
    /// Unit vector toward the tangent point (eq. 5-7) outside the circle; zero inside or
    /// on it and for non-finite `rel_pos`.
    ///
    /// ```
    /// use glam::DVec2;
    /// use standoff_guidance::{GuidanceLaw, OrbitDirection, Tvfg};
    /// let law = Tvfg::new(30.0, OrbitDirection::Ccw);
    /// let f = law.field(DVec2::new(60.0, 0.0));
    /// // Tangent point at +60 degrees: course 150 degrees, toward the north-west.
    /// assert!((f - DVec2::from_angle(150f64.to_radians())).length() < 1e-12);
    /// assert_eq!(law.field(DVec2::new(10.0, 0.0)), DVec2::ZERO);
    /// ```
    fn field(&self, rel_pos: DVec2) -> DVec2 {
        self.tangent_course(rel_pos)
            .map_or(DVec2::ZERO, |(course, _)| course)
    }

    /// Outside: the wind-triangle heading along the field (with the [`TangentAim`]
    /// correction if chosen). Inside or on the circle: the current heading.
    fn command(&self, input: &GuidanceInput) -> GuidanceCommand {
        match self.tangent_course(input.rel_pos) {
            Some((u, tangent_len)) => self.command_along(input, u, tangent_len),
            None => keep_heading(input),
        }
    }

    fn radius_m(&self) -> f64 {
        self.radius_m
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{UavLimits, UavState};
    use approx::assert_abs_diff_eq;

    fn input(rel_pos: DVec2, heading_rad: f64) -> GuidanceInput {
        GuidanceInput {
            rel_pos,
            target_vel: DVec2::ZERO,
            wind_vel: DVec2::ZERO,
            uav: UavState::new(rel_pos, heading_rad, 14.0),
            limits: UavLimits::constant_speed(14.0, 30f64.to_radians()),
            dt_s: 1.0,
        }
    }

    #[test]
    fn field_points_at_the_orbit_direction_tangent_point() {
        for dir in [OrbitDirection::Ccw, OrbitDirection::Cw] {
            let law = Tvfg::new(30.0, dir);
            let p = DVec2::new(100.0, 100.0);
            let t = law.tangent_point(p).unwrap();
            assert_abs_diff_eq!(t.length(), 30.0, epsilon = 1e-12);
            let f = law.field(p);
            assert_abs_diff_eq!(f.length(), 1.0, epsilon = 1e-12);
            // Continuing along the circle at t goes in the orbit direction.
            let orbit_tangent = dir.sign() * t.perp() / 30.0;
            assert_abs_diff_eq!((f - orbit_tangent).length(), 0.0, epsilon = 1e-12);
        }
    }

    #[test]
    fn tangent_course_is_the_unit_vector_to_the_eq5_point() {
        // The fast form (-L p +- R perp(p)) / |p|^2 against eq. 5's point, all around, from
        // just outside the circle to far away, and through the scaled fallback (huge and
        // tiny positions).
        for dir in [OrbitDirection::Ccw, OrbitDirection::Cw] {
            let law = Tvfg::new(30.0, dir);
            for k in 0..400 {
                let angle = k as f64 * 0.157;
                let dist = 30.0 * (1.0 + 1e-9) + (k as f64).powi(3) * 0.05;
                let p = dist * DVec2::from_angle(angle);
                let t = law.tangent_point(p).unwrap();
                let (course, len) = law.tangent_course(p).unwrap();
                assert_abs_diff_eq!(len, (t - p).length(), epsilon = 1e-9 * dist);
                assert_abs_diff_eq!(course.length(), 1.0, epsilon = 1e-14);
                if len > 1e-3 {
                    let expect = (t - p).normalize();
                    assert_abs_diff_eq!((course - expect).length(), 0.0, epsilon = 1e-12);
                }
            }
            for p in [DVec2::new(1e200, -3e199), DVec2::new(-1e-200, 1e-200)] {
                let small = Tvfg::new(1e-201, dir);
                let (course, _) = small.tangent_course(p).unwrap();
                assert_abs_diff_eq!(course.length(), 1.0, epsilon = 1e-12);
            }
            assert!(law.tangent_course(DVec2::new(0.0, 30.0)).is_none());
            assert!(law.tangent_course(DVec2::new(f64::NAN, 40.0)).is_none());
        }
    }

    #[test]
    fn inside_keeps_heading() {
        let law = Tvfg::new(30.0, OrbitDirection::Ccw);
        for p in [DVec2::ZERO, DVec2::new(10.0, 5.0), DVec2::new(30.0, 0.0)] {
            assert_eq!(law.field(p), DVec2::ZERO);
            let cmd = law.command(&input(p, 1.25));
            assert_eq!(cmd.heading_rad, 1.25);
            assert!(cmd.feasible);
        }
    }

    #[test]
    fn chord_midpoint_lands_on_the_vertex_circle() {
        let law = Tvfg::new(40.0, OrbitDirection::Ccw).with_aim(TangentAim::ChordMidpoint);
        // Tangent point 10 m ahead (between L/2 = 7 and L = 14).
        let p = DVec2::new(40.0, -10.0);
        let cmd = law.command(&input(p, std::f64::consts::FRAC_PI_2));
        let q = p + 14.0 * DVec2::from_angle(cmd.heading_rad);
        assert_abs_diff_eq!(q.length(), (1600.0f64 + 49.0).sqrt(), epsilon = 1e-9);
        assert!(
            q.perp_dot(p) < 0.0,
            "next sample is counter-clockwise of this one"
        );
        // Farther out it is plain TVFG.
        let far = DVec2::new(40.0, -30.0);
        let a = law.command(&input(far, 0.0));
        let b = Tvfg::new(40.0, OrbitDirection::Ccw).command(&input(far, 0.0));
        assert_eq!(a, b);
    }
}
