//! Validated scenario types: what [`crate::run`] runs, built only by validation.
//!
//! The types here hold checked values in SI units (m, s, rad). They are made by
//! [`crate::parse_scenario`] / [`crate::load_scenario`] from the file format and cannot be
//! built by hand outside this crate (`#[non_exhaustive]`); [`Scenario`] hands them out
//! read-only, so a `Scenario` always satisfies its checks.

use std::path::{Path, PathBuf};
use std::sync::Arc;

use glam::DVec2;
use serde::Serialize;
use standoff_guidance::{InfeasibleOrbit, OrbitDirection, TangentAim, UavLimits, UavState};
use standoff_predict::{ParticlePredictor, SensorModel};
use standoff_targets::{RoadMotion, RoadNetwork};

use crate::keyed::Keyed;
use crate::targets::TargetPrototype;

/// Which guidance law a UAV flies.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum LawKind {
    /// Lyapunov vector field guidance (eq. 3-4), key `lvfg`.
    Lvfg,
    /// Tangent vector field guidance (eq. 5-7), key `tvfg`.
    Tvfg,
    /// The paper's hybrid T+LVFG (section 2.3), key `tlvfg`.
    TangentLyapunov,
    /// T+LVFG with speed control and feasibility handling (issue 9), key `tlvfg-plus`.
    TangentLyapunovPlus,
    /// Baseline: PX4's NPFG loiter about the target (`standoff_guidance::Npfg`), key
    /// `npfg`; nominal airspeed `speed_m_s`, maximum `speed_max_m_s`.
    Npfg,
    /// Baseline: ArduPilot's L1 loiter about the target (`standoff_guidance::L1`), key
    /// `l1`; flies at `speed_m_s`.
    L1,
}

impl Keyed for LawKind {
    const WHAT: &'static str = "law";
    /// In the order the docs list them.
    const ALL: &'static [Self] = &[
        Self::Lvfg,
        Self::Tvfg,
        Self::TangentLyapunov,
        Self::TangentLyapunovPlus,
        Self::Npfg,
        Self::L1,
    ];

    fn key(self) -> &'static str {
        match self {
            Self::Lvfg => "lvfg",
            Self::Tvfg => "tvfg",
            Self::TangentLyapunov => "tlvfg",
            Self::TangentLyapunovPlus => "tlvfg-plus",
            Self::Npfg => "npfg",
            Self::L1 => "l1",
        }
    }
}

impl LawKind {
    /// The scenario-file key of the law: `lvfg`, `tvfg`, `tlvfg`, `tlvfg-plus`, `npfg`,
    /// `l1` (as
    /// [`Keyed::key`], without the trait in scope).
    pub fn key(self) -> &'static str {
        Keyed::key(self)
    }

    /// The law for a scenario-file key, `None` for an unknown key (as [`Keyed::from_key`],
    /// without the trait in scope).
    pub fn from_key(key: &str) -> Option<Self> {
        <Self as Keyed>::from_key(key)
    }

    /// True for the laws that schedule their own airspeed (`tlvfg-plus`, `npfg`); the
    /// others fly the UAV's nominal `speed_m_s`.
    pub fn schedules_airspeed(self) -> bool {
        matches!(self, Self::TangentLyapunovPlus | Self::Npfg)
    }
}

/// A condition that lets a scenario run but makes its result physically doubtful.
///
/// Serialises as its snake-case name (e.g. `"wind_at_or_above_airspeed"`), the form the
/// summary's `flags` lists use.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize)]
#[serde(rename_all = "snake_case")]
#[non_exhaustive]
pub enum Flag {
    /// The standoff radius is below the UAV's minimum turn radius at its nominal speed
    /// (`R < V / turn_rate_limit(V)`): the orbit cannot be flown exactly.
    StandoffRadiusBelowTurnRadius,
    /// The wind speed is at or above the UAV's maximum airspeed: the UAV cannot hold its
    /// position against the wind.
    WindAtOrAboveAirspeed,
    /// Found while running: the law could not fly the requested orbit for some samples and
    /// fell back (tlvfg-plus: adapted radius, station keeping or minimum drift; the summary's
    /// warnings say what it did and for how long).
    OrbitInfeasible,
    /// Found while running: at some sample the obstacle guard had no verified escape from
    /// the no-fly zones (a start or an appearing zone too close, or wind the UAV cannot
    /// fly against), or a flown segment entered an obstacle; the warnings say when.
    ObstacleUnavoidable,
}

