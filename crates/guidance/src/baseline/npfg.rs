//! `npfg`: PX4's Nonlinear Path Following Guidance on a loiter circle about the target
//! (Stastny and Siegwart, IROS 2019; Stastny's thesis, paper III; PX4 `src/lib/npfg`).
//!
//! The law and its port are documented on [`Npfg`].

use glam::DVec2;
use standoff_geometry::heading_vec;

use super::{accel_command, ground_vel, radial_unit, radius_or};
use crate::math::sqrt;
use crate::{GuidanceCommand, GuidanceInput, GuidanceLaw, OrbitDirection};

use core::f64::consts::{FRAC_PI_2, PI};

/// PX4 `NPFG_EPSILON`.
const EPSILON: f64 = 1e-6;
/// PX4 `MIN_RADIUS` (m): smallest effective radius.
const MIN_RADIUS_M: f64 = 0.5;
/// PX4 `NTE_FRACTION`: the share of the track-error bound where the track-keeping ground
/// speed is demanded in full.
const NTE_FRACTION: f64 = 0.5;
/// PX4 `AIRSPEED_BUFFER` (m/s): width of the feasibility transition.
const AIRSPEED_BUFFER_M_S: f64 = 1.5;

/// NPFG's parameters; [`Default`] is PX4's defaults (`fw_pos_control` parameters).
#[derive(Debug, Clone, Copy, PartialEq)]
#[non_exhaustive]
pub struct NpfgParams {
    /// `NPFG_PERIOD` (s), default 10: nominal period of the closed loop.
    pub period_s: f64,
    /// `NPFG_DAMPING`, default 0.7: damping ratio (clamped to (0, 1]).
    pub damping: f64,
    /// `NPFG_LB_PERIOD`, default on: lower-bound the period for stability.
    pub period_lower_bound: bool,
    /// `NPFG_UB_PERIOD`, default on: upper-bound it for track keeping (only with the
    /// lower bound).
    pub period_upper_bound: bool,
    /// `NPFG_TRACK_KEEP`, default on: raise the airspeed to return to the track when the
    /// bearing is infeasible.
    pub track_keeping: bool,
    /// `NPFG_EN_MIN_GSP`, default on: raise the airspeed to keep a minimum forward ground
    /// speed.
    pub min_ground_speed: bool,
    /// `NPFG_WIND_REG`, default on: wind excess regulation (off: always the nominal
    /// airspeed).
    pub wind_excess_regulation: bool,
    /// `NPFG_GSP_MAX_TK` (m/s), default 5: largest track-keeping ground speed demand.
    pub track_keeping_ground_speed_max_m_s: f64,
    /// `FW_GND_SPD_MIN` (m/s), default 5: minimum forward ground speed.
    pub min_ground_speed_m_s: f64,
    /// `NPFG_ROLL_TC` (s), default 0.5: roll time constant of the autopilot (0 turns the
    /// period bounds off).
    pub roll_time_const_s: f64,
    /// `NPFG_PERIOD_SF`, default 1.5: safety factor on the lower period bound (>= 1).
    pub period_safety_factor: f64,
}

impl Default for NpfgParams {
    fn default() -> Self {
        Self {
            period_s: 10.0,
            damping: 0.7,
            period_lower_bound: true,
            period_upper_bound: true,
            track_keeping: true,
            min_ground_speed: true,
            wind_excess_regulation: true,
            track_keeping_ground_speed_max_m_s: 5.0,
            min_ground_speed_m_s: 5.0,
            roll_time_const_s: 0.5,
            period_safety_factor: 1.5,
        }
    }
}

/// What NPFG computed at one sample (for tests and logs).
#[derive(Debug, Clone, Copy, PartialEq)]
#[non_exhaustive]
pub struct NpfgOutput {
    /// Lateral acceleration (m/s^2, positive to the left).
    pub lateral_accel_m_s2: f64,
    /// Air velocity reference (m/s, world frame).
    pub air_vel_ref: DVec2,
    /// Bearing unit vector (the desired ground-velocity direction).
    pub bearing: DVec2,
    /// Continuous bearing feasibility in [0, 1] (IROS 2019 eq. 10).
    pub bearing_feasibility: f64,
    /// Adapted period (s).
    pub period_s: f64,
    /// Track proximity `sin^2 l` in [0, 1].
    pub track_proximity: f64,
}

