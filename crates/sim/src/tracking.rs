//! Particle tracking for one UAV: the predictor's cycle, the planning cycle, and where the
//! UAV steers (paper section 3, standoff-predict).
//!
//! Each sample the UAV's predictor moves its particles by `dt_s` (from the second sample
//! on), takes the sensor's look (a detection with Gaussian noise, or a miss: negative
//! information), and resamples when the effective sample size is low. What follows depends
//! on `[predictor] search`.
//!
//! **`one-cycle` (the paper's, figure 14).** Every planning cycle the destination
//! candidates are drawn uniformly over the region the UAV can reach in one cycle, scored
//! (eq. 19, ties by eq. 20) against the particles **predicted to the end of the cycle**,
//! and the best is kept. While the estimate (the weighted mean) is inside the UAV's field of
//! view and the cloud is concentrated (spread at most half the field-of-view radius), the
//! UAV's guidance law **orbits the estimate** at the standoff radius with the estimate's
//! mean velocity as the target velocity; otherwise it **flies straight to the
//! destination** at its maximum airspeed, the heading solved from the wind triangle. While
//! orbiting, the paper's laws fly at the nominal speed (`speed_m_s` of the UAV).
//!
//! **`horizon` (the default).** After each look the cloud's modes are found
//! (standoff-predict's `Modes`, linked at half the view's radius) and one may be
//! **tracked** ([`TRACKING_MODE_WEIGHT`], [`TRACKING_SPREAD_SHARE`], kept through missed
//! looks while it holds [`TRACKING_KEEP_WEIGHT`]); the estimate is that mode's point (a
//! particle's position). A tracked mode in view is orbited; one out of view is chased
//! ([`Steer::Chase`]: straight to where the UAV meets it, at the airspeed that gets there
//! soonest in the wind). With no tracked mode, each planning cycle runs
//! standoff-predict's `HorizonSearch` and the UAV flies straight to the chosen branch's
//! intercept point at its maximum airspeed.
//!
//! **Joint destinations** (`[team] destinations = "joint"`, eq. J1-J2). The members plan in
//! the scenario's order, each given the views the members before it plan (as their newest
//! reports over the link told: `crate::team::plans`): its search scores the branches by the
//! weight those views leave uncovered, and a member whose tracked mode an earlier
//! member's view already covers leaves the mode to it and searches too (it is *released*
//! until the next planning cycle).

use glam::DVec2;
use rand_pcg::Pcg64;
use standoff_guidance::{UavLimits, UavState};
use standoff_predict::search::ground_speed_along;
use standoff_predict::{
    Destination, Estimate, HorizonSearch, Modes, Observation, ParticlePredictor, Planner,
    ReachLimits, ReachableModel, ReachableRegion, SearchSettings, SearchUav, SensorModel,
    SteeringMode, TeammateView, steering_mode,
};
use standoff_targets::TargetState;

use crate::scenario::{Prediction, Search, SimSettings};
use crate::team::plans::SharedPlan;

/// The UAV orbits the estimate only while the particle spread is at most this share of the
/// field-of-view radius (a concentrated cloud); otherwise it flies to the destination.
pub(crate) const TRACKING_SPREAD_SHARE: f64 = 0.5;

/// What the guidance does this sample.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) enum Steer {
    /// Orbit this point with the UAV's law, as a target moving at `vel`.
    Orbit {
        /// The estimated target position (m).
        pos: DVec2,
        /// The estimated target velocity (m/s).
        vel: DVec2,
    },
    /// Fly straight to this point at the maximum airspeed.
    FlyTo(DVec2),
    /// Fly straight to this point, the intercept of a target just lost, turning back
    /// tightly (at the minimum airspeed) when it is behind.
    Chase(DVec2),
}