impl Flag {
    /// The snake-case name used in summaries.
    pub fn name(self) -> &'static str {
        match self {
            Self::StandoffRadiusBelowTurnRadius => "standoff_radius_below_turn_radius",
            Self::WindAtOrAboveAirspeed => "wind_at_or_above_airspeed",
            Self::OrbitInfeasible => "orbit_infeasible",
            Self::ObstacleUnavoidable => "obstacle_unavoidable",
        }
    }
}

/// `[sim]`: the fixed-increment time advance.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub struct SimSettings {
    /// Sample period (s), > 0.
    pub dt_s: f64,
    /// Number of steps; the run records `steps + 1` samples, `t = k * dt_s`.
    pub steps: u64,
    /// Planning runs every this many steps (>= 1): `planning_cycle_s / dt_s`.
    pub planning_every_steps: u64,
    /// Seed of every random stream of the run.
    pub seed: u64,
    /// The trajectory keeps every this many samples (>= 1; the last sample is always kept).
    pub record_every_steps: u64,
}

impl SimSettings {
    /// Simulated time (s): `steps * dt_s`.
    pub fn duration_s(&self) -> f64 {
        self.steps as f64 * self.dt_s
    }

    /// Number of samples the trajectory keeps: `k = 0, n, 2n, ...` (`n =
    /// record_every_steps`) and the last sample `k = steps`.
    pub fn kept_samples(&self) -> u64 {
        let n = self.record_every_steps.max(1);
        self.steps / n + 1 + u64::from(!self.steps.is_multiple_of(n))
    }
}

/// One UAV of `[[uavs]]`.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub struct UavConfig {
    /// Name (unique within the scenario).
    pub name: String,
    /// Guidance law.
    pub law: LawKind,
    /// Orbit direction about the target.
    pub direction: OrbitDirection,
    /// What `tlvfg-plus` flies when the requested circle cannot be flown (key
    /// `infeasible_orbit`; the default for every other law, which ignores it).
    pub infeasible_orbit: InfeasibleOrbit,
    /// Where `tvfg` and `tlvfg` aim outside the circle (key `tangent_aim`: the paper's
    /// tangent point, or the sample-aware chord midpoint; the default for every other law,
    /// which ignores it).
    pub tangent_aim: TangentAim,
    /// State at t = 0 (heading in rad, speed in m/s).
    pub start: UavState,
    /// Speed and turn limits.
    pub limits: UavLimits,
    /// Standoff (orbit) radius R (m).
    pub standoff_radius_m: f64,
    /// Sensor field-of-view radius on the ground (m).
    pub fov_radius_m: f64,
    /// Probability of detecting the target when it is inside the field of view, in [0, 1].
    pub detection_probability: f64,
    /// Standard deviation of the measured target position per axis (m), >= 0.
    pub measurement_noise_std_m: f64,
    /// With `[team]`: the time this UAV stops flying and talking (s), key `lost_at_s`.
    pub lost_at_s: Option<f64>,
    /// Doubtful conditions found at validation.
    pub flags: Vec<Flag>,
}