/// PX4's NPFG flying a loiter circle of radius `R` about the target's current position.
///
/// ```
/// use glam::DVec2;
/// use standoff_guidance::{Npfg, GuidanceInput, GuidanceLaw, OrbitDirection, UavLimits, UavState};
/// let law = Npfg::new(60.0, OrbitDirection::Ccw, 15.0);
/// let limits = UavLimits { speed_min_m_s: 10.0, speed_max_m_s: 20.0,
///     turn_rate_max_rad_s: 0.5, min_turn_radius_m: None };
/// let mut uav = UavState::new(DVec2::new(300.0, 0.0), 1.0, 15.0);
/// for _ in 0..3000 {
///     let input = GuidanceInput { rel_pos: uav.pos, target_vel: DVec2::ZERO,
///         wind_vel: DVec2::ZERO, uav, limits, dt_s: 0.1 };
///     let cmd = law.command(&input);
///     uav.step(&cmd, &limits, DVec2::ZERO, 0.1);
/// }
/// assert!((uav.pos.length() - 60.0).abs() < 1.0);
/// ```
///
/// # The law (loiter, one sample)
/// With `sigma = +1` counter-clockwise, `p` the UAV position minus the circle centre
/// (the target's current position), `d = |p|`, `e_r = p / d`, the path tangent
/// `t = sigma e_r^perp`, the signed track error `e = sigma (d - R)` (positive to the
/// right of the path), ground velocity `v_g = a + w` (air velocity plus the given wind):
///
/// - **Period adaptation** (PX4 `adaptPeriod`, with `NPFG_LB_PERIOD`, `NPFG_UB_PERIOD`):
///   the lower bound `pi tau / zeta` (straight, calm), or `4 pi tau zeta` blended in with
///   the on-track bearing feasibility on a curved path in wind, times the safety factor,
///   ramped in with the track proximity; the upper bound `4 pi zeta / (w_air F_w
///   feas_track)` (`w_air = V / R`, wind factor `F_w = 2 (1 - sqrt(1 - min(1, |w| / V)))`)
///   ramped in with the track proximity. Gain `k = 4 pi zeta / T`, time constant
///   `T zeta`.
/// - **Bearing** (IROS 2019 eq. 5-7): the track-error bound `e_b = |v_g| T zeta`
///   (`0.5 T zeta (|v_g|^2 + 1)` below 1 m/s), the normalised error
///   `n = clamp(|e| / e_b, 0, 1)`, the look-ahead angle `l = (pi / 2) (n - 1)^2`, the
///   track proximity `sin^2 l` and the bearing `b = cos l e_hat + sin l t`, `e_hat` the
///   unit vector toward the path.
/// - **Bearing feasibility** (IROS 2019 eq. 10): `sin^2((pi / 2) clamp((V - |w x b|) /
///   1.5, 0, 1))`, with `|w|` for `|w x b|` when the wind has a component against `b`.
/// - **Air velocity reference** (IROS 2019 section IV, PX4 `refAirVelocity`): the wind
///   triangle solved along `b` at the nominal airspeed; raised toward the maximum to keep
///   the minimum forward ground speed (`FW_GND_SPD_MIN`) or, when the bearing is
///   infeasible, the track-keeping ground speed (`NPFG_GSP_MAX_TK`, scaled by the
///   infeasibility and the track error); in excess wind the air velocity perpendicular to
///   `b` at the smallest airspeed that holds it, or into the wind at the maximum airspeed
///   (the run-away mitigation of IROS 2019 eq. 13).
/// - **Lateral acceleration**: `k (a x a_ref) / |a_ref|` (or `k V` toward the reference
///   beyond 90 degrees of heading error) plus the curvature feed-forward
///   `V (1 + (w . t) / sqrt(V^2 - (w x t)^2)) (sigma / d) max(v_g . t, 0)` scaled by the
///   combined feasibility and the track proximity.
///
/// The acceleration `a` becomes the turn rate `a / V` (`V` the current airspeed), clamped
/// to the turn limit, and the heading command is the current heading advanced by that rate
/// over one sample, so that [`crate::UavState::step`] flies exactly that turn; the airspeed command
/// is `|a_ref|` clamped to the UAV's band. The period adaptation follows PX4's current
/// `DirectionalGuidance` (stateless: the track-error bound uses this sample's adapted
/// period); the airspeed reference and lateral acceleration follow PX4's `npfg.cpp`
/// (v1.13-v1.15), whose split into `DirectionalGuidance`, `CourseToAirspeedRefMapper` and
/// `AirspeedDirectionController` keeps the same equations. Not ported: waypoint and line
/// logic, the roll-setpoint slew rate and roll limit (the UAV's turn limit plays that
/// part). Every parameter, with its PX4 name and default: [`NpfgParams`] and
/// `docs/baselines.md`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Npfg {
    radius_m: f64,
    direction: OrbitDirection,
    airspeed_nom_m_s: f64,
    params: NpfgParams,
}

