//! The unicycle UAV of eq. 2: limits, state and the discrete heading-then-move step.

use glam::DVec2;
use standoff_geometry::{heading_vec, wrap_angle};

use crate::GuidanceCommand;

/// Speed and turn-rate limits of a fixed-wing UAV (the constraints of eq. 2).
///
/// Values are used as given; [`UavLimits::clamp_speed`] and
/// [`UavLimits::turn_rate_limit_rad_s`] define what happens with inconsistent ones
/// (NaN, negative, `speed_min_m_s > speed_max_m_s`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct UavLimits {
    /// Minimum airspeed `v_min` (m/s).
    pub speed_min_m_s: f64,
    /// Maximum airspeed `v_max` (m/s).
    pub speed_max_m_s: f64,
    /// Maximum turn rate `alpha` (rad/s), `|w| <= alpha`.
    pub turn_rate_max_rad_s: f64,
    /// Optional minimum turn radius `R` (m); when given, also `|w| <= V / R`.
    pub min_turn_radius_m: Option<f64>,
}

impl UavLimits {
    /// Limits for a UAV flying at one fixed speed (`speed_min = speed_max = speed_m_s`)
    /// with turn rate at most `turn_rate_max_rad_s` and no minimum turn radius.
    ///
    /// ```
    /// use standoff_guidance::UavLimits;
    /// let limits = UavLimits::constant_speed(14.0, 30f64.to_radians());
    /// assert_eq!(limits.clamp_speed(20.0), 14.0);
    /// ```
    pub fn constant_speed(speed_m_s: f64, turn_rate_max_rad_s: f64) -> Self {
        Self {
            speed_min_m_s: speed_m_s,
            speed_max_m_s: speed_m_s,
            turn_rate_max_rad_s,
            min_turn_radius_m: None,
        }
    }

    /// Turn-rate limit at airspeed `speed_m_s`: `min(turn_rate_max, V / min_turn_radius)`
    /// (eq. 2 and the no-slip bound `|w| <= V / R` below it).
    ///
    /// Edges: a NaN or negative `turn_rate_max_rad_s` counts as 0; a missing, zero,
    /// negative or NaN minimum turn radius imposes no extra limit; a NaN or negative
    /// speed counts as 0 (so with a minimum turn radius the limit is 0). The result is
    /// never NaN and never negative (it may be `+inf` if `turn_rate_max_rad_s` is).
    ///
    /// ```
    /// use standoff_guidance::UavLimits;
    /// let mut limits = UavLimits::constant_speed(14.0, 1.0);
    /// limits.min_turn_radius_m = Some(28.0);
    /// assert_eq!(limits.turn_rate_limit_rad_s(14.0), 0.5);
    /// ```
    pub fn turn_rate_limit_rad_s(&self, speed_m_s: f64) -> f64 {
        let w_max = non_negative(self.turn_rate_max_rad_s);
        match self.min_turn_radius_m {
            Some(r_min) if r_min > 0.0 => w_max.min(non_negative(speed_m_s) / r_min),
            _ => w_max,
        }
    }

    /// Clamps `speed_m_s` to `[speed_min_m_s, speed_max_m_s]`.
    ///
    /// Edges: NaN speed gives `speed_min_m_s`; if `speed_min_m_s > speed_max_m_s` the
    /// maximum wins; the result is never negative (negative limits count as 0), never NaN
    /// (NaN limits count as 0) and never infinite (at most `f64::MAX`).
    pub fn clamp_speed(&self, speed_m_s: f64) -> f64 {
        let lo = non_negative(self.speed_min_m_s);
        let hi = non_negative(self.speed_max_m_s);
        let v = if speed_m_s.is_nan() { lo } else { speed_m_s };
        v.max(lo).min(hi).min(f64::MAX)
    }
}

/// UAV kinematic state in the world frame: position, heading and airspeed (eq. 2).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct UavState {
    /// Position (m), east = x, north = y.
    pub pos: DVec2,
    /// Heading `theta` (rad, counter-clockwise from east).
    pub heading_rad: f64,
    /// Airspeed `V` (m/s).
    pub speed_m_s: f64,
}