/// `[target]`: the ground target's motion model and its parameters (SI units).
#[derive(Debug, Clone)]
#[non_exhaustive]
pub enum TargetSpec {
    /// A target that does not move.
    Stationary {
        /// Position (m).
        pos: DVec2,
    },
    /// Constant velocity.
    ConstantVelocity {
        /// Initial position (m).
        pos: DVec2,
        /// Speed (m/s).
        speed_m_s: f64,
        /// Heading (rad, CCW from east).
        heading_rad: f64,
    },
    /// Nearly constant velocity (white-noise acceleration), speed capped.
    NearlyConstantVelocity {
        /// Initial position (m).
        pos: DVec2,
        /// Initial speed (m/s).
        speed_m_s: f64,
        /// Initial heading (rad).
        heading_rad: f64,
        /// Speed cap (m/s).
        speed_max_m_s: f64,
        /// Acceleration noise per axis ((m/s)/sqrt(s)), as in standoff-targets.
        accel_noise_m_s_per_sqrt_s: f64,
    },
    /// Straight legs between waypoints, one speed per leg; stops at the last point.
    SpeedWaypoints {
        /// Waypoints (m), at least two.
        points: Vec<DVec2>,
        /// Speed on each leg (m/s), one fewer than the points.
        speeds_m_s: Vec<f64>,
    },
    /// Reaches waypoint i at time `times_s[i]`; stops at the last point.
    TimedWaypoints {
        /// Waypoints (m), at least two.
        points: Vec<DVec2>,
        /// Arrival times (s), one per point, increasing.
        times_s: Vec<f64>,
    },
    /// Random motion on a road network.
    Road {
        /// The road network (loaded from `map_path`).
        network: Arc<RoadNetwork>,
        /// The map file, as resolved against the scenario's folder.
        map_path: PathBuf,
        /// Start position (m), snapped to the nearest road.
        start: DVec2,
        /// Speed range, noise and U-turn probability.
        motion: RoadMotion,
    },
}

impl TargetSpec {
    /// The model's scenario-file key (`stationary`, `constant-velocity`, `ncv`,
    /// `speed-waypoints`, `timed-waypoints`, `road`).
    pub fn model_key(&self) -> &'static str {
        self.model().key()
    }

    /// The model of `target.model`.
    pub(crate) fn model(&self) -> TargetModelKind {
        match self {
            Self::Stationary { .. } => TargetModelKind::Stationary,
            Self::ConstantVelocity { .. } => TargetModelKind::ConstantVelocity,
            Self::NearlyConstantVelocity { .. } => TargetModelKind::Ncv,
            Self::SpeedWaypoints { .. } => TargetModelKind::SpeedWaypoints,
            Self::TimedWaypoints { .. } => TargetModelKind::TimedWaypoints,
            Self::Road { .. } => TargetModelKind::Road,
        }
    }

    /// The position at t = 0 (m) as given (a road start before snapping).
    pub fn initial_pos(&self) -> DVec2 {
        match self {
            Self::Stationary { pos }
            | Self::ConstantVelocity { pos, .. }
            | Self::NearlyConstantVelocity { pos, .. } => *pos,
            Self::SpeedWaypoints { points, .. } | Self::TimedWaypoints { points, .. } => {
                points.first().copied().unwrap_or(DVec2::ZERO)
            }
            Self::Road { start, .. } => *start,
        }
    }

    /// The road network, for a road target.
    pub fn road_network(&self) -> Option<&Arc<RoadNetwork>> {
        match self {
            Self::Road { network, .. } => Some(network),
            _ => None,
        }
    }
}

/// The value of `target.model`: which [`TargetSpec`] a file describes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum TargetModelKind {
    Stationary,
    ConstantVelocity,
    Ncv,
    SpeedWaypoints,
    TimedWaypoints,
    Road,
}

impl Keyed for TargetModelKind {
    const WHAT: &'static str = "target model";
    const ALL: &'static [Self] = &[
        Self::Stationary,
        Self::ConstantVelocity,
        Self::Ncv,
        Self::SpeedWaypoints,
        Self::TimedWaypoints,
        Self::Road,
    ];

    fn key(self) -> &'static str {
        match self {
            Self::Stationary => "stationary",
            Self::ConstantVelocity => "constant-velocity",
            Self::Ncv => "ncv",
            Self::SpeedWaypoints => "speed-waypoints",
            Self::TimedWaypoints => "timed-waypoints",
            Self::Road => "road",
        }
    }
}

/// The target as validation checked it: its description and the model built from it.
#[derive(Debug, Clone)]
pub(crate) struct Target {
    /// What the file says, in SI units.
    pub(crate) spec: TargetSpec,
    /// The model the targets crate built from `spec`, started afresh by every run.
    pub(crate) model: TargetPrototype,
}