impl Npfg {
    /// NPFG on the circle of `radius_m` (at least 0.5 m, PX4's `MIN_RADIUS`; NaN counts
    /// as that) in `direction`, nominal airspeed `airspeed_nom_m_s` (`FW_AIRSPD_TRIM`),
    /// PX4's default parameters. The maximum airspeed is the UAV's `speed_max_m_s`.
    pub fn new(radius_m: f64, direction: OrbitDirection, airspeed_nom_m_s: f64) -> Self {
        Self {
            radius_m: radius_or(radius_m, MIN_RADIUS_M),
            direction,
            airspeed_nom_m_s: if airspeed_nom_m_s.is_finite() {
                airspeed_nom_m_s.max(0.1)
            } else {
                0.1
            },
            params: NpfgParams::default(),
        }
    }

    /// The same law with other parameters.
    pub fn with_params(self, params: NpfgParams) -> Self {
        Self { params, ..self }
    }

    /// The parameters.
    pub fn params(&self) -> &NpfgParams {
        &self.params
    }

    /// One evaluation of the law (what [`GuidanceLaw::command`] flies).
    pub fn evaluate(&self, input: &GuidanceInput) -> NpfgOutput {
        let p = &self.params;
        let sigma = self.direction.sign();
        let damping = if p.damping.is_finite() {
            p.damping.clamp(EPSILON, 1.0)
        } else {
            0.7
        };
        let airspeed_max = input.limits.clamp_speed(f64::INFINITY).max(0.1);
        let airspeed_nom = input.limits.clamp_speed(self.airspeed_nom_m_s).max(0.1);
        let wind = finite_or_zero(input.wind_vel);
        let v_g = ground_vel(input);
        let air_vel = v_g - wind;
        let airspeed = air_vel.length();
        let wind_speed = wind.length();
        let ground_speed = v_g.length();
        let rel = finite_or_zero(input.rel_pos);
        let dist = rel.length();
        let e_r = radial_unit(rel, v_g, input.uav.heading_rad);
        let tangent = sigma * e_r.perp();
        let track_error = (dist - self.radius_m).abs();
        // Positive to the right of the path (PX4's sign), here sigma (d - R).
        let signed_error = sigma * (dist - self.radius_m);
        let wind_cross_t = wind.perp_dot(tangent);
        let wind_dot_t = wind.dot(tangent);
        let feas_on_track = bearing_feasibility(wind_cross_t, wind_dot_t, airspeed, wind_speed);
        let period = self.adapt_period(
            ground_speed,
            airspeed,
            wind_speed,
            track_error,
            feas_on_track,
            damping,
        );
        let p_gain = 4.0 * PI * damping / period;
        let error_bound = track_error_bound(ground_speed, period * damping);
        let nte = (track_error / error_bound).clamp(0.0, 1.0);
        let look_ahead = look_ahead_angle(nte);
        let (sin_l, cos_l) = {
            let v = heading_vec(look_ahead);
            (v.y, v.x)
        };
        let track_proximity = sin_l * sin_l;
        let n_right = sigma * e_r;
        let toward_path = if signed_error < 0.0 {
            n_right
        } else {
            -n_right
        };
        let bearing = cos_l * toward_path + sin_l * tangent;
        let wind_cross_b = wind.perp_dot(bearing);
        let wind_dot_b = wind.dot(bearing);
        let feas = bearing_feasibility(wind_cross_b, wind_dot_b, airspeed, wind_speed);
        let feas_combined = feas * feas_on_track;
        let min_gsp = self.min_ground_speed(nte, feas_combined);
        let air_vel_ref = self.ref_air_velocity(
            wind,
            bearing,
            wind_cross_b,
            wind_dot_b,
            wind_speed,
            min_gsp,
            airspeed_nom,
            airspeed_max,
        );
        let airspeed_ref = air_vel_ref.length();
        let accel = lateral_accel(air_vel, air_vel_ref, airspeed, airspeed_ref, p_gain);
        // Curvature feed-forward at the closest point (path-frame curvature sigma / d).
        let path_frame_curvature = sigma / dist.max(MIN_RADIUS_M);
        let tangent_ground_speed = v_g.dot(tangent).max(0.0);
        let speed_ratio =
            1.0 + wind_dot_t / project_airspeed_on_bearing(airspeed, wind_cross_t).max(EPSILON);
        let accel_ff = airspeed * speed_ratio * path_frame_curvature * tangent_ground_speed;
        let total = accel + feas_combined * track_proximity * accel_ff;
        NpfgOutput {
            lateral_accel_m_s2: if total.is_finite() { total } else { 0.0 },
            air_vel_ref,
            bearing,
            bearing_feasibility: feas,
            period_s: period,
            track_proximity,
        }
    }

