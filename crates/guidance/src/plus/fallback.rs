//! The fallbacks of [`crate::TangentLyapunovPlus`] when no orbit keeps the target in view: station
//! keeping upwind (eq. P10) and minimum drift (eq. P11).

use glam::DVec2;
use standoff_geometry::{angle_of, wrap_angle};

use crate::plus::air::air_for_rel_vel;
use crate::plus::orbit::speed_band;
use crate::{GuidanceCommand, GuidanceInput, GuidanceMode};

/// Station-keeping time constant, in samples: the station error shrinks by
/// `1 - 1 / STATION_SAMPLES` per sample while the airspeed band allows.
const STATION_SAMPLES: f64 = 2.0;

/// Sample period to plan with: `dt_s` if positive and finite, else 1 s.
fn plan_dt(dt_s: f64) -> f64 {
    if dt_s.is_finite() && dt_s > 0.0 {
        dt_s
    } else {
        1.0
    }
}

/// The command for air velocity `air_vel`, keeping the current heading if it is zero.
fn command_for(
    air_vel: DVec2,
    input: &GuidanceInput,
    feasible: bool,
    mode: GuidanceMode,
) -> GuidanceCommand {
    let heading_rad = if air_vel.is_finite() && air_vel != DVec2::ZERO {
        angle_of(air_vel)
    } else if input.uav.heading_rad.is_finite() {
        wrap_angle(input.uav.heading_rad)
    } else {
        0.0
    };
    GuidanceCommand {
        heading_rad,
        speed_m_s: input.limits.clamp_speed(air_vel.length()),
        feasible,
        mode,
    }
}

/// Station keeping upwind (eq. P10): the station is `p* = -R d_hat` (on the standoff
/// circle, straight upwind of the target in the target frame, `d = wind - target_vel`);
/// the desired relative velocity is `(p* - p) / (2 dt)` and the air velocity the one of
/// [`air_for_rel_vel`] for it. At the station this is `a = -d`: heading into the drift
/// with airspeed `|d|`, which the band allows when `v_min <= |d| <= v_max`.
///
/// `feasible` is false when the course to the station cannot be held. Edges: zero drift
/// puts the station east of the target; a bad `dt_s` plans with 1 s; non-finite input
/// gives a finite command (current heading).
pub fn station_keeping(input: &GuidanceInput, radius_m: f64) -> GuidanceCommand {
    let d = finite_or_zero(input.wind_vel - input.target_vel);
    let p = finite_or_zero(input.rel_pos);
    let radius = if radius_m.is_finite() && radius_m > 0.0 {
        radius_m
    } else {
        0.0
    };
    let station = -radius * d.try_normalize().unwrap_or(-DVec2::X);
    let v_des = (station - p) / (STATION_SAMPLES * plan_dt(input.dt_s));
    let (lo, hi) = speed_band(&input.limits);
    let sol = air_for_rel_vel(v_des, d, lo, hi);
    command_for(
        sol.air_vel,
        input,
        sol.course_held,
        GuidanceMode::StationKeeping,
    )
}

/// Minimum drift (eq. P11), for drift faster than the maximum airspeed: the air velocity
/// `a` with `|a| <= v_max` that minimises the range one sample ahead,
/// `|p + dt (a + d)|`, i.e. `a = -v_max (p + dt d) / |p + dt d|` (or the exact
/// `-(p + dt d) / dt` when that is slower). Downwind of the target it heads straight into
/// the drift at `v_max`, so the range grows at the physical minimum `|d| - v_max`.
///
/// `feasible` is false (the field direction cannot be held). Edges: as
/// [`station_keeping`]; when `p + dt d = 0` the UAV heads into the drift.
pub fn minimum_drift(input: &GuidanceInput) -> GuidanceCommand {
    let d = finite_or_zero(input.wind_vel - input.target_vel);
    let p = finite_or_zero(input.rel_pos);
    let dt = plan_dt(input.dt_s);
    let (lo, hi) = speed_band(&input.limits);
    let ahead = p + dt * d;
    let len = ahead.length();
    let air = if !len.is_finite() {
        // Overflowing look-ahead: its direction, pre-scaled, at full speed.
        let m = ahead.x.abs().max(ahead.y.abs());
        let dir = if m.is_finite() && m > 0.0 {
            (ahead / m).normalize_or_zero()
        } else {
            d.try_normalize().unwrap_or(DVec2::X)
        };
        -hi * dir
    } else if len > hi * dt {
        -hi * ahead / len
    } else if len > 0.0 {
        let a = -ahead / dt;
        a * (a.length().clamp(lo, hi) / a.length())
    } else {
        -hi * d.try_normalize().unwrap_or(DVec2::X)
    };
    command_for(air, input, false, GuidanceMode::MinimumDrift)
}

