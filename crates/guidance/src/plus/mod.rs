//! `tlvfg-plus` (not in the paper): T+LVFG with speed control, turn-limit feasibility,
//! a receding-horizon plan for orbits the turn limit cannot hold, and fallbacks.
//!
//! The law and its equations are documented on [`TangentLyapunovPlus`].

pub mod air;
pub mod fallback;
pub mod horizon;
pub mod orbit;
mod phase_table;

use glam::DVec2;

use crate::{
    GuidanceCommand, GuidanceInput, GuidanceLaw, GuidanceMode, OrbitDirection, TangentAim,
    TangentLyapunov, UavState,
};

pub use fallback::{minimum_drift, station_keeping};
pub use orbit::{OrbitPlan, forward_orbit_radius_bound_m, plan_orbit};

/// The paper's tangent-plus-Lyapunov law extended for fast targets and strong wind
/// (`tlvfg-plus`, not in the paper): an airspeed schedule, a check that the turn limit can
/// hold the orbit, a receding-horizon plan (or the smallest feasible circle) when it
/// cannot, station keeping upwind and minimum drift when the drift is too strong, and the
/// curvature feed-forward of the sampled loop. Each command reports what it does
/// ([`GuidanceMode`]).
///
/// The equations are this crate's own, numbered P1-P16; they follow the example.
///
/// ```
/// use glam::DVec2;
/// use standoff_guidance::*;
/// let law = TangentLyapunovPlus::new(30.0, OrbitDirection::Ccw);
/// let limits = UavLimits { speed_min_m_s: 10.0, speed_max_m_s: 20.0,
///     turn_rate_max_rad_s: 30f64.to_radians(), min_turn_radius_m: None };
/// let mut uav = UavState::new(DVec2::new(200.0, 0.0), 0.0, 14.0);
/// let wind = DVec2::new(13.0, 0.0); // stationary target at the origin
/// let mut cmd = None;
/// for _ in 0..200 {
///     let input = GuidanceInput { rel_pos: uav.pos, target_vel: DVec2::ZERO,
///         wind_vel: wind, uav, limits, dt_s: 1.0 };
///     let c = law.command(&input);
///     uav.step(&c, &limits, wind, 1.0);
///     cmd = Some(c);
/// }
/// assert_eq!(cmd.unwrap().mode, GuidanceMode::StationKeeping);
/// assert!((uav.pos - DVec2::new(-30.0, 0.0)).length() < 1.0); // upwind, on the circle
/// ```
///
/// [`TangentLyapunovPlus`] keeps the paper's T+LVFG geometry (tangent approach, LVFG inside) and
/// adds what the paper's constant-speed law lacks once the target moves fast or the wind
/// is strong. The equations are this crate's own, numbered (P1)...; `sigma = +1` for a
/// counter-clockwise orbit, `-1` for clockwise; `x` is the 2-D cross product.
///
/// # Equations
/// **(P1) Target frame.** With `p` the UAV position minus the target's and
/// `a = V (cos theta, sin theta)` the air velocity, `p_dot = a + d`, where
/// `d = wind_vel - target_vel` is the *drift* (eq. 9-10).
///
/// **(P2) Relative orbit.** `p = R e_r(phi)`, `p_dot = s t_hat` with `t_hat = sigma e_r^perp`,
/// `phi_dot = sigma s / R` and `dt_hat/dt = -(s / R) e_r`, for a phase-varying relative
/// speed `s(phi) > 0`.
///
/// **(P3) Air velocity on the orbit.** `a = s t_hat - d`, so with `d_t = d . t_hat` and
/// `d_n = d . e_r`: `|a|^2 = (s - d_t)^2 + d_n^2`.
///
/// **(P4) Heading rate.** `theta_dot = (a x a_dot) / |a|^2` with
/// `a_dot = s_dot t_hat - (s^2 / R) e_r` (constant drift).
///
/// **(P5)** Working out the cross products (`t_hat x e_r = -sigma`, `d x t_hat = sigma d_n`):
/// `theta_dot = sigma [ (s^2 / R) (s - d_t) - s_dot d_n ] / ((s - d_t)^2 + d_n^2)`
/// (`heading_rate_rad_s`).
///
/// **(P6) Constant relative speed** (`s_dot = 0`, `s > |d| = D`): `theta_dot` is largest at
/// the downwind point (`t_hat = d / D`, where `|a| = s - D` is smallest and `a` is along
/// `t_hat`): `max |theta_dot| = s^2 / (R (s - D))`. For constant *airspeed* `V` (the
/// paper's laws) it is `(V + D)^2 / (R V)`, e.g. 0.86 rad/s for a 5 m/s target at
/// `V = 14`, `R = 30`: above the 0.52 rad/s (30 deg/s) limit.
///
/// **(P7) Speed schedule.** The law flies the nominal relative speed `s0 = D + v_dw`, where
/// `v_dw` is the airspeed at the downwind point, with airspeed
/// `V(phi) = clamp(|s0 t_hat - d|, v_min, v_max)` and relative speed the forward root
/// `s = d_t + sqrt(V^2 - d_n^2)`. While `|s0 t_hat - d|` stays in the band the relative
/// speed is constant and the airspeed runs from `v_dw` downwind to `v_dw + 2 D` upwind:
/// slow where the drift carries the UAV, fast against it, which is what keeps the
/// downwind heading rate (P6) as low as the band allows. `v_dw` is the slowest airspeed
/// (tried from `v_min` up) that makes the orbit feasible (P8): for a stationary target in
/// calm air that is `v_min`, the paper's desired-state speed for a target slower than the
/// UAV's minimum, and the smallest step length, hence the smallest sampled bias
/// (Prop. 3(i) with `L = v_min dt`).
///
/// **(P8) Feasibility.** The orbit can be flown iff
/// `|theta_dot(phi)| <= w_lim(V(phi))` for all `phi` ([`crate::UavLimits::turn_rate_limit_rad_s`]).
/// For a fixed schedule `theta_dot` scales as `1 / R`, so the ratio
/// `q(R) = max_phi |theta_dot| / w_lim = q_1 / R` and the smallest feasible radius is
/// `q_1` (`orbit_turn_ratio`, evaluated numerically over 240 phases).
///
/// **(P9) Lower bound.** At the downwind point `d_n = 0`, `a = (s - D) t_hat` and a forward
/// orbit needs `s - D >= v_min`; the `s_dot` term vanishes there, so *no* schedule does
/// better than `R >= (D + v_min)^2 / (v_min w_max)` (for `D <= v_min`;
/// `forward_orbit_radius_bound_m`). A 5 m/s target with a 10-20 m/s, 30 deg/s
/// UAV: 42.97 m. The requested 30 m orbit of issue 9's fig13 case cannot be flown.
///
/// **(P10) Station keeping** (`station_keeping`): when no orbit of radius `R`
/// is feasible but `v_min <= D <= v_max`, hold `p* = -R d / D` (upwind, on the circle)
/// with desired relative velocity `(p* - p) / (2 dt)`; on station `a = -d`: heading
/// into the drift at airspeed `D`. The range is `R` and the target stays in view.
/// Just below `v_min` the hold is inexact: reachable relative velocities are at least
/// `v_min - D` fast, so the UAV dances about the station, roughly `(v_min - D) pi / w`
/// per half-turn; the law holds station when that is less than the adapted orbit's
/// excess radius (P8), e.g. a 12 m/s target in 13 m/s wind (`D = 9.6` m/s: about 2.4 m
/// against a 73 m orbit).
///
/// **(P11) Minimum drift** (`minimum_drift`): for `D > v_max` nothing holds
/// the range; `a = -v_max (p + dt d) / |p + dt d|` minimises the next sample's range.
/// Downwind this heads into the drift at `v_max`: range rate `D - v_max`, the minimum.
///
/// **(P12) Air velocity for a relative velocity** (`air_for_rel_vel`): exact when
/// `|v - d|` is in the band, else the course is kept at the nearest band edge (the
/// root of `|s u - d| = V` nearest the wanted speed), else the closest reachable.
///
/// **(P13) Curvature feed-forward and lead.** The sampled UAV turns at the sample and
/// then flies straight for `dt` (eq. 2): the relative path is a polygon
/// `p_{k+1} = p_k + dt (a_k + d)`, with the target's predicted motion over the cycle
/// (constant velocity, the only one [`GuidanceInput`] carries) inside `d`. The heading
/// to hold over `[t, t + dt]` is therefore the chord's, not the orbit tangent's at `t`:
/// near the circle the law aims with [`TangentAim::ChordMidpoint`], whose next vertex
/// lies on `sqrt(R^2 + L^2 / 4)` with each chord tangent to the circle at its midpoint.
/// The chord leads the tangent at `p_k` by the half turn angle `asin(L / 2 rho)`:
/// that is the feed-forward of the orbit's curvature over one step.
///
/// **(P14) Turn-limited orbit** ([`InfeasibleOrbit::TurnLimited`], and the start of P15):
/// instead of the (P8) circle, fly the *requested* circle with the chord-midpoint T+LVFG
/// (P13) at the constant airspeed `v_min`. Where the circle needs more heading rate than
/// the UAV has (the downwind side, P6) the sampled heading step saturates and the path
/// widens outward; TVFG then brings it back. The closed loop settles into a non-circular
/// pattern that every sample can fly (the UAV only ever turns within its limit) and that
/// stays much closer to `R` than the (P9) circle: `v_min` makes the downwind heading rate
/// `(v_min + D)^2 / (R v_min)` the smallest a constant airspeed can (P6), and the slow
/// upwind side, where the UAV spends most of its time, lies on the circle. For issue 9's
/// 5 m/s target (R = 30 m) the RMS about 30 m is 5.3 m (4.46 m/s drift: 3.9 m) against
/// 13.6 m (10.6 m) on the (P9) circle. The pattern is not designed but emerges from the
/// loop: over targets at 2-6 m/s it peaks less than 5 m beyond the (P9) circle (at 6 m/s
/// about 52 m against 48.9 m).
///
/// **(P15) Receding-horizon plan** (the default, [`InfeasibleOrbit::RecedingHorizon`],
/// `horizon`): the metric is the range at the samples, and the sampled model (P13,
/// eq. 2) is known exactly, so the law plans the next `H` samples' heading changes
/// `u_j` and airspeeds `V_j` to minimise
/// `J = sum_{j=1..H} (|p_j| - R)^2 + eps sum_j ((V_j^0 dt (u_j - u_j^0))^2 + (dt (V_j - V_j^0))^2)`
/// subject to `|u_j| <= w_lim(V_j) dt`, `V_j` in the band, with the drift held constant
/// (the constant-velocity lead of P13), and flies the first move. `H` is one full turn at
/// the turn limit, `ceil(2 pi / (w_lim(v_min) dt))` (12 samples at 30 deg/s, `dt = 1 s`),
/// so every plan sees a whole downwind turn. A control step finer than a full turn in
/// `MAX_HORIZON` samples is planned on that coarser grid
/// (`plan_dt_s`, 0.5 s at 30 deg/s; issue 18): at 10-50 Hz the plan still
/// spans a turn and the first planned heading and airspeed are flown, re-planned every
/// control step. The start `(u^0, V^0)` is a law flown over
/// the horizon in the model: (P14) in the turn-limited orbit; in a hold (P10) both the
/// hold and (P14), refined separately, the cheaper plan flown. The second term
/// (`eps = 1e-4`, i.e. 1 m of move change costs as much as 1 cm of range error) only
/// breaks ties toward the start: on an exact hold every point of the circle has `J = 0`,
/// and without it the UAV wanders along the circle with its airspeed jumping every
/// sample. `refine` is a projected Gauss-Newton (Levenberg-Marquardt)
/// iteration on the box of limits that only accepts steps lowering `J`, so the plan is
/// never worse than its start over the horizon. The plan is a local optimum; it is not
/// continuous in the state. Farther than one radius outside the circle the law flies the
/// start's command (TVFG's approach).
/// What it buys, measured: fig13's 5 m/s target 2.77 m RMS about 30 m (4.46 m/s drift:
/// 1.85 m), half of (P14)'s, the target always in view from the orbit on. A scratch
/// search for closed sampled patterns (periodic, 12-29 samples per period, SLSQP from
/// random starts) found none better than 2.70 m for `D = 5 m/s` (1.82 m for 4.46 m/s),
/// so (P15) is within 3% of the best patterns found. Below `v_min` in a hold (drift 6.5-7 m/s) it brings the RMS from 14-22 m
/// (target out of view a fifth of the time) to 4-7 m; at 9.5 m/s from 1.7-2.0 to 0.25 m.
/// Offering the hold start in the turn-limited orbit as well was measured worse (a
/// 5 m/s target due east: 3.15 m against 2.83 m): the plan then flips between two
/// patterns mid-turn.
///
/// **(P16) Never worse than the paper's law** (issue 18; [`TangentLyapunovPlus::with_cruise_speed`]):
/// told the cruise speed `V_c` at which the paper's T+LVFG would fly, the law flies, within
/// one radius outside the circle, its own command (P7-P15) and the paper's T+LVFG at
/// constant airspeeds `V_c` and `BASELINE_SPEEDS` = 9 airspeeds evenly across the band,
/// each over the next `full_turn_steps` samples in the plan's model (P15), and
/// flies T+LVFG's command at the cheapest airspeed when its predicted
/// `J = sum_j (|p_j| - R)^2` is lower than its own (the refined plan's `J` where P15
/// planned, else its own command flown over the horizon) by more than
/// `GUARD_TIE_M2` = 1e-4 m^2; T+LVFG's commands it marks infeasible are not flown. This is a rollout over several
/// base policies (Bertsekas, Tsitsiklis and Wu, "Rollout algorithms for combinatorial
/// optimization", J. Heuristics 3, 1997): the command flown never has a higher predicted
/// cost over the horizon than the paper's law's. Without
/// `V_c`, as without a plan, it is not done. Measured over random configurations
/// (`crates/guidance/tests/it/never_worse.rs`: R 20-80 m, target at rest or 2-12 m/s,
/// wind 0-15 m/s, 15-60 deg/s, `V_c` in the 10-20 m/s band): the RMS about `R` within
/// 2 % or 0.02 m of T+LVFG's and the share in view from the orbit on not lower, in every
/// one of 600 draws (without it 4 of the first 40 were worse, at most 0.81 against
/// 0.31 m). T+LVFG at `V_c` alone, compared in the nominal orbit only, left 8 of 400
/// draws worse by 0.02-0.05 m (the two policies alternating); the grid gives margin.
/// The sim tells the law the UAV's start speed, the speed it gives the paper's laws,
/// except about a particle-filter estimate (a target on roads breaks the plan's
/// constant-velocity model; there it took issue 16's road search over its bar: with
/// misses in calm air the mean estimation RMS went from 5.1 to 10.7-12.6 m, one seed
/// losing the target for a minute).
///
/// # Modes
/// Each command reports its [`GuidanceMode`]: `Nominal` (requested orbit),
/// `TurnLimited { min_circle_radius_m }` (P15, default, or P14) or `RadiusAdapted { radius_m }`
/// (P8: smallest feasible circle) for an infeasible circle below `v_min`, `StationKeeping` (P10),
/// `MinimumDrift` (P11). The mode is chosen from the drift and the limits each sample
/// (`plan`; the position only breaks near-ties below `v_min`, as
/// hysteresis). Within a mode the command is continuous in the state, except for the
/// (P15) plan (a local optimum) and its switch at one radius outside the circle; where
/// the mode changes it can jump (e.g. requested orbit to adapted radius as the drift
/// grows). A (P15) hold reports `StationKeeping` whichever start won. At
/// `D = v_max` station keeping and minimum drift coincide (`a = -d` at `v_max`), and the
/// station lies on the circle the orbit would fly.
///
/// # Not done
/// - The nominal orbit is not refined by (P15): it keeps the chord-midpoint polygon and its
///   Prop. 3(i) sampled bias (0.41 m at `v_min`), which the plan could bring to about
///   zero by putting the vertices on the circle, at the plan's cost on every sample.
/// - A *crab orbit* exists where station keeping is used: for `v_min < D < v_max` the
///   circle can be flown heading into the drift with a small relative speed
///   `s <= min(D - v_min, v_max - D)` (airspeed `|s t_hat - d|` in the band, heading rate
///   about `s^2 / (R D)`). The law holds station instead (simpler, range exactly `R`).
/// - The lead uses the target's velocity only: [`GuidanceInput`] carries no acceleration.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TangentLyapunovPlus {
    radius_m: f64,
    direction: OrbitDirection,
    infeasible: InfeasibleOrbit,
    cruise_speed_m_s: Option<f64>,
}