    /// PX4 `adaptPeriod` (DirectionalGuidance): the period within its stability and
    /// track-keeping bounds.
    fn adapt_period(
        &self,
        ground_speed: f64,
        airspeed: f64,
        wind_speed: f64,
        track_error: f64,
        feas_on_track: f64,
        damping: f64,
    ) -> f64 {
        let p = &self.params;
        let mut period = if p.period_s.is_finite() {
            p.period_s.max(EPSILON)
        } else {
            10.0
        };
        let tau = p.roll_time_const_s;
        if !(p.period_lower_bound && tau > EPSILON) {
            return period;
        }
        let safety = if p.period_safety_factor.is_finite() {
            p.period_safety_factor.max(1.0)
        } else {
            1.5
        };
        let air_turn_rate = airspeed / self.radius_m;
        let wind_factor = wind_factor(airspeed, wind_speed);
        let lb_zero = period_lower_bound(0.0, wind_factor, feas_on_track, tau, damping) * safety;
        let lb_curved =
            period_lower_bound(air_turn_rate, wind_factor, feas_on_track, tau, damping) * safety;
        let bound = track_error_bound(ground_speed, lb_zero * damping);
        let proximity = {
            let s = heading_vec(look_ahead_angle((track_error / bound).clamp(0.0, 1.0))).y;
            s * s
        };
        let lb = lb_curved * proximity + (1.0 - proximity) * lb_zero;
        period = period.max(lb);
        if p.period_upper_bound {
            let ub = period_upper_bound(air_turn_rate, wind_factor, feas_on_track, damping);
            if ub.is_finite() && period > ub {
                period = lb.max(ub) * proximity + (1.0 - proximity) * period;
            }
        }
        period
    }

    /// PX4 `minGroundSpeed`: the minimum forward ground speed demanded (m/s).
    fn min_ground_speed(&self, nte: f64, feas: f64) -> f64 {
        let p = &self.params;
        let track_keeping = if p.track_keeping && p.wind_excess_regulation {
            (1.0 - feas)
                * p.track_keeping_ground_speed_max_m_s.max(0.0)
                * (nte / NTE_FRACTION).clamp(0.0, 1.0)
        } else {
            0.0
        };
        let desired = if p.min_ground_speed && p.wind_excess_regulation {
            p.min_ground_speed_m_s.max(0.0)
        } else {
            0.0
        };
        let v = track_keeping.max(desired);
        if v.is_finite() { v } else { 0.0 }
    }

