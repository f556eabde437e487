//! Building the target model of a [`TargetSpec`] with the constructors of standoff-targets.

use rand_pcg::Pcg64;
use standoff_targets::{
    ConstantVelocity, NcvParams, NearlyConstantVelocity, RoadWalker, SpeedWaypoints, Stationary,
    TargetError, TargetModel, TimedWaypoints,
};

use crate::scenario::TargetSpec;

/// The target model for `spec`; `rng` is used only by models that draw at construction
/// (the road walker's first speed and direction).
pub(crate) fn build_target(
    spec: &TargetSpec,
    rng: &mut Pcg64,
) -> Result<Box<dyn TargetModel>, TargetError> {
    Ok(match spec {
        TargetSpec::Stationary { pos } => Box::new(Stationary::new(*pos)?),
        TargetSpec::ConstantVelocity {
            pos,
            speed_m_s,
            heading_rad,
        } => Box::new(ConstantVelocity::new(*pos, *speed_m_s, *heading_rad)?),
        TargetSpec::NearlyConstantVelocity {
            pos,
            speed_m_s,
            heading_rad,
            speed_max_m_s,
            accel_noise_m_s_per_sqrt_s,
        } => Box::new(NearlyConstantVelocity::new(NcvParams {
            pos: *pos,
            speed_m_s: *speed_m_s,
            heading_rad: *heading_rad,
            speed_max_m_s: *speed_max_m_s,
            accel_noise_m_s_per_sqrt_s: *accel_noise_m_s_per_sqrt_s,
        })?),
        TargetSpec::SpeedWaypoints { points, speeds_m_s } => {
            Box::new(SpeedWaypoints::new(points.clone(), speeds_m_s.clone())?)
        }
        TargetSpec::TimedWaypoints { points, times_s } => {
            Box::new(TimedWaypoints::new(points.clone(), times_s.clone())?)
        }
        TargetSpec::Road {
            network,
            start,
            motion,
            ..
        } => Box::new(RoadWalker::new(network.clone(), *start, *motion, rng)?),
    })
}