/// What [`TangentLyapunovPlus`] flies when the requested circle needs more heading rate than the
/// UAV has while the drift is below `v_min`.
///
/// Its equations: P8-P9, P14, P15. `#[non_exhaustive]`: a later version may add choices.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
#[non_exhaustive]
pub enum InfeasibleOrbit {
    /// The turn-limited pattern of [`InfeasibleOrbit::TurnLimited`] refined each sample by
    /// a receding-horizon plan over one full turn that keeps the sampled range nearest the
    /// requested radius ([`GuidanceMode::TurnLimited`]; fig13, 5 m/s target: RMS 2.8 m
    /// about 30 m). Station keeping is refined the same way.
    ///
    /// Equations P15 (P14 its start, P10 the hold).
    #[default]
    RecedingHorizon,
    /// The requested circle at the minimum airspeed, with the turn limit widening
    /// its downwind side ([`GuidanceMode::TurnLimited`]): not a circle, but much closer
    /// to the requested range (fig13, 5 m/s target: RMS 5.3 m about 30 m against 13.6 m).
    ///
    /// Equation P14; station keeping is the plain P10 hold. No plan: about 8 us per command against
    /// about 90 us (orbit) and 220 us (hold) for [`InfeasibleOrbit::RecedingHorizon`]
    /// (`docs/performance.md`).
    TurnLimited,
    /// The smallest circle that can be flown exactly
    /// ([`GuidanceMode::RadiusAdapted`]): constant range, but that much farther out.
    ///
    /// Equation P8; station keeping is the plain P10 hold.
    AdaptRadius,
}