fn finite_or_zero(v: DVec2) -> DVec2 {
    if v.is_finite() { v } else { DVec2::ZERO }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{UavLimits, UavState};
    use approx::assert_abs_diff_eq;
    use standoff_geometry::heading_vec;

    fn input(rel_pos: DVec2, wind_vel: DVec2) -> GuidanceInput {
        crate::plus::tests::input(rel_pos, DVec2::ZERO, wind_vel)
    }

    #[test]
    fn station_error_halves_each_sample_when_the_band_allows() {
        let wind = DVec2::new(0.0, 13.0);
        let station = DVec2::new(0.0, -30.0);
        let p = station + DVec2::new(4.0, -2.0);
        let cmd = station_keeping(&input(p, wind), 30.0);
        assert!(cmd.feasible);
        let next = p + cmd.speed_m_s * heading_vec(cmd.heading_rad) + wind;
        assert_abs_diff_eq!(
            (next - station).length(),
            0.5 * (p - station).length(),
            epsilon = 1e-9
        );
    }

    #[test]
    fn minimum_drift_heads_into_the_drift_downwind() {
        let wind = DVec2::new(22.0, 0.0);
        let cmd = minimum_drift(&input(DVec2::new(200.0, 0.0), wind));
        assert!(!cmd.feasible);
        assert_eq!(cmd.speed_m_s, 20.0);
        assert_abs_diff_eq!(
            wrap_angle(cmd.heading_rad - std::f64::consts::PI),
            0.0,
            epsilon = 1e-12
        );
        // At the target the UAV heads into the drift too.
        let at = minimum_drift(&input(DVec2::new(-22.0, 0.0), wind));
        assert_abs_diff_eq!(
            wrap_angle(at.heading_rad - std::f64::consts::PI),
            0.0,
            epsilon = 1e-12
        );
    }

    #[test]
    fn fallbacks_are_finite_for_bad_input() {
        let mut bad = input(DVec2::NAN, DVec2::splat(f64::INFINITY));
        bad.dt_s = f64::NAN;
        for cmd in [station_keeping(&bad, f64::NAN), minimum_drift(&bad)] {
            assert!(cmd.heading_rad.is_finite() && cmd.speed_m_s.is_finite());
        }
    }

    #[test]
    fn station_keeping_holds_on_station() {
        let limits = UavLimits {
            speed_min_m_s: 10.0,
            speed_max_m_s: 20.0,
            turn_rate_max_rad_s: 0.5,
            min_turn_radius_m: None,
        };
        // On station 30 m west of a target in a 13 m/s east wind: hold it.
        let input = GuidanceInput {
            rel_pos: DVec2::new(-30.0, 0.0),
            target_vel: DVec2::ZERO,
            wind_vel: DVec2::new(13.0, 0.0),
            uav: UavState::new(DVec2::ZERO, 3.1, 13.0),
            limits,
            dt_s: 1.0,
        };
        let cmd = station_keeping(&input, 30.0);
        assert!(
            (cmd.speed_m_s - 13.0).abs() < 1e-12
                && (cmd.heading_rad.abs() - std::f64::consts::PI).abs() < 1e-12
        );
    }
}