    /// PX4 `refAirVelocity`: the air velocity reference along the bearing.
    #[allow(clippy::too_many_arguments)]
    fn ref_air_velocity(
        &self,
        wind: DVec2,
        bearing: DVec2,
        wind_cross_b: f64,
        wind_dot_b: f64,
        wind_speed: f64,
        min_ground_speed: f64,
        airspeed_nom: f64,
        airspeed_max: f64,
    ) -> DVec2 {
        let p = &self.params;
        let regulate = p.wind_excess_regulation;
        // The wind triangle along the bearing with the air speed component `along`.
        let triangle = |along: f64| along * bearing - (wind - wind_dot_b * bearing);
        if min_ground_speed > wind_dot_b && (p.min_ground_speed || p.track_keeping) && regulate {
            let airspeed_min = sqrt(
                (min_ground_speed - wind_dot_b) * (min_ground_speed - wind_dot_b)
                    + wind_cross_b * wind_cross_b,
            );
            if airspeed_min > airspeed_max {
                if bearing_is_feasible(wind_cross_b, wind_dot_b, airspeed_max, wind_speed) {
                    triangle(project_airspeed_on_bearing(airspeed_max, wind_cross_b))
                } else {
                    infeasible_air_vel_ref(wind, bearing, wind_speed, airspeed_max)
                }
            } else if airspeed_min > airspeed_nom {
                triangle(project_airspeed_on_bearing(airspeed_min, wind_cross_b))
            } else {
                triangle(project_airspeed_on_bearing(airspeed_nom, wind_cross_b))
            }
        } else if bearing_is_feasible(wind_cross_b, wind_dot_b, airspeed_nom, wind_speed) {
            triangle(project_airspeed_on_bearing(airspeed_nom, wind_cross_b))
        } else if regulate
            && bearing_is_feasible(wind_cross_b, wind_dot_b, airspeed_max, wind_speed)
        {
            if wind_dot_b <= 0.0 {
                // Regulate, not overcome, the excess wind: zero ground velocity.
                wind
            } else {
                // Perpendicular to the bearing: the least airspeed that holds it.
                triangle(0.0)
            }
        } else {
            let v = if regulate { airspeed_max } else { airspeed_nom };
            infeasible_air_vel_ref(wind, bearing, wind_speed, v)
        }
    }
}

impl GuidanceLaw for Npfg {
    /// The bearing (desired ground-velocity direction) at `rel_pos` in calm air, for a
    /// UAV heading along the circle's tangent at the nominal airspeed; zero for
    /// non-finite `rel_pos`.
    fn field(&self, rel_pos: DVec2) -> DVec2 {
        if !rel_pos.is_finite() {
            return DVec2::ZERO;
        }
        let limits = crate::UavLimits::constant_speed(self.airspeed_nom_m_s, f64::INFINITY);
        let e_r = radial_unit(rel_pos, DVec2::ZERO, 0.0);
        let heading = standoff_geometry::angle_of(self.direction.sign() * e_r.perp());
        let input = GuidanceInput {
            rel_pos,
            target_vel: DVec2::ZERO,
            wind_vel: DVec2::ZERO,
            uav: crate::UavState::new(rel_pos, heading, self.airspeed_nom_m_s),
            limits,
            dt_s: 1.0,
        };
        self.evaluate(&input).bearing
    }

    /// The lateral acceleration as a turn rate within the turn limit, the airspeed
    /// reference within the band; `feasible` is false when the bearing cannot be held even
    /// at the maximum airspeed.
    fn command(&self, input: &GuidanceInput) -> GuidanceCommand {
        let out = self.evaluate(input);
        let wind = finite_or_zero(input.wind_vel);
        let feasible = bearing_is_feasible(
            wind.perp_dot(out.bearing),
            wind.dot(out.bearing),
            input.limits.clamp_speed(f64::INFINITY),
            wind.length(),
        );
        let speed = out.air_vel_ref.length();
        accel_command(out.lateral_accel_m_s2, speed, feasible, input)
    }

    fn radius_m(&self) -> f64 {
        self.radius_m
    }
}

fn finite_or_zero(v: DVec2) -> DVec2 {
    if v.is_finite() { v } else { DVec2::ZERO }
}

/// PX4 `windFactor`.
fn wind_factor(airspeed: f64, wind_speed: f64) -> f64 {
    if wind_speed > airspeed || airspeed < EPSILON {
        2.0
    } else {
        2.0 * (1.0 - sqrt(1.0 - (wind_speed / airspeed).min(1.0)))
    }
}

/// PX4 `periodLowerBound`.
fn period_lower_bound(air_turn_rate: f64, wind_factor: f64, feas: f64, tau: f64, zeta: f64) -> f64 {
    let straight = PI * tau / zeta;
    if air_turn_rate * wind_factor < EPSILON || zeta < 0.5 {
        straight
    } else {
        let curved = 4.0 * PI * tau * zeta;
        curved * feas + (1.0 - feas) * straight
    }
}