impl TangentLyapunovPlus {
    /// `tlvfg-plus` for standoff radius `radius_m` orbiting in `direction`. A NaN or
    /// negative radius counts as 0.
    pub fn new(radius_m: f64, direction: OrbitDirection) -> Self {
        Self {
            radius_m: if radius_m > 0.0 { radius_m } else { 0.0 },
            direction,
            infeasible: InfeasibleOrbit::default(),
            cruise_speed_m_s: None,
        }
    }

    /// The same law told the airspeed the paper's laws would fly, the UAV's cruise
    /// speed (m/s): it then also flies the paper's law at that airspeed (clamped into the
    /// band) over the horizon against its own command, and is never predicted worse.
    ///
    /// Equation P16. A non-finite or non-positive speed counts as not told.
    pub fn with_cruise_speed(self, speed_m_s: f64) -> Self {
        Self {
            cruise_speed_m_s: (speed_m_s.is_finite() && speed_m_s > 0.0).then_some(speed_m_s),
            ..self
        }
    }

    /// The cruise speed told with [`Self::with_cruise_speed`] (m/s), if any.
    pub fn cruise_speed_m_s(&self) -> Option<f64> {
        self.cruise_speed_m_s
    }

    /// The same law with another choice for an infeasible circle ([`InfeasibleOrbit`]).
    pub fn with_infeasible_orbit(self, infeasible: InfeasibleOrbit) -> Self {
        Self { infeasible, ..self }
    }

