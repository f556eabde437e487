//! `l1`: ArduPilot's L1 loiter (`AP_L1_Control::update_loiter`; Park, Deyst and How, "A
//! new nonlinear guidance logic for trajectory tracking", AIAA GNC 2004) about the
//! target's current position.
//!
//! The law and its port are documented on [`L1`].

use core::f64::consts::{FRAC_PI_2, PI, TAU};
use core::sync::atomic::{AtomicU32, Ordering};

use glam::DVec2;
use standoff_geometry::{angle_of, heading_vec, wrap_angle};

use super::{accel_command, ground_vel, radial_unit, radius_or};
use crate::{GuidanceCommand, GuidanceInput, GuidanceLaw, OrbitDirection};

/// L1's parameters; [`Default`] is ArduPilot's defaults (ArduPlane `NAVL1_*`).
#[derive(Debug, Clone, Copy, PartialEq)]
#[non_exhaustive]
pub struct L1Params {
    /// `NAVL1_PERIOD` (s), default 17: period of the closed loop.
    pub period_s: f64,
    /// `NAVL1_DAMPING`, default 0.75: damping ratio.
    pub damping: f64,
}

impl Default for L1Params {
    fn default() -> Self {
        Self {
            period_s: 17.0,
            damping: 0.75,
        }
    }
}

/// ArduPilot's L1 loiter about the target's current position.
///
/// Holds one value of state, the previous `eta` (ArduPilot's `_last_Nu`, for
/// `_prevent_indecision`), in an atomic so that [`GuidanceLaw::command`] takes `&self`;
/// a fresh law (or [`L1::reset`]) starts from 0. Cloning copies it.
///
/// ```
/// use glam::DVec2;
/// use standoff_guidance::{L1, GuidanceInput, GuidanceLaw, OrbitDirection, UavLimits, UavState};
/// let law = L1::new(80.0, OrbitDirection::Cw);
/// let limits = UavLimits::constant_speed(15.0, 0.5);
/// let mut uav = UavState::new(DVec2::new(400.0, 0.0), 2.0, 15.0);
/// for _ in 0..4000 {
///     let input = GuidanceInput { rel_pos: uav.pos, target_vel: DVec2::ZERO,
///         wind_vel: DVec2::ZERO, uav, limits, dt_s: 0.1 };
///     let cmd = law.command(&input);
///     uav.step(&cmd, &limits, DVec2::ZERO, 0.1);
/// }
/// assert!((uav.pos.length() - 80.0).abs() < 3.0);
/// ```
///
/// # The law (one sample)
/// With `sigma = +1` counter-clockwise, `p` the UAV position minus the circle centre,
/// `u = p / |p|` (the ground velocity direction, else the heading, within 0.1 m of the
/// centre), ground velocity `v_g` and ground speed `|v_g| >= 1`:
///
/// - gains of the circle's PD loop `w = 2 pi / T`, `K_x = w^2`, `K_v = 2 zeta w`; L1 gain
///   `K_L1 = 4 zeta^2` and distance `L1 = zeta T |v_g| / pi` (Park et al. eq. 1 with the
///   period and damping of their linearisation, section 2.2);
/// - **capture** (Park et al. eq. 1, `a = 2 V^2 sin(eta) / L1` generalised by `K_L1`):
///   `eta = atan2(u x v_g, -(v_g . u))` clamped to +-pi/2, `a_cap = K_L1 |v_g|^2 sin(eta) / L1`
///   (ArduPilot's `_prevent_indecision` keeps the previous sign of `eta` when it flips
///   beyond 0.9 pi while the UAV heads more than 120 degrees away from the centre);
/// - **circle**: radial error `x = |p| - R` and rate `x_dot = v_g . u`, PD term
///   `K_x x + K_v x_dot` (not below 0 while flying the wrong way round and outbound),
///   centripetal term `v_t^2 / max(R / 2, R + x)` with `v_t = sigma (u x v_g)`, so
///   `a_circ = sigma (PD + v_t^2 / max(R / 2, R + x))`;
/// - outside the circle the law flies `a_cap` while `sigma a_cap < sigma a_circ`, else
///   `a_circ` (ArduPilot's seamless switch-over).
///
/// `a` (positive to the left) becomes the turn rate `a / V`, clamped to the turn limit
/// and flown for one sample (as for [`crate::Npfg`]); the
/// airspeed stays the UAV's current one (TECS holds the cruise speed, L1 does not set
/// it). ArduPilot's frame is north-east with clockwise positive; in east-north with
/// counter-clockwise positive the same formulas hold term by term (the reflection flips
/// both the cross products and the direction sign). Not ported: the loiter radius
/// scaling with `EAS2TAS` and `NAVL1_LIM_BANK` (1 and off at the defaults), waypoint and
/// heading modes, the crosstrack integrator `NAVL1_XTRACK_I` (waypoints only). Every
/// parameter with its ArduPilot name and default: [`L1Params`] and `docs/baselines.md`.
#[derive(Debug)]
pub struct L1 {
    radius_m: f64,
    direction: OrbitDirection,
    params: L1Params,
    /// Previous `eta` (rad) as `f32` bits (32-bit atomics exist on every flight target).
    last_eta: AtomicU32,
}

