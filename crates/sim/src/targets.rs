//! The target model of a [`TargetSpec`], built once by validation with the constructors of
//! standoff-targets and started afresh by every run.

use rand::SeedableRng;
use rand_pcg::Pcg64;
use standoff_targets::{
    ConstantVelocity, NcvParams, NearlyConstantVelocity, RoadWalker, SpeedWaypoints, Stationary,
    TargetError, TargetModel, TargetState, TimedWaypoints,
};

use crate::scenario::TargetSpec;

/// A checked target model: one of the models of standoff-targets, as its constructor
/// accepted it.
#[derive(Debug, Clone)]
pub(crate) enum TargetPrototype {
    Stationary(Stationary),
    ConstantVelocity(ConstantVelocity),
    Ncv(NearlyConstantVelocity),
    SpeedWaypoints(SpeedWaypoints),
    TimedWaypoints(TimedWaypoints),
    /// Built with a stream of seed 0: [`Self::start`] draws its direction and base speed
    /// again from the run's stream.
    Road(RoadWalker),
}

impl TargetPrototype {
    /// The model of `spec`, or the targets crate's error for parameters it refuses.
    pub(crate) fn new(spec: &TargetSpec) -> Result<Self, TargetError> {
        Ok(match spec {
            TargetSpec::Stationary { pos } => Self::Stationary(Stationary::new(*pos)?),
            TargetSpec::ConstantVelocity {
                pos,
                speed_m_s,
                heading_rad,
            } => Self::ConstantVelocity(ConstantVelocity::new(*pos, *speed_m_s, *heading_rad)?),
            TargetSpec::NearlyConstantVelocity {
                pos,
                speed_m_s,
                heading_rad,
                speed_max_m_s,
                accel_noise_m_s_per_sqrt_s,
            } => Self::Ncv(NearlyConstantVelocity::new(NcvParams {
                pos: *pos,
                speed_m_s: *speed_m_s,
                heading_rad: *heading_rad,
                speed_max_m_s: *speed_max_m_s,
                accel_noise_m_s_per_sqrt_s: *accel_noise_m_s_per_sqrt_s,
            })?),
            TargetSpec::SpeedWaypoints { points, speeds_m_s } => {
                Self::SpeedWaypoints(SpeedWaypoints::new(points.clone(), speeds_m_s.clone())?)
            }
            TargetSpec::TimedWaypoints { points, times_s } => {
                Self::TimedWaypoints(TimedWaypoints::new(points.clone(), times_s.clone())?)
            }
            TargetSpec::Road {
                network,
                start,
                motion,
                ..
            } => Self::Road(RoadWalker::new(
                network.clone(),
                *start,
                *motion,
                &mut Pcg64::seed_from_u64(0),
            )?),
        })
    }

    /// The model at t = 0 for a run whose target stream is `rng`: a copy of this one, the
    /// road walker's direction and base speed drawn from `rng` (the only model that draws
    /// at construction).
    pub(crate) fn start(&self, rng: &mut Pcg64) -> Box<dyn TargetModel> {
        match self {
            Self::Stationary(m) => Box::new(m.clone()),
            Self::ConstantVelocity(m) => Box::new(m.clone()),
            Self::Ncv(m) => Box::new(m.clone()),
            Self::SpeedWaypoints(m) => Box::new(m.clone()),
            Self::TimedWaypoints(m) => Box::new(m.clone()),
            Self::Road(m) => Box::new(m.restarted(rng)),
        }
    }

    /// The state at t = 0 of this model (for a road target: in the direction and at the
    /// speed of the prototype's own draw).
    pub(crate) fn state(&self) -> TargetState {
        match self {
            Self::Stationary(m) => m.state(),
            Self::ConstantVelocity(m) => m.state(),
            Self::Ncv(m) => m.state(),
            Self::SpeedWaypoints(m) => m.state(),
            Self::TimedWaypoints(m) => m.state(),
            Self::Road(m) => m.state(),
        }
    }
}