    /// What the law flies when the requested circle is infeasible.
    pub fn infeasible_orbit(&self) -> InfeasibleOrbit {
        self.infeasible
    }

    /// Orbit direction.
    pub fn direction(&self) -> OrbitDirection {
        self.direction
    }

    /// The plan for this input's drift and limits (`plan_orbit`), with hysteresis by
    /// position near the hold/orbit boundary below `v_min`: where the hold's excursion
    /// and the adapted orbit's excess radius are within a factor 1.25 of each other, the
    /// law keeps to the pattern the UAV is nearer (range nearer the adapted radius: orbit;
    /// nearer the standoff radius: hold), so a drift that wanders about the boundary (a
    /// noisy target) does not flip the mode every sample. (With the default
    /// [`InfeasibleOrbit::TurnLimited`] both patterns lie near the standoff radius, so
    /// close calls mostly keep station.)
    pub(crate) fn plan(&self, input: &GuidanceInput) -> OrbitPlan {
        let plan = plan_orbit(
            self.radius_m,
            self.direction,
            input.wind_vel - input.target_vel,
            &input.limits,
        );
        let excess = plan.min_radius_m - self.radius_m;
        let hold = plan.hold_excursion_m;
        let close_call = hold > 0.0 && hold.is_finite() && excess.is_finite() && {
            let ratio = hold / excess;
            (0.8..=1.25).contains(&ratio)
        };
        if !close_call {
            return plan;
        }
        let r = input.rel_pos.length();
        if !r.is_finite() {
            return plan;
        }
        let orbit_nearer = (r - plan.min_radius_m).abs() < (r - self.radius_m).abs();
        if orbit_nearer {
            OrbitPlan {
                mode: GuidanceMode::RadiusAdapted {
                    radius_m: plan.min_radius_m,
                },
                radius_m: plan.min_radius_m,
                ..plan
            }
        } else {
            OrbitPlan {
                mode: GuidanceMode::StationKeeping,
                radius_m: self.radius_m,
                ..plan
            }
        }
    }

    /// Orbit (requested or adapted radius): T+LVFG with the chord-midpoint aim (P13) at
    /// the airspeed of the schedule (P7) for the current course.
    fn orbit_command(&self, input: &GuidanceInput, plan: &OrbitPlan) -> GuidanceCommand {
        let law =
            TangentLyapunov::new(plan.radius_m, self.direction).with_aim(TangentAim::ChordMidpoint);
        let d = input.wind_vel - input.target_vel;
        let d = if d.is_finite() { d } else { DVec2::ZERO };
        let (lo, hi) = orbit::speed_band(&input.limits);
        let course = law.field(input.rel_pos);
        let v_orbit = (plan.rel_speed_m_s * course - d).length().clamp(lo, hi);
        fly_circle(input, &law, v_orbit, plan.mode)
    }