/// PX4 `periodUpperBound` (infinite when no bound applies).
fn period_upper_bound(air_turn_rate: f64, wind_factor: f64, feas: f64, zeta: f64) -> f64 {
    if air_turn_rate * wind_factor > EPSILON {
        4.0 * PI * zeta / (air_turn_rate * wind_factor * feas)
    } else {
        f64::INFINITY
    }
}

/// PX4 `trackErrorBound` (m).
fn track_error_bound(ground_speed: f64, time_const: f64) -> f64 {
    let b = if ground_speed > 1.0 {
        ground_speed * time_const
    } else {
        0.5 * time_const * (ground_speed * ground_speed + 1.0)
    };
    b.max(EPSILON)
}

/// PX4 `lookAheadAngle`: `(pi / 2) (n - 1)^2`.
fn look_ahead_angle(nte: f64) -> f64 {
    FRAC_PI_2 * (nte - 1.0) * (nte - 1.0)
}

/// PX4 `bearingFeasibility` (IROS 2019 eq. 10), in [0, 1].
pub fn bearing_feasibility(
    wind_cross_b: f64,
    wind_dot_b: f64,
    airspeed: f64,
    wind_speed: f64,
) -> f64 {
    let cross = if wind_dot_b < 0.0 {
        wind_speed
    } else {
        wind_cross_b.abs()
    };
    let s = heading_vec(FRAC_PI_2 * ((airspeed - cross) / AIRSPEED_BUFFER_M_S).clamp(0.0, 1.0)).y;
    let f = s * s;
    if f.is_finite() { f } else { 0.0 }
}

/// PX4 `bearingIsFeasible`: can airspeed `airspeed` make the ground velocity point along
/// the bearing?
fn bearing_is_feasible(wind_cross_b: f64, wind_dot_b: f64, airspeed: f64, wind_speed: f64) -> bool {
    wind_cross_b.abs() < airspeed && (wind_dot_b > 0.0 || wind_speed < airspeed)
}

/// PX4 `projectAirspOnBearing`: `sqrt(max(V^2 - (w x b)^2, 0))`.
fn project_airspeed_on_bearing(airspeed: f64, wind_cross_b: f64) -> f64 {
    sqrt((airspeed * airspeed - wind_cross_b * wind_cross_b).max(0.0))
}

/// PX4 `infeasibleAirVelRef` (IROS 2019 eq. 13): `V (sqrt(|w|^2 - V^2) b - w)` normalised.
fn infeasible_air_vel_ref(wind: DVec2, bearing: DVec2, wind_speed: f64, airspeed: f64) -> DVec2 {
    let v = sqrt((wind_speed * wind_speed - airspeed * airspeed).max(0.0)) * bearing - wind;
    airspeed * v.try_normalize().unwrap_or(bearing)
}

/// PX4 `lateralAccel`: the acceleration (positive left) that turns the air velocity to
/// the reference.
fn lateral_accel(
    air_vel: DVec2,
    air_vel_ref: DVec2,
    airspeed: f64,
    airspeed_ref: f64,
    k: f64,
) -> f64 {
    let dot = air_vel.dot(air_vel_ref);
    let cross = air_vel.perp_dot(air_vel_ref);
    if dot < 0.0 {
        k * if cross < 0.0 { -airspeed } else { airspeed }
    } else {
        k * cross / airspeed_ref.max(EPSILON)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// IROS 2019 eq. 10: feasibility 1 when the cross wind is at least the buffer below the
    /// airspeed, 0 when it reaches the airspeed, and 0 for a wind at least as fast as the
    /// airspeed with a component against the bearing.
    #[test]
    fn npfg_bearing_feasibility_is_the_papers() {
        assert_eq!(bearing_feasibility(5.0, 1.0, 15.0, 8.0), 1.0);
        assert_eq!(bearing_feasibility(15.0, 1.0, 15.0, 20.0), 0.0);
        assert_eq!(bearing_feasibility(0.0, -16.0, 15.0, 16.0), 0.0);
        let half = bearing_feasibility(14.25, 0.0, 15.0, 14.25);
        assert!((half - 0.5).abs() < 1e-12, "{half}"); // sin^2(pi/4)
    }
}