/// One UAV's predictor, planner and sensor.
#[derive(Debug, Clone)]
pub(crate) struct Tracker {
    pf: ParticlePredictor,
    planner: Planner,
    sensor: SensorModel,
    candidates: usize,
    reachable_model: ReachableModel,
    horizon_s: f64,
    estimate: Estimate,
    destination: Option<Destination>,
    /// The particles predicted to the end of the planning cycle, kept between cycles so
    /// that each cycle copies the particles into its buffers instead of allocating new ones
    /// (`None` before the first plan).
    ahead: Option<ParticlePredictor>,
    /// How the UAV searches.
    search: Search,
    /// The horizon search (used with [`Search::Horizon`]).
    horizon: HorizonSearch,
    /// The cloud's modes after the last look ([`Search::Horizon`] only).
    modes: Modes,
    /// The mode tracked after the last look, if any ([`Search::Horizon`] only).
    tracked: Option<standoff_predict::Mode>,
    /// With joint destinations: the tracked mode is left to a teammate that covers it, and
    /// the UAV searches the weight the team leaves uncovered.
    released: bool,
}

/// The heaviest mode is tracked (orbited in view, chased out of view) while it holds at
/// least this share of the weight and is concentrated; otherwise the UAV searches.
pub(crate) const TRACKING_MODE_WEIGHT: f64 = 0.5;

/// The mode tracked so far stays tracked while it holds at least this share of the weight.
pub(crate) const TRACKING_KEEP_WEIGHT: f64 = 0.2;

/// Modes holding at least this share of the weight are counted in the trajectory.
const REPORTED_MODE_WEIGHT: f64 = 0.05;

/// A chase looks at most this far ahead for the intercept of the tracked mode (s).
const CHASE_LOOKAHEAD_S: f64 = 30.0;

impl Tracker {
    /// UAV `uav`'s tracker for a run whose target starts in state `initial` (t = 0): the
    /// checked particles of `prediction` restarted about `initial` with the prior's spreads
    /// (drawn from `rng`), and the UAV's checked sensor.
    pub(crate) fn new(
        prediction: &Prediction,
        uav: usize,
        initial: TargetState,
        sim: &SimSettings,
        rng: &mut Pcg64,
    ) -> Self {
        let pf = prediction
            .particles
            .restarted(initial.pos, initial.vel, rng);
        let estimate = pf.estimate();
        let settings = &prediction.settings;
        Self {
            pf,
            planner: Planner::new(),
            sensor: prediction.sensors[uav],
            candidates: settings.candidates,
            reachable_model: settings.reachable_model,
            horizon_s: sim.planning_every_steps as f64 * sim.dt_s,
            estimate,
            destination: None,
            ahead: None,
            search: settings.search,
            horizon: HorizonSearch::new(SearchSettings {
                horizon_s: settings.search_horizon_s,
                ..SearchSettings::default()
            }),
            modes: Modes::new(),
            tracked: None,
            released: false,
        }
    }

    /// The link distance of the cloud's modes: half the field-of-view radius.
    fn link_m(&self) -> f64 {
        0.5 * self.sensor.fov_radius_m
    }

    /// The heaviest mode if it is tracked: it holds at least [`TRACKING_MODE_WEIGHT`] of the
    /// weight and its spread is at most [`TRACKING_SPREAD_SHARE`] of the view's radius.
    fn tracked_mode(&self) -> Option<standoff_predict::Mode> {
        self.tracked
    }

    /// The mode to track after a look: the one tracked so far while a concentrated mode
    /// within the view's radius of where it was holds at least [`TRACKING_KEEP_WEIGHT`] of
    /// the weight (a few missed looks at P_d < 1 move weight to particles out of view, e.g.
    /// on another branch, but do not make the UAV leave a target it is likely looking at);
    /// else the heaviest mode, if it holds at least [`TRACKING_MODE_WEIGHT`] and is
    /// concentrated; else none (search).
    fn choose_tracked(&self, dt_s: f64) -> Option<standoff_predict::Mode> {
        let fov = self.sensor.fov_radius_m;
        let concentrated = |m: &&standoff_predict::Mode| m.spread_m <= TRACKING_SPREAD_SHARE * fov;
        let kept = self.tracked.and_then(|prev| {
            let expected = prev.pos + prev.vel * dt_s;
            self.modes
                .modes()
                .iter()
                .filter(concentrated)
                .filter(|m| m.weight >= TRACKING_KEEP_WEIGHT && (m.pos - expected).length() <= fov)
                .max_by(|a, b| a.weight.total_cmp(&b.weight))
                .copied()
        });
        kept.or_else(|| {
            self.modes
                .main()
                .filter(concentrated)
                .filter(|m| m.weight >= TRACKING_MODE_WEIGHT)
                .copied()
        })
    }