    /// (P14) Turn-limited orbit: the requested circle, chord-midpoint aim, at `v_min`.
    fn turn_limited_command(&self, input: &GuidanceInput, plan: &OrbitPlan) -> GuidanceCommand {
        let law =
            TangentLyapunov::new(self.radius_m, self.direction).with_aim(TangentAim::ChordMidpoint);
        let (lo, _) = orbit::speed_band(&input.limits);
        let mode = GuidanceMode::TurnLimited {
            min_circle_radius_m: plan.min_radius_m,
        };
        fly_circle(input, &law, lo, mode)
    }

    /// (P15) Receding-horizon plan: within one radius outside the circle, each of the
    /// `starts` (laws flown over the next `full_turn_steps` samples) is refined
    /// by `refine`, and the first move of the cheapest plan is flown, reported
    /// in the first start's mode, with its predicted cost; farther out, and for a model it
    /// cannot plan for, the first start's command and no cost.
    fn receding_command(
        &self,
        input: &GuidanceInput,
        starts: &[&dyn Fn(&GuidanceInput) -> GuidanceCommand],
        mut scratch: Option<&mut horizon::HorizonScratch>,
    ) -> (GuidanceCommand, Option<f64>) {
        let first = starts[0](input);
        let Some((plan, model, h)) = self.plan_grid(input) else {
            return (first, None);
        };
        let mut best: Option<(f64, horizon::Move)> = None;
        for start in starts {
            let mut moves = [horizon::Move::default(); horizon::MAX_HORIZON];
            let moves = &mut moves[..h];
            roll_out(&plan, start, moves);
            let cost = match scratch.as_deref_mut() {
                Some(scratch) => horizon::refine_with(&model, moves, scratch),
                None => horizon::refine(&model, moves),
            };
            if best.is_none_or(|(c, _)| cost < c) {
                best = Some((cost, moves[0]));
            }
        }
        match best {
            Some((cost, m)) if cost.is_finite() => (
                GuidanceCommand {
                    heading_rad: horizon::first_heading_rad(&model, &[m]),
                    speed_m_s: m.speed_m_s,
                    feasible: true,
                    mode: first.mode,
                },
                Some(cost),
            ),
            _ => (first, None),
        }
    }

    /// The plan's input (the control input on the grid of `plan_dt_s`), its
    /// model and horizon, when the UAV is within one radius outside the circle and the
    /// model can be planned for (P15); else `None`.
    fn plan_grid(
        &self,
        input: &GuidanceInput,
    ) -> Option<(GuidanceInput, horizon::HorizonModel, usize)> {
        // The plan's grid (P15): the control step, or the step whose MAX_HORIZON samples
        // span one full turn when the control step is finer (at 50 Hz a full turn is
        // hundreds of samples).
        let plan = GuidanceInput {
            dt_s: horizon::plan_dt_s(&input.limits, input.dt_s),
            ..*input
        };
        let model = horizon::HorizonModel {
            rel_pos: plan.rel_pos,
            heading_rad: plan.uav.heading_rad,
            drift_vel: plan.wind_vel - plan.target_vel,
            dt_s: plan.dt_s,
            radius_m: self.radius_m,
            limits: plan.limits,
        };
        let near = plan.rel_pos.length() - self.radius_m <= self.radius_m;
        (near && model.is_valid()).then(|| {
            (
                plan,
                model,
                horizon::full_turn_steps(&plan.limits, plan.dt_s),
            )
        })
    }

    /// (P16) Never worse than the paper's law: `own` (this law's command, with its
    /// predicted cost over the horizon if it planned one) against the paper's T+LVFG at
    /// the cruise speed and at `BASELINE_SPEEDS` constant airspeeds across the band,
    /// each flown over the next `full_turn_steps` samples in the plan's model
    /// (P15). The T+LVFG command of the cheapest is flown when its predicted cost is lower
    /// than `own`'s by more than `GUARD_TIE_M2` (an unplanned `own`, `own_law`'s, is
    /// flown over the horizon too), in `own`'s mode; else `own`. Without a cruise speed,
    /// farther than one radius outside the circle, and for a model it cannot plan for,
    /// `own`.
    fn guarded(
        &self,
        input: &GuidanceInput,
        own: GuidanceCommand,
        own_cost: Option<f64>,
        own_law: &dyn Fn(&GuidanceInput) -> GuidanceCommand,
    ) -> GuidanceCommand {
        let (Some(cruise), Some((plan, model, h))) = (self.cruise_speed_m_s, self.plan_grid(input))
        else {
            return own;
        };
        let mut moves = [horizon::Move::default(); horizon::MAX_HORIZON];
        let moves = &mut moves[..h];
        let own_cost = own_cost.unwrap_or_else(|| {
            roll_out(&plan, own_law, moves);
            model.cost(moves)
        });
        let paper = TangentLyapunov::new(self.radius_m, self.direction);
        let (lo, hi) = orbit::speed_band(&input.limits);
        let at = |i: &GuidanceInput, v: f64| {
            let i = GuidanceInput {
                uav: UavState {
                    speed_m_s: v,
                    ..i.uav
                },
                ..*i
            };
            paper.command(&i)
        };
        let grid =
            (0..BASELINE_SPEEDS).map(|k| lo + (hi - lo) * k as f64 / (BASELINE_SPEEDS - 1) as f64);
        let mut best: Option<(f64, f64)> = None;
        for v in core::iter::once(cruise.clamp(lo, hi)).chain(grid) {
            // A command T+LVFG itself marks infeasible (the wind triangle cannot hold its
            // course) is not flown.
            if !at(input, v).feasible {
                continue;
            }
            roll_out(&plan, &|i: &GuidanceInput| at(i, v), moves);
            let cost = model.cost(moves);
            if cost < best.map_or(own_cost - GUARD_TIE_M2, |(c, _)| c) {
                best = Some((cost, v));
            }
        }
        match best {
            Some((_, v)) => GuidanceCommand {
                mode: own.mode,
                ..at(input, v)
            },
            None => own,
        }
    }
}