impl UavState {
    /// Creates a state from position, heading and airspeed.
    pub fn new(pos: DVec2, heading_rad: f64, speed_m_s: f64) -> Self {
        Self {
            pos,
            heading_rad,
            speed_m_s,
        }
    }

    /// Air velocity `V (cos theta, sin theta)` (m/s), the first term of eq. 9-10.
    pub fn air_vel(&self) -> DVec2 {
        self.speed_m_s * heading_vec(self.heading_rad)
    }

    /// Advances the state by one sample of length `dt_s` (the discrete form of eq. 2,
    /// the simulator's heading-then-move Euler step):
    ///
    /// 1. the speed becomes `cmd.speed_m_s` clamped by [`UavLimits::clamp_speed`];
    /// 2. the heading turns toward `cmd.heading_rad` the shorter way by at most
    ///    `turn_rate_limit_rad_s(V) * dt_s` (an error of exactly pi turns
    ///    counter-clockwise); the stored heading is wrapped to (-pi, pi];
    /// 3. the UAV moves straight: `pos += dt_s * (V (cos theta, sin theta) + wind_vel)`.
    ///
    /// Edges: a NaN, infinite, zero or negative `dt_s` leaves the state unchanged; a
    /// non-finite commanded heading keeps the current heading; a non-finite `wind_vel`
    /// counts as no wind.
    ///
    /// ```
    /// use glam::DVec2;
    /// use standoff_guidance::{GuidanceCommand, UavLimits, UavState};
    /// let limits = UavLimits::constant_speed(10.0, 0.5);
    /// let mut uav = UavState::new(DVec2::ZERO, 0.0, 10.0);
    /// let cmd = GuidanceCommand::new(3.0, 10.0);
    /// uav.step(&cmd, &limits, DVec2::ZERO, 1.0);
    /// assert!((uav.heading_rad - 0.5).abs() < 1e-12); // turn limited to 0.5 rad
    /// assert!((uav.pos - 10.0 * DVec2::new(0.5f64.cos(), 0.5f64.sin())).length() < 1e-12);
    /// ```
    pub fn step(&mut self, cmd: &GuidanceCommand, limits: &UavLimits, wind_vel: DVec2, dt_s: f64) {
        if !(dt_s.is_finite() && dt_s > 0.0) {
            return;
        }
        let speed = limits.clamp_speed(cmd.speed_m_s);
        let max_turn = limits.turn_rate_limit_rad_s(speed) * dt_s;
        if cmd.heading_rad.is_finite() && self.heading_rad.is_finite() {
            let err = wrap_angle(cmd.heading_rad - self.heading_rad);
            self.heading_rad = wrap_angle(self.heading_rad + err.clamp(-max_turn, max_turn));
        } else if !self.heading_rad.is_finite() {
            // A corrupt current heading jumps to the command (or east if both are bad).
            self.heading_rad = if cmd.heading_rad.is_finite() {
                wrap_angle(cmd.heading_rad)
            } else {
                0.0
            };
        }
        self.speed_m_s = speed;
        let wind = if wind_vel.is_finite() {
            wind_vel
        } else {
            DVec2::ZERO
        };
        self.pos += dt_s * (speed * heading_vec(self.heading_rad) + wind);
    }
}

