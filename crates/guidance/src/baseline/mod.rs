//! The loiter laws autopilots fly today, as baselines: PX4's NPFG ([`Npfg`](npfg::Npfg)) and
//! ArduPilot's L1 ([`L1`](l1::L1)), both about the target's current position.
//!
//! Neither is in the T+LVFG paper. Both are lateral-acceleration laws; here the
//! acceleration `a` (m/s^2, positive to the left, i.e. counter-clockwise) becomes the turn
//! rate `a / V` (V the current airspeed) clamped to the UAV's turn limit
//! ([`crate::UavLimits::turn_rate_limit_rad_s`]), and the heading command is the current
//! heading advanced by that rate over one sample ([`accel_command`]), so that
//! [`crate::UavState::step`] flies exactly that turn rate.
//!
//! Both fly the circle as autopilots' *follow target* / orbit modes do: the circle centre
//! is the target position of the sample (`rel_pos`), and the laws take no target
//! velocity (they ignore [`GuidanceInput::target_vel`]). Their ground velocity is
//! `V (cos theta, sin theta) + wind_vel`, the air velocity plus the wind the law is
//! given. Parameters and sources: `docs/baselines.md`.

pub mod l1;
pub mod npfg;

use glam::DVec2;
use standoff_geometry::wrap_angle;

use crate::wind::unit_or_zero;
use crate::{GuidanceCommand, GuidanceInput, GuidanceMode};

/// Largest heading change commanded in one sample (rad): just under pi, so that the
/// shorter-way turn of [`crate::UavState::step`] is the commanded one.
const MAX_TURN_PER_SAMPLE_RAD: f64 = 3.0;

/// The command that flies lateral acceleration `accel_m_s2` (positive to the left) for
/// one sample at airspeed `speed_m_s`: heading `theta + clamp(a / V, -w_lim, w_lim) dt`
/// (`w_lim` the turn limit at the commanded speed, the heading change capped at 3 rad per
/// sample), speed clamped to the band.
///
/// Edges: a zero or non-finite speed, acceleration or `dt_s` gives no turn (the current
/// heading, or 0 if it is not finite). Always finite.
pub fn accel_command(
    accel_m_s2: f64,
    speed_m_s: f64,
    feasible: bool,
    input: &GuidanceInput,
) -> GuidanceCommand {
    let limits = &input.limits;
    let speed = limits.clamp_speed(speed_m_s);
    let heading = if input.uav.heading_rad.is_finite() {
        input.uav.heading_rad
    } else {
        0.0
    };
    let airspeed = input.uav.speed_m_s;
    let w_lim = limits.turn_rate_limit_rad_s(speed);
    let rate = if airspeed.is_finite() && airspeed > 0.0 && accel_m_s2.is_finite() {
        (accel_m_s2 / airspeed).clamp(-w_lim, w_lim)
    } else {
        0.0
    };
    let turn = rate * input.dt_s;
    let turn = if turn.is_finite() {
        turn.clamp(-MAX_TURN_PER_SAMPLE_RAD, MAX_TURN_PER_SAMPLE_RAD)
    } else {
        0.0
    };
    GuidanceCommand {
        heading_rad: wrap_angle(heading + turn),
        speed_m_s: speed,
        feasible,
        mode: GuidanceMode::Nominal,
    }
}

/// Ground velocity the baselines see: air velocity plus the given wind (non-finite parts
/// count as zero).
pub(crate) fn ground_vel(input: &GuidanceInput) -> DVec2 {
    let air = input.uav.air_vel();
    let air = if air.is_finite() { air } else { DVec2::ZERO };
    let wind = if input.wind_vel.is_finite() {
        input.wind_vel
    } else {
        DVec2::ZERO
    };
    air + wind
}

/// Unit vector from the circle centre to the UAV, with the autopilots' fallbacks near
/// the centre (closer than 0.1 m): the ground velocity direction, else the heading.
pub(crate) fn radial_unit(rel_pos: DVec2, ground_vel: DVec2, heading_rad: f64) -> DVec2 {
    let (u, g) = (unit_or_zero(rel_pos), unit_or_zero(ground_vel));
    if u != DVec2::ZERO && rel_pos.length() > 0.1 {
        u
    } else if g != DVec2::ZERO && ground_vel.length() > 0.1 {
        g
    } else {
        standoff_geometry::heading_vec(heading_rad)
    }
}

/// A radius for the laws: NaN, negative or zero count as `min_m`.
pub(crate) fn radius_or(radius_m: f64, min_m: f64) -> f64 {
    if radius_m.is_finite() && radius_m > min_m {
        radius_m
    } else if radius_m == f64::INFINITY {
        f64::MAX
    } else {
        min_m
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{UavLimits, UavState};

    #[test]
    fn accel_command_turn_rate() {
        let limits = UavLimits::constant_speed(15.0, 1.0);
        let uav = UavState::new(DVec2::ZERO, 0.0, 15.0);
        let input = GuidanceInput {
            rel_pos: DVec2::X,
            target_vel: DVec2::ZERO,
            wind_vel: DVec2::ZERO,
            uav,
            limits,
            dt_s: 0.1,
        };
        let cmd = accel_command(3.0, 15.0, true, &input); // 3 / 15 = 0.2 rad/s to the left
        assert!((cmd.heading_rad - 0.02).abs() < 1e-15);
        let cmd = accel_command(-100.0, 15.0, true, &input); // clamped to the 1 rad/s limit
        assert!((cmd.heading_rad + 0.1).abs() < 1e-15);
    }
}