/// Airspeeds, evenly across the band from `v_min` to `v_max`, at which (P16) flies the
/// paper's T+LVFG over the horizon against the law's own command (besides the cruise
/// speed). 5 left 1 of 600 random draws worse than T+LVFG; 9 none.
pub const BASELINE_SPEEDS: usize = 9;

/// (P16) keeps the law's own command unless T+LVFG's predicted cost is lower by more
/// than this (m^2 over the horizon: 1 cm of range error once), so that exact ties (an
/// exact hold, where both cost nothing) stay with the law.
pub const GUARD_TIE_M2: f64 = 1e-4;

/// Flies `law` over `moves.len()` samples of `plan` (the plan's grid) in the sampled
/// model (turn-limited heading, then the move in the wind, the target at its constant
/// velocity) and writes the moves it made (the heading change and airspeed of each).
fn roll_out(
    plan: &GuidanceInput,
    law: &dyn Fn(&GuidanceInput) -> GuidanceCommand,
    moves: &mut [horizon::Move],
) {
    let mut sample = *plan;
    for m in moves.iter_mut() {
        let cmd = law(&sample);
        let before = sample.uav;
        sample
            .uav
            .step(&cmd, &plan.limits, plan.wind_vel, plan.dt_s);
        *m = horizon::Move {
            turn_rad: standoff_geometry::wrap_angle(sample.uav.heading_rad - before.heading_rad),
            speed_m_s: sample.uav.speed_m_s,
        };
        sample.rel_pos += sample.uav.pos - before.pos - plan.dt_s * plan.target_vel;
    }
}

/// `law`'s command at airspeed `v_orbit` near its circle; far from it (more than one
/// radius outside) the speed ramps up to `v_max` for the approach. Reports `mode`.
fn fly_circle(
    input: &GuidanceInput,
    law: &TangentLyapunov,
    v_orbit: f64,
    mode: GuidanceMode,
) -> GuidanceCommand {
    let r_fly = law.radius_m();
    let (_, hi) = orbit::speed_band(&input.limits);
    let outside = input.rel_pos.length() - r_fly;
    let ramp = if r_fly > 0.0 {
        ((outside - r_fly) / r_fly).clamp(0.0, 1.0)
    } else {
        0.0
    };
    let speed = v_orbit + ramp * (hi - v_orbit);
    let scheduled = GuidanceInput {
        uav: UavState {
            speed_m_s: speed,
            ..input.uav
        },
        ..*input
    };
    GuidanceCommand {
        mode,
        ..law.command(&scheduled)
    }
}

impl GuidanceLaw for TangentLyapunovPlus {
    /// The T+LVFG field of the requested circle (chord-midpoint aim): the direction the
    /// law follows in [`GuidanceMode::Nominal`]. It ignores drift, so it is not the
    /// direction flown in the other modes.
    fn field(&self, rel_pos: DVec2) -> DVec2 {
        TangentLyapunov::new(self.radius_m, self.direction)
            .with_aim(TangentAim::ChordMidpoint)
            .field(rel_pos)
    }

    /// Chooses the mode from the drift and the limits and flies it. Always finite. The receding
    /// horizon's working memory (31 KB) is then on the stack; [`TangentLyapunovPlus::command_with`]
    /// takes it from the caller.
    fn command(&self, input: &GuidanceInput) -> GuidanceCommand {
        self.command_in(input, None)
    }

    fn radius_m(&self) -> f64 {
        self.radius_m
    }
}

impl TangentLyapunovPlus {
    /// [`GuidanceLaw::command`] with the receding horizon's working memory `scratch`
    /// (made once, e.g. at start-up, and reused): the same command, bit for bit, within a
    /// few KB of stack (`docs/performance.md`), for flight-controller tasks with small
    /// stacks.
    ///
    /// ```
    /// use glam::DVec2;
    /// use standoff_guidance::*;
    /// let law = TangentLyapunovPlus::new(30.0, OrbitDirection::Ccw);
    /// let mut scratch = Box::new(HorizonScratch::new());
    /// let input = GuidanceInput { rel_pos: DVec2::new(33.0, 4.0), target_vel: DVec2::new(5.0, 0.0),
    ///     wind_vel: DVec2::ZERO, uav: UavState::new(DVec2::new(33.0, 4.0), 1.6, 14.0),
    ///     limits: UavLimits { speed_min_m_s: 10.0, speed_max_m_s: 20.0,
    ///         turn_rate_max_rad_s: 30f64.to_radians(), min_turn_radius_m: None },
    ///     dt_s: 0.25 };
    /// assert_eq!(law.command_with(&input, &mut scratch), law.command(&input));
    /// ```
    pub fn command_with(
        &self,
        input: &GuidanceInput,
        scratch: &mut horizon::HorizonScratch,
    ) -> GuidanceCommand {
        self.command_in(input, Some(scratch))
    }