/// How the particles of a [`PredictorSettings`] move.
#[derive(Debug, Clone, Copy, PartialEq)]
#[non_exhaustive]
pub enum ParticleMotion {
    /// On the target's road network with the target's own road motion model.
    Road,
    /// Nearly constant velocity in free space.
    FreeSpace {
        /// Acceleration noise per axis ((m/s)/sqrt(s)).
        accel_noise_m_s_per_sqrt_s: f64,
        /// Speed cap (m/s).
        speed_max_m_s: f64,
    },
}

/// `[predictor]`: particle prediction of the target and the destination choice (paper
/// section 3), one predictor per UAV.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub struct PredictorSettings {
    /// Number of particles N.
    pub particles: usize,
    /// Destination candidates M per planning cycle.
    pub candidates: usize,
    /// Resample when the effective sample size is below this share of N, in [0, 1].
    pub resample_threshold: f64,
    /// Detections farther than this many noise standard deviations from every particle
    /// re-initialise the cloud around the measurement.
    pub gate_sigmas: f64,
    /// Standard deviation of the initial target position per axis (m).
    pub initial_position_std_m: f64,
    /// Standard deviation of the initial target velocity per axis (m/s, free space only).
    pub initial_velocity_std_m_s: f64,
    /// Particle motion.
    pub motion: ParticleMotion,
    /// The manoeuvres that bound the reachable region of the candidates.
    pub reachable_model: standoff_predict::ReachableModel,
    /// How a UAV that does not see the target chooses where to fly.
    pub search: Search,
    /// How far ahead the horizon search compares plans (s).
    pub search_horizon_s: f64,
}

/// `[predictor] search`: how a UAV that does not see the target chooses where to fly.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[non_exhaustive]
pub enum Search {
    /// Pursuits of the cloud's branches compared over `search_horizon_s`, committing to one
    /// (standoff-predict's `HorizonSearch`); the UAV orbits or chases the cloud's heaviest
    /// mode, never the mean of several. Key `horizon`, the default.
    #[default]
    Horizon,
    /// The paper's choice, one planning cycle ahead (eq. 17-20), and the cloud's mean as
    /// the estimate, as in figure 14. Key `one-cycle`.
    OneCycle,
}

/// `[predictor]` as validation checked it: the settings and what the predict crate built
/// from them.
#[derive(Debug, Clone)]
pub(crate) struct Prediction {
    /// The settings as given.
    pub(crate) settings: PredictorSettings,
    /// The particles the predict crate accepted, drawn about the target's start; every run
    /// restarts them from the run's target state (`ParticlePredictor::restarted`). Shared:
    /// a clone of the scenario (one per sweep run) copies no particles.
    pub(crate) particles: Arc<ParticlePredictor>,
    /// Each UAV's sensor, in UAV order.
    pub(crate) sensors: Vec<SensorModel>,
}

/// `[[obstacles]]` and `[avoidance]`: the no-fly zones and how the UAVs plan around them
/// (paper section 4, standoff-obstacles).
#[derive(Debug, Clone)]
#[non_exhaustive]
pub struct ObstacleSettings {
    /// Every obstacle with its appearance time.
    pub field: standoff_obstacles::ObstacleField,
    /// The path planner (exact tangent graph by default, or the paper's MEO search).
    pub planner: standoff_obstacles::Planner,
    /// Inflation of the obstacles' bounding circles before planning (m); `None`: each UAV's
    /// [`standoff_obstacles::safety_margin_m`] at its maximum speed and turn limit, plus
    /// [`standoff_obstacles::wind_margin_m`] for the scenario's wind.
    pub safety_margin_m: Option<f64>,
}

impl ObstacleSettings {
    /// The inflation used for `uav` with sample period `dt_s` in a wind of
    /// `wind_speed_m_s` (m).
    pub fn margin_for(&self, uav: &UavConfig, dt_s: f64, wind_speed_m_s: f64) -> f64 {
        self.safety_margin_m.unwrap_or_else(|| {
            let v = uav.limits.speed_max_m_s;
            let w = uav.limits.turn_rate_limit_rad_s(v);
            standoff_obstacles::safety_margin_m(v, w, dt_s)
                + standoff_obstacles::wind_margin_m(wind_speed_m_s, w)
        })
    }
}