/// `x` if it is a non-negative number, else 0 (NaN and negatives count as 0).
pub(crate) fn non_negative(x: f64) -> f64 {
    if x > 0.0 { x } else { 0.0 }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_abs_diff_eq;
    use std::f64::consts::{FRAC_PI_2, PI};

    fn cmd(heading_rad: f64, speed_m_s: f64) -> GuidanceCommand {
        GuidanceCommand {
            heading_rad,
            speed_m_s,
            feasible: true,
            mode: Default::default(),
        }
    }

    #[test]
    fn turn_rate_limit_takes_the_smaller_bound() {
        let mut l = UavLimits::constant_speed(14.0, 30f64.to_radians());
        assert_abs_diff_eq!(
            l.turn_rate_limit_rad_s(14.0),
            30f64.to_radians(),
            epsilon = 1e-15
        );
        l.min_turn_radius_m = Some(100.0);
        assert_abs_diff_eq!(l.turn_rate_limit_rad_s(14.0), 0.14, epsilon = 1e-15);
        l.min_turn_radius_m = Some(0.0);
        assert_abs_diff_eq!(
            l.turn_rate_limit_rad_s(14.0),
            30f64.to_radians(),
            epsilon = 1e-15
        );
        l.turn_rate_max_rad_s = f64::NAN;
        assert_eq!(l.turn_rate_limit_rad_s(14.0), 0.0);
    }

    #[test]
    fn clamp_speed_edges() {
        let l = UavLimits {
            speed_min_m_s: 10.0,
            speed_max_m_s: 20.0,
            turn_rate_max_rad_s: 1.0,
            min_turn_radius_m: None,
        };
        assert_eq!(l.clamp_speed(5.0), 10.0);
        assert_eq!(l.clamp_speed(25.0), 20.0);
        assert_eq!(l.clamp_speed(15.0), 15.0);
        assert_eq!(l.clamp_speed(f64::NAN), 10.0);
        let bad = UavLimits {
            speed_min_m_s: 30.0,
            ..l
        };
        assert_eq!(bad.clamp_speed(25.0), 20.0);
    }

    #[test]
    fn step_turns_the_short_way_then_moves() {
        let l = UavLimits::constant_speed(10.0, 0.1);
        let mut s = UavState::new(DVec2::ZERO, 3.0, 10.0);
        // Command just past -pi: shorter way is counter-clockwise through pi.
        s.step(&cmd(-3.0, 10.0), &l, DVec2::ZERO, 1.0);
        assert_abs_diff_eq!(s.heading_rad, 3.1, epsilon = 1e-12);
        let mut s = UavState::new(DVec2::ZERO, 0.0, 10.0);
        s.step(&cmd(0.05, 10.0), &l, DVec2::new(1.0, 2.0), 2.0);
        assert_abs_diff_eq!(s.heading_rad, 0.05, epsilon = 1e-12);
        let expect = 2.0 * (10.0 * DVec2::new(0.05f64.cos(), 0.05f64.sin()) + DVec2::new(1.0, 2.0));
        assert_abs_diff_eq!(s.pos.x, expect.x, epsilon = 1e-12);
        assert_abs_diff_eq!(s.pos.y, expect.y, epsilon = 1e-12);
    }

    #[test]
    fn step_error_of_pi_turns_ccw() {
        let l = UavLimits::constant_speed(10.0, 0.1);
        let mut s = UavState::new(DVec2::ZERO, 0.0, 10.0);
        s.step(&cmd(PI, 10.0), &l, DVec2::ZERO, 1.0);
        assert_abs_diff_eq!(s.heading_rad, 0.1, epsilon = 1e-12);
    }

    #[test]
    fn step_clamps_speed_and_ignores_bad_input() {
        let l = UavLimits {
            speed_min_m_s: 10.0,
            speed_max_m_s: 20.0,
            turn_rate_max_rad_s: 1.0,
            min_turn_radius_m: None,
        };
        let mut s = UavState::new(DVec2::ZERO, FRAC_PI_2, 15.0);
        s.step(&cmd(FRAC_PI_2, 50.0), &l, DVec2::ZERO, 1.0);
        assert_eq!(s.speed_m_s, 20.0);
        assert_abs_diff_eq!(s.pos.y, 20.0, epsilon = 1e-12);
        let before = s;
        for dt in [0.0, -1.0, f64::NAN, f64::INFINITY] {
            s.step(&cmd(0.0, 10.0), &l, DVec2::ZERO, dt);
            assert_eq!(s, before);
        }
        s.step(&cmd(f64::NAN, 20.0), &l, DVec2::splat(f64::NAN), 1.0);
        assert_abs_diff_eq!(s.heading_rad, FRAC_PI_2, epsilon = 1e-12);
        assert_abs_diff_eq!(s.pos.y, 40.0, epsilon = 1e-12);
        assert!(s.pos.is_finite());
    }
}