    /// The command, with the caller's working memory for the receding horizon, if any.
    fn command_in(
        &self,
        input: &GuidanceInput,
        scratch: Option<&mut horizon::HorizonScratch>,
    ) -> GuidanceCommand {
        let plan = self.plan(input);
        let receding = self.infeasible == InfeasibleOrbit::RecedingHorizon;
        let p14 = |i: &GuidanceInput| self.turn_limited_command(i, &plan);
        let hold = |i: &GuidanceInput| station_keeping(i, self.radius_m);
        let orbit = |i: &GuidanceInput| self.orbit_command(i, &plan);
        match plan.mode {
            GuidanceMode::RadiusAdapted { .. } | GuidanceMode::TurnLimited { .. } if receding => {
                let (cmd, cost) = self.receding_command(input, &[&p14], scratch);
                self.guarded(input, cmd, cost, &p14)
            }
            GuidanceMode::RadiusAdapted { .. }
                if self.infeasible == InfeasibleOrbit::TurnLimited =>
            {
                p14(input)
            }
            GuidanceMode::Nominal if receding => self.guarded(input, orbit(input), None, &orbit),
            GuidanceMode::Nominal | GuidanceMode::RadiusAdapted { .. } => orbit(input),
            // `plan_orbit` never returns it; flown like its source, the adapted plan.
            GuidanceMode::TurnLimited { .. } => p14(input),
            // The inexact hold below `v_min` (P10): refined from the hold and from (P14).
            GuidanceMode::StationKeeping if receding => {
                let (cmd, cost) = self.receding_command(input, &[&hold, &p14], scratch);
                self.guarded(input, cmd, cost, &hold)
            }
            GuidanceMode::StationKeeping => hold(input),
            GuidanceMode::MinimumDrift => minimum_drift(input),
        }
    }
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;
    use crate::UavLimits;
    use approx::assert_abs_diff_eq;
    use proptest::prelude::*;

    /// Issue 9's UAV: 10-20 m/s, 30 deg/s (the fixture of the plus unit tests).
    pub(crate) fn band_limits() -> UavLimits {
        UavLimits {
            speed_min_m_s: 10.0,
            speed_max_m_s: 20.0,
            turn_rate_max_rad_s: 30f64.to_radians(),
            min_turn_radius_m: None,
        }
    }

    /// An input with [`band_limits`], `dt = 1 s`, the UAV at `rel_pos` heading east at
    /// 14 m/s.
    pub(crate) fn input(rel_pos: DVec2, target_vel: DVec2, wind_vel: DVec2) -> GuidanceInput {
        GuidanceInput {
            rel_pos,
            target_vel,
            wind_vel,
            uav: UavState::new(rel_pos, 0.0, 14.0),
            limits: band_limits(),
            dt_s: 1.0,
        }
    }

    #[test]
    fn orbit_speed_follows_the_schedule() {
        let law = TangentLyapunovPlus::new(60.0, OrbitDirection::Ccw);
        // Stationary target, calm: on the circle at the minimum speed.
        let cmd = law.command(&input(DVec2::new(60.5, 0.0), DVec2::ZERO, DVec2::ZERO));
        assert_eq!(cmd.mode, GuidanceMode::Nominal);
        assert_abs_diff_eq!(cmd.speed_m_s, 10.0, epsilon = 1e-12);
        // Far out: full speed for the approach.
        let cmd = law.command(&input(DVec2::new(500.0, 0.0), DVec2::ZERO, DVec2::ZERO));
        assert_abs_diff_eq!(cmd.speed_m_s, 20.0, epsilon = 1e-12);
        // Target at 4 m/s east (drift west): on the circle north of the target the
        // orbit runs west, downwind: airspeed v_dw; south, upwind: v_dw + 8.
        let tv = DVec2::new(4.0, 0.0);
        let north = law.command(&input(DVec2::new(0.0, 60.5), tv, DVec2::ZERO));
        let south = law.command(&input(DVec2::new(0.0, -60.5), tv, DVec2::ZERO));
        assert_eq!(north.mode, GuidanceMode::Nominal);
        assert_abs_diff_eq!(south.speed_m_s - north.speed_m_s, 8.0, epsilon = 0.2);
    }

    #[test]
    fn modes_follow_the_drift() {
        let law = TangentLyapunovPlus::new(30.0, OrbitDirection::Cw);
        let p = DVec2::new(40.0, 10.0);
        let mode = |tv: DVec2, w: DVec2| law.command(&input(p, tv, w)).mode;
        assert_eq!(mode(DVec2::ZERO, DVec2::ZERO), GuidanceMode::Nominal);
        assert!(matches!(
            mode(DVec2::new(5.0, 0.0), DVec2::ZERO),
            GuidanceMode::TurnLimited { min_circle_radius_m } if min_circle_radius_m > 40.0
        ));
        let adapting = law.with_infeasible_orbit(InfeasibleOrbit::AdaptRadius);
        assert!(matches!(
            adapting.command(&input(p, DVec2::new(5.0, 0.0), DVec2::ZERO)).mode,
            GuidanceMode::RadiusAdapted { radius_m } if radius_m > 40.0
        ));
        assert_eq!(
            mode(DVec2::ZERO, DVec2::new(0.0, 13.0)),
            GuidanceMode::StationKeeping
        );
        assert_eq!(
            mode(DVec2::ZERO, DVec2::new(0.0, 22.0)),
            GuidanceMode::MinimumDrift
        );
    }