    /// The look at sample `k` from `uav_pos` at a target truly at `target_pos`: predict by
    /// `dt_s` (for `k > 0`), observe, update, resample if needed. Returns what was seen.
    pub(crate) fn look(
        &mut self,
        k: u64,
        dt_s: f64,
        uav_pos: DVec2,
        target_pos: DVec2,
        rng: &mut Pcg64,
    ) -> Observation {
        if k > 0 {
            self.pf.predict(dt_s, rng);
        }
        let observation = self.sensor.observe(uav_pos, target_pos, rng);
        self.update(dt_s, uav_pos, &observation, rng);
        observation
    }

    /// A teammate's look from `from` that reached this UAV over the team's link: the same
    /// update as its own look, on the particles as they are now.
    pub(crate) fn shared_look(
        &mut self,
        dt_s: f64,
        from: DVec2,
        observation: &Observation,
        rng: &mut Pcg64,
    ) {
        self.update(dt_s, from, observation, rng);
    }

    /// The sensor update with `observation` seen from `uav_pos`, resampling, and the
    /// estimate (with the horizon search: the modes and the tracked one).
    fn update(&mut self, dt_s: f64, uav_pos: DVec2, observation: &Observation, rng: &mut Pcg64) {
        self.pf.update(&self.sensor, uav_pos, observation, rng);
        self.pf.resample_if_needed(rng);
        self.estimate = self.pf.estimate();
        if self.search == Search::Horizon {
            // The estimate is the heaviest mode, a point where the target can be, never the
            // mean of several branches.
            self.pf.modes_into(self.link_m(), &mut self.modes);
            self.tracked = self.choose_tracked(dt_s);
            if let Some(m) = self.tracked.as_ref().or(self.modes.main()) {
                self.estimate.mean = m.pos;
                self.estimate.mean_vel = m.vel;
                self.estimate.spread_m = m.spread_m;
            }
        }
    }