/// `[metrics]`.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub struct MetricsSettings {
    /// Start of the steady-state window (s); the window runs to the end.
    pub steady_state_from_s: f64,
    /// Orbit tolerance (m): the orbit is reached at the first sample with `|r - R| <=` this.
    pub orbit_tolerance_m: f64,
}

/// A validated scenario, ready for [`crate::run`]: besides the settings it holds the target
/// model, the particles and the sensors that the constructors of standoff-targets and
/// standoff-predict accepted at validation, so a run has nothing left that could fail.
#[derive(Debug, Clone)]
pub struct Scenario {
    /// Scenario name (the file's `name`, default the file stem).
    pub name: String,
    /// Warnings found at validation (physically doubtful but runnable input), one sentence
    /// each, naming the key. The CLI prints them on stderr; the summary repeats them.
    pub warnings: Vec<String>,
    pub(crate) description: Option<String>,
    pub(crate) source: PathBuf,
    pub(crate) sim: SimSettings,
    pub(crate) wind_vel: DVec2,
    pub(crate) uavs: Vec<UavConfig>,
    pub(crate) target: Target,
    pub(crate) metrics: MetricsSettings,
    pub(crate) predictor: Option<Prediction>,
    pub(crate) obstacles: Option<ObstacleSettings>,
    pub(crate) conditions: Option<crate::conditions::Conditions>,
    pub(crate) team: Option<crate::team::TeamSettings>,
    pub(crate) sweep: Option<toml::Table>,
}

impl Scenario {
    /// The scenario file this was read from (as the caller named it).
    pub fn source(&self) -> &Path {
        &self.source
    }

    /// The file's `description`, if any.
    pub fn description(&self) -> Option<&str> {
        self.description.as_deref()
    }

    /// Time step, duration, planning cycle and seed.
    pub fn sim(&self) -> &SimSettings {
        &self.sim
    }

    /// The constant wind velocity (m/s, world frame: the direction the air moves toward).
    pub fn wind_vel(&self) -> DVec2 {
        self.wind_vel
    }

    /// The UAVs, in file order (at least one).
    pub fn uavs(&self) -> &[UavConfig] {
        &self.uavs
    }

    /// The target model.
    pub fn target(&self) -> &TargetSpec {
        &self.target.spec
    }

    /// Metric settings.
    pub fn metrics(&self) -> &MetricsSettings {
        &self.metrics
    }

    /// The particle predictor settings, if the scenario has `[predictor]`.
    pub fn predictor(&self) -> Option<&PredictorSettings> {
        self.predictor.as_ref().map(|p| &p.settings)
    }

    /// The obstacles and avoidance settings, if the scenario has `[[obstacles]]`.
    pub fn obstacles(&self) -> Option<&ObstacleSettings> {
        self.obstacles.as_ref()
    }

    /// The real conditions of `[conditions]` (roll lag, wind estimate, turbulence, target
    /// sensor), if the file has the section.
    pub fn conditions(&self) -> Option<&crate::conditions::Conditions> {
        self.conditions.as_ref()
    }

    /// The team of `[team]`, if the file has the section.
    pub fn team(&self) -> Option<&crate::team::TeamSettings> {
        self.team.as_ref()
    }

    /// The raw `[sweep]` table (for `standoff sweep`), if the file has one.
    pub fn sweep(&self) -> Option<&toml::Table> {
        self.sweep.as_ref()
    }

    /// The same scenario with another seed (every seed is valid).
    pub fn with_seed(mut self, seed: u64) -> Self {
        self.sim.seed = seed;
        self
    }

    /// All flags of all UAVs, sorted, without repeats.
    pub fn flags(&self) -> Vec<Flag> {
        let mut flags: Vec<Flag> = self.uavs.iter().flat_map(|u| u.flags.clone()).collect();
        flags.sort();
        flags.dedup();
        flags
    }
}