impl Clone for L1 {
    fn clone(&self) -> Self {
        Self {
            radius_m: self.radius_m,
            direction: self.direction,
            params: self.params,
            last_eta: AtomicU32::new(self.last_eta.load(Ordering::Relaxed)),
        }
    }
}

/// What L1 computed at one sample.
#[derive(Debug, Clone, Copy, PartialEq)]
#[non_exhaustive]
pub struct L1Output {
    /// Lateral acceleration (m/s^2, positive to the left).
    pub lateral_accel_m_s2: f64,
    /// True in the circle mode, false in the capture mode.
    pub circling: bool,
    /// The L1 distance (m).
    pub l1_distance_m: f64,
}

impl L1 {
    /// L1 on the circle of `radius_m` (NaN or below 1 m counts as 1 m) in `direction`,
    /// ArduPilot's default parameters.
    pub fn new(radius_m: f64, direction: OrbitDirection) -> Self {
        Self {
            radius_m: radius_or(radius_m, 1.0),
            direction,
            params: L1Params::default(),
            last_eta: AtomicU32::new(0f32.to_bits()),
        }
    }

    /// The same law with other parameters.
    pub fn with_params(self, params: L1Params) -> Self {
        Self { params, ..self }
    }

    /// The parameters.
    pub fn params(&self) -> &L1Params {
        &self.params
    }

    /// Forgets the previous `eta`.
    pub fn reset(&self) {
        self.last_eta.store(0f32.to_bits(), Ordering::Relaxed);
    }

    /// One evaluation of the law (what [`GuidanceLaw::command`] flies); updates the
    /// remembered `eta`.
    pub fn evaluate(&self, input: &GuidanceInput) -> L1Output {
        let sigma = self.direction.sign();
        let period = if self.params.period_s.is_finite() && self.params.period_s > 0.0 {
            self.params.period_s
        } else {
            17.0
        };
        let zeta = if self.params.damping.is_finite() && self.params.damping > 0.0 {
            self.params.damping
        } else {
            0.75
        };
        let omega = TAU / period;
        let k_x = omega * omega;
        let k_v = 2.0 * zeta * omega;
        let k_l1 = 4.0 * zeta * zeta;
        let v_g = ground_vel(input);
        let ground_speed = v_g.length().max(1.0);
        let l1_dist = zeta * period * ground_speed / PI;
        let rel = if input.rel_pos.is_finite() {
            input.rel_pos
        } else {
            DVec2::ZERO
        };
        let u = radial_unit(rel, v_g, input.uav.heading_rad);
        let xtrack_vel_cap = u.perp_dot(v_g);
        let ltrack_vel_cap = -v_g.dot(u);
        let mut eta = angle_of(DVec2::new(ltrack_vel_cap, xtrack_vel_cap));
        // ArduPilot `_prevent_indecision`.
        let last = f64::from(f32::from_bits(self.last_eta.load(Ordering::Relaxed)));
        let limit = 0.9 * PI;
        let heading_off = wrap_angle(angle_of(-u) - input.uav.heading_rad).abs();
        if eta.abs() > limit
            && last.abs() > limit
            && heading_off > 120f64.to_radians()
            && eta * last < 0.0
        {
            eta = last;
        }
        self.last_eta
            .store((eta as f32).to_bits(), Ordering::Relaxed);
        let eta = eta.clamp(-FRAC_PI_2, FRAC_PI_2);
        let a_cap = k_l1 * ground_speed * ground_speed / l1_dist * heading_vec(eta).y;
        let x = rel.length() - self.radius_m;
        let x_dot = -ltrack_vel_cap;
        let mut pd = x * k_x + x_dot * k_v;
        let v_t = xtrack_vel_cap * sigma;
        if ltrack_vel_cap < 0.0 && v_t < 0.0 {
            pd = pd.max(0.0);
        }
        let centripetal = v_t * v_t / (0.5 * self.radius_m).max(self.radius_m + x);
        let a_circ = sigma * (pd + centripetal);
        let (accel, circling) = if x > 0.0 && sigma * a_cap < sigma * a_circ {
            (a_cap, false)
        } else {
            (a_circ, true)
        };
        L1Output {
            lateral_accel_m_s2: if accel.is_finite() { accel } else { 0.0 },
            circling,
            l1_distance_m: l1_dist,
        }
    }
}

impl GuidanceLaw for L1 {
    /// L1 commands an acceleration, not a field: this is the unit tangent of the circle
    /// through `rel_pos` in the orbit direction (where the law settles), zero at the
    /// centre and for non-finite `rel_pos`.
    fn field(&self, rel_pos: DVec2) -> DVec2 {
        self.direction.sign() * crate::wind::unit_or_zero(rel_pos).perp()
    }

    /// The lateral acceleration as a turn rate within the turn limit at the current
    /// airspeed; always `feasible`.
    fn command(&self, input: &GuidanceInput) -> GuidanceCommand {
        let out = self.evaluate(input);
        accel_command(out.lateral_accel_m_s2, input.uav.speed_m_s, true, input)
    }

    fn radius_m(&self) -> f64 {
        self.radius_m
    }
}