    /// One planning cycle from the UAV's state: candidates over the region reachable in one
    /// cycle, scored against the particles predicted to the end of the cycle. Keeps the
    /// previous destination if the region cannot be built (it always can for validated
    /// limits). With the horizon search, `teammates` are the views its teammates chose
    /// before it (joint destinations; empty otherwise).
    pub(crate) fn plan(
        &mut self,
        uav: &UavState,
        limits: &UavLimits,
        wind_vel: DVec2,
        teammates: &[TeammateView<'_>],
        rng: &mut Pcg64,
    ) {
        if self.search == Search::Horizon {
            self.plan_horizon(uav, limits, wind_vel, teammates, rng);
            return;
        }
        let reach = ReachLimits {
            speed_min_m_s: limits.speed_min_m_s,
            speed_max_m_s: limits.speed_max_m_s,
            turn_rate_max_rad_s: limits.turn_rate_max_rad_s,
            min_turn_radius_m: limits.min_turn_radius_m,
        };
        let Ok(region) = ReachableRegion::new(
            uav.pos,
            uav.heading_rad,
            reach,
            self.horizon_s,
            self.reachable_model,
        ) else {
            return;
        };
        // From the second cycle on, `clone_from` copies the particle state into the buffers
        // of the last cycle (not the scratch buffers): the particles of a fresh clone, without
        // allocating.
        let ahead = match &mut self.ahead {
            Some(ahead) => {
                ahead.clone_from(&self.pf);
                ahead
            }
            None => self.ahead.insert(self.pf.clone()),
        };
        ahead.predict(self.horizon_s, rng);
        if let Some(d) = self.planner.plan(
            ahead,
            &region,
            self.candidates,
            self.sensor.fov_radius_m,
            rng,
        ) {
            self.destination = Some(d);
        }
    }

    /// The horizon search's planning cycle: while a mode is tracked, the destination is that
    /// mode (and the search's commitment is dropped: it starts afresh when the target is
    /// lost again); else the intercept point of [`HorizonSearch::plan_joint`] given the
    /// teammates' views. With teammates (joint destinations), a tracked mode that the view
    /// of a teammate before this UAV covers one look-ahead step from now (the mode moved at
    /// its velocity) is left to it: the UAV is released and searches the weight the team
    /// leaves uncovered (eq. J2) until the next planning cycle.
    fn plan_horizon(
        &mut self,
        uav: &UavState,
        limits: &UavLimits,
        wind_vel: DVec2,
        teammates: &[TeammateView<'_>],
        rng: &mut Pcg64,
    ) {
        let searcher = SearchUav {
            pos: uav.pos,
            heading_rad: uav.heading_rad,
            speed_max_m_s: limits.speed_max_m_s,
            turn_rate_max_rad_s: limits.turn_rate_max_rad_s,
            wind_vel,
            fov_radius_m: self.sensor.fov_radius_m,
            detection_probability: self.sensor.detection_probability,
        };
        if let Some(m) = self.tracked_mode() {
            let step_s = self.horizon.settings().step_s;
            let soon = m.pos + m.vel * step_s;
            let covered = teammates.iter().any(|v| {
                v.centres
                    .first()
                    .is_some_and(|&c| (c - soon).length() <= v.fov_radius_m)
            });
            if covered
                && let Some(plan) = self.horizon.plan_joint(&self.pf, &searcher, teammates, rng)
            {
                self.released = true;
                self.destination = Some(horizon_destination(plan.aim, plan.score, uav.pos));
                return;
            }
            self.released = false;
            self.horizon.reset();
            self.destination = Some(horizon_destination(m.pos, m.weight, uav.pos));
            return;
        }
        self.released = false;
        if let Some(plan) = self.horizon.plan_joint(&self.pf, &searcher, teammates, rng) {
            self.destination = Some(horizon_destination(plan.aim, plan.score, uav.pos));
        }
    }

    /// With the horizon search: its look-ahead (steps, step in s).
    pub(crate) fn look_ahead(&self) -> Option<(usize, f64)> {
        (self.search == Search::Horizon)
            .then(|| (self.horizon.steps(), self.horizon.settings().step_s))
    }

    /// With the horizon search: the views this UAV plans after the planning cycle at `t_s`
    /// from `pos`, for its teammates (`crate::team::plans`): the tracked mode, else the
    /// chosen pursuit's path; `None` when the search found no plan.
    pub(crate) fn shared_plan(&self, t_s: f64, pos: DVec2) -> Option<SharedPlan> {
        let (steps, step_s) = self.look_ahead()?;
        let sensor = (self.sensor.fov_radius_m, self.sensor.detection_probability);
        match self.tracked_mode().filter(|_| !self.released) {
            Some(m) => Some(SharedPlan::tracking(
                t_s,
                m.pos,
                m.vel,
                steps as f64 * step_s,
                sensor,
            )),
            None => SharedPlan::pursuit(t_s, pos, self.horizon.path(), step_s, sensor),
        }
    }

    /// Where to steer from `uav` in wind `wind_vel` (see the module docs).
    pub(crate) fn steer(&self, uav: &UavState, limits: &UavLimits, wind_vel: DVec2) -> Steer {
        if self.search == Search::OneCycle {
            return self.steer_one_cycle(uav.pos);
        }
        let fov = self.sensor.fov_radius_m;
        match self.tracked_mode().filter(|_| !self.released) {
            Some(m) if (m.pos - uav.pos).length() <= fov => Steer::Orbit {
                pos: m.pos,
                vel: m.vel,
            },
            Some(m) => Steer::Chase(chase_point(
                uav.pos,
                m.pos,
                m.vel,
                limits.speed_max_m_s,
                wind_vel,
            )),
            None => self.destination.map_or(
                Steer::Orbit {
                    pos: self.estimate.mean,
                    vel: self.estimate.mean_vel,
                },
                |d| Steer::FlyTo(d.pos),
            ),
        }
    }

    /// The paper's steering (see the module docs).
    fn steer_one_cycle(&self, uav_pos: DVec2) -> Steer {
        let orbit = Steer::Orbit {
            pos: self.estimate.mean,
            vel: self.estimate.mean_vel,
        };
        // A wide cloud's mean is no target to orbit (it may lie between two roads): track
        // only a concentrated estimate.
        let concentrated =
            self.estimate.spread_m <= TRACKING_SPREAD_SHARE * self.sensor.fov_radius_m;
        match steering_mode(self.estimate.mean, uav_pos, self.sensor.fov_radius_m) {
            SteeringMode::OrbitDestination if concentrated => orbit,
            _ => self.destination.map_or(orbit, |d| Steer::FlyTo(d.pos)),
        }
    }

    /// The current estimate.
    pub(crate) fn estimate(&self) -> &Estimate {
        &self.estimate
    }

    /// With the horizon search: the weight share of the estimate's mode and the number of
    /// modes holding at least [`REPORTED_MODE_WEIGHT`] of the weight.
    pub(crate) fn mode_report(&self) -> Option<(f64, usize)> {
        if self.search != Search::Horizon {
            return None;
        }
        let est = self.tracked.as_ref().or(self.modes.main())?;
        let count = self
            .modes
            .modes()
            .iter()
            .filter(|m| m.weight >= REPORTED_MODE_WEIGHT)
            .count();
        Some((est.weight, count))
    }

    /// The destination of the last planning cycle.
    pub(crate) fn destination(&self) -> Option<DVec2> {
        self.destination.map(|d| d.pos)
    }

    /// The particles (positions, weights) after this sample's update (for recordings).
    pub(crate) fn cloud(&self) -> (&[DVec2], &[f64]) {
        (self.pf.positions(), self.pf.weights())
    }

    /// The destination candidates of the last planning cycle (for recordings).
    pub(crate) fn candidates(&self) -> &[DVec2] {
        self.planner.candidates()
    }
}

/// The horizon search's destination record: the point flown to, its score, and its
/// distance from the UAV at `uav_pos` (index and kind as for a best-coverage candidate).
fn horizon_destination(pos: DVec2, score: f64, uav_pos: DVec2) -> Destination {
    Destination {
        pos,
        score,
        index: 0,
        distance_m: (pos - uav_pos).length(),
        kind: standoff_predict::DestinationKind::BestCoverage,
    }
}

/// Where a UAV at `uav_pos` flying at `airspeed` in wind `wind_vel` meets a target at
/// `target_pos` moving at `target_vel` (a few fixed-point iterations of the intercept time,
/// at most [`CHASE_LOOKAHEAD_S`] ahead): the point to fly straight to when chasing.
fn chase_point(
    uav_pos: DVec2,
    target_pos: DVec2,
    target_vel: DVec2,
    airspeed: f64,
    wind_vel: DVec2,
) -> DVec2 {
    let mut p = target_pos;
    for _ in 0..4 {
        let d = p - uav_pos;
        let dist = d.length();
        if dist < 1e-9 {
            break;
        }
        let g = ground_speed_along(d / dist, airspeed, wind_vel);
        let t = if g > 0.0 {
            (dist / g).min(CHASE_LOOKAHEAD_S)
        } else {
            CHASE_LOOKAHEAD_S
        };
        p = target_pos + target_vel * t;
    }
    p
}
