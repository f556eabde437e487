//! Particle motion models: nearly-constant-velocity particles in free space, and the road
//! model of `standoff_targets` (section 3.3.1) reused for road particles.

use glam::DVec2;
use rand::Rng;
use rand_distr::StandardNormal;
use rand_pcg::Pcg64;
use standoff_targets::NcvParams;

use crate::error::{PredictError, non_negative};

/// Free-space particle motion: the nearly-constant-velocity model of
/// `standoff_targets::NearlyConstantVelocity`, step for step.
///
/// Each step of `dt` draws `a ~ N(0, q / dt)` per axis (`q = accel_noise^2`), sets
/// `v1 = v0 + a dt` scaled back to `speed_max_m_s` if faster, and moves by
/// `dt (v0 + v1) / 2`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FreeSpaceMotion {
    /// Acceleration noise per axis, (m/s)/sqrt(s).
    pub accel_noise_m_s_per_sqrt_s: f64,
    /// Speed limit, m/s.
    pub speed_max_m_s: f64,
}

impl FreeSpaceMotion {
    /// A validated model.
    ///
    /// # Errors
    /// [`PredictError::Negative`] for a negative or non-finite noise or speed limit.
    pub fn new(accel_noise_m_s_per_sqrt_s: f64, speed_max_m_s: f64) -> Result<Self, PredictError> {
        Ok(Self {
            accel_noise_m_s_per_sqrt_s: non_negative(
                "accel_noise_m_s_per_sqrt_s",
                accel_noise_m_s_per_sqrt_s,
            )?,
            speed_max_m_s: non_negative("speed_max_m_s", speed_max_m_s)?,
        })
    }

    /// The motion of a `standoff_targets` NCV target (its noise and speed limit).
    ///
    /// # Errors
    /// As [`FreeSpaceMotion::new`].
    pub fn from_ncv(params: &NcvParams) -> Result<Self, PredictError> {
        Self::new(params.accel_noise_m_s_per_sqrt_s, params.speed_max_m_s)
    }

    /// Moves one particle by `dt_s` (assumed finite and positive).
    #[inline]
    pub(crate) fn step(
        &self,
        pos: &mut DVec2,
        vel: &mut DVec2,
        dt_s: f64,
        noise_std: f64,
        rng: &mut Pcg64,
    ) {
        let v0 = *vel;
        let mut v1 = if noise_std > 0.0 {
            let ax: f64 = rng.sample(StandardNormal);
            let ay: f64 = rng.sample(StandardNormal);
            v0 + (dt_s * noise_std) * DVec2::new(ax, ay)
        } else {
            v0
        };
        let speed2 = v1.length_squared();
        let max = self.speed_max_m_s;
        if !speed2.is_finite() {
            v1 = v0;
        } else if speed2 > max * max {
            v1 *= max / speed2.sqrt();
        }
        *pos += (0.5 * dt_s) * (v0 + v1);
        *vel = v1;
    }

    /// Per-axis standard deviation of the acceleration for a step of `dt_s`.
    pub(crate) fn accel_std(&self, dt_s: f64) -> f64 {
        self.accel_noise_m_s_per_sqrt_s / dt_s.sqrt()
    }

    /// Scales `vel` back onto the speed limit if faster.
    pub(crate) fn clamp_speed(&self, vel: DVec2) -> DVec2 {
        let s = vel.length();
        if s > self.speed_max_m_s && s.is_finite() {
            vel * (self.speed_max_m_s / s)
        } else if s.is_finite() {
            vel
        } else {
            DVec2::ZERO
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_abs_diff_eq;
    use rand::SeedableRng;
    use standoff_targets::{NearlyConstantVelocity, TargetModel};

    #[test]
    fn particle_follows_the_target_model_draw_for_draw() {
        // Same seed, same draws: a particle started at the target's state must track the
        // target exactly.
        let params = NcvParams::paper_figure_11();
        let mut target = NearlyConstantVelocity::new(params).unwrap();
        let motion = FreeSpaceMotion::from_ncv(&params).unwrap();
        let (mut pos, mut vel) = (target.state().pos, target.state().vel);
        let mut rng_t = Pcg64::seed_from_u64(9);
        let mut rng_p = Pcg64::seed_from_u64(9);
        for _ in 0..200 {
            target.advance(0.5, &mut rng_t);
            motion.step(&mut pos, &mut vel, 0.5, motion.accel_std(0.5), &mut rng_p);
            assert_abs_diff_eq!(pos.x, target.state().pos.x, epsilon = 1e-9);
            assert_abs_diff_eq!(pos.y, target.state().pos.y, epsilon = 1e-9);
            assert_abs_diff_eq!(vel.x, target.state().vel.x, epsilon = 1e-12);
        }
    }

    #[test]
    fn speed_limit_holds() {
        let motion = FreeSpaceMotion::new(5.0, 3.0).unwrap();
        let mut rng = Pcg64::seed_from_u64(1);
        let (mut pos, mut vel) = (DVec2::ZERO, DVec2::new(2.0, 0.0));
        for _ in 0..500 {
            motion.step(&mut pos, &mut vel, 1.0, motion.accel_std(1.0), &mut rng);
            assert!(vel.length() <= 3.0 + 1e-12);
        }
        assert_eq!(
            motion.clamp_speed(DVec2::new(0.0, 6.0)),
            DVec2::new(0.0, 3.0)
        );
        assert!(FreeSpaceMotion::new(-1.0, 3.0).is_err());
        assert!(FreeSpaceMotion::new(1.0, f64::NAN).is_err());
    }
}