    #[test]
    fn near_the_hold_orbit_boundary_the_mode_follows_the_position() {
        let law = TangentLyapunovPlus::new(30.0, OrbitDirection::Ccw);
        // Find a target speed where hold excursion and orbit excess nearly balance.
        let limits = input(DVec2::ZERO, DVec2::ZERO, DVec2::ZERO).limits;
        let speed = (0..400)
            .map(|k| 5.0 + 0.01 * k as f64)
            .find(|v| {
                let p = plan_orbit(30.0, OrbitDirection::Ccw, DVec2::new(-v, 0.0), &limits);
                let ratio = p.hold_excursion_m / (p.min_radius_m - 30.0);
                (0.95..1.05).contains(&ratio)
            })
            .expect("boundary in 5-9 m/s");
        let tv = DVec2::new(speed, 0.0);
        let plan0 = plan_orbit(30.0, OrbitDirection::Ccw, -tv, &limits);
        let law = law.with_infeasible_orbit(InfeasibleOrbit::AdaptRadius);
        let on_station = law.command(&input(DVec2::new(30.5, 0.0), tv, DVec2::ZERO));
        let on_orbit = law.command(&input(DVec2::new(plan0.min_radius_m, 0.0), tv, DVec2::ZERO));
        assert_eq!(on_station.mode, GuidanceMode::StationKeeping);
        assert!(
            matches!(on_orbit.mode, GuidanceMode::RadiusAdapted { .. }),
            "{:?}",
            on_orbit.mode
        );
        // Either choice is kept while the target speed wanders by +-0.05 m/s.
        for dv in [-0.05, 0.05] {
            let tv2 = DVec2::new(speed + dv, 0.0);
            let a = law.command(&input(DVec2::new(30.5, 0.0), tv2, DVec2::ZERO));
            let b = law.command(&input(
                DVec2::new(plan0.min_radius_m, 0.0),
                tv2,
                DVec2::ZERO,
            ));
            assert_eq!(a.mode, GuidanceMode::StationKeeping);
            assert!(matches!(b.mode, GuidanceMode::RadiusAdapted { .. }));
        }
    }

    fn direction() -> impl Strategy<Value = OrbitDirection> {
        prop_oneof![Just(OrbitDirection::Ccw), Just(OrbitDirection::Cw)]
    }

    fn point(span: f64) -> impl Strategy<Value = DVec2> {
        (-span..span, -span..span).prop_map(|(x, y)| DVec2::new(x, y))
    }

    proptest! {
    // A fixed seed: CI tests the same inputs on every run; PROPTEST_RNG_SEED explores others.
    #![proptest_config(ProptestConfig {
        rng_seed: match ProptestConfig::default().rng_seed {
            proptest::test_runner::RngSeed::Random => proptest::test_runner::RngSeed::Fixed(0x0015_0015),
            fixed => fixed,
        },
        failure_persistence: None,
        ..ProptestConfig::default()
    })]
    /// (P15) where it plans (within one radius outside the circle, drift below `v_min`,
    /// ordinary limits): the command is finite, in the speed band, and (turn-limited or
    /// hold) a heading the UAV reaches in one step of the plan's grid, so the planned
    /// first move is flown exactly at that grid (in one control step when it is the grid).
    #[test]
    fn receding_horizon_commands_are_flyable(
        rel_pos in point(60.0), drift in point(9.0), heading in -4.0..4.0f64,
        r in 10.0..80.0f64, dir in direction(), vmin in 5.0..15.0f64, band in 0.0..10.0f64,
        wmax_deg in 5.0..60.0f64, dt in 0.2..2.0f64,
    ) {
        let limits = UavLimits {
            speed_min_m_s: vmin,
            speed_max_m_s: vmin + band,
            turn_rate_max_rad_s: wmax_deg.to_radians(),
            min_turn_radius_m: None,
        };
        prop_assume!(rel_pos.length() <= 2.0 * r); // the plan's zone: one radius outside
        prop_assume!(drift.length() < vmin);
        let uav = UavState::new(rel_pos, heading, vmin);
        let input = GuidanceInput { rel_pos, target_vel: -drift, wind_vel: DVec2::ZERO, uav, limits, dt_s: dt };
        let cmd = TangentLyapunovPlus::new(r, dir).command(&input);
        prop_assert!(cmd.heading_rad.is_finite() && cmd.speed_m_s.is_finite());
        prop_assert!(cmd.speed_m_s >= vmin && cmd.speed_m_s <= vmin + band);
        use GuidanceMode::{StationKeeping, TurnLimited};
        if matches!(cmd.mode, TurnLimited { .. } | StationKeeping) {
            // One step of the plan's grid (the control step, or the coarser grid of
            // `plan_dt_s` when that is finer).
            let plan_dt = horizon::plan_dt_s(&limits, dt);
            let turn = standoff_geometry::angle_diff(heading, cmd.heading_rad).abs();
            prop_assert!(turn <= wmax_deg.to_radians() * plan_dt + 1e-9, "{:?} turn {}", cmd.mode, turn);
        }
    }
    }

    #[test]
    fn bad_input_gives_finite_commands() {
        let law = TangentLyapunovPlus::new(f64::NAN, OrbitDirection::Ccw);
        for p in [DVec2::ZERO, DVec2::NAN, DVec2::splat(1e300)] {
            for w in [DVec2::ZERO, DVec2::NAN, DVec2::new(1e300, 0.0)] {
                let mut i = input(p, DVec2::ZERO, w);
                i.dt_s = f64::NAN;
                let cmd = law.command(&i);
                assert!(
                    cmd.heading_rad.is_finite() && cmd.speed_m_s.is_finite(),
                    "{p} {w}"
                );
            }
        }
    }
}
