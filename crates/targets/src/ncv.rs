//! Nearly constant velocity: white-noise acceleration with a speed limit.

use glam::DVec2;
use rand::Rng;
use rand_distr::StandardNormal;
use rand_pcg::Pcg64;
use standoff_geometry::heading_vec;

use crate::model::usable_dt;
use crate::{TargetError, TargetModel, TargetState, validate};

/// Parameters of [`NearlyConstantVelocity`].
///
/// The paper's "kinematic model" (section 5, figure 11): from (200, 100) m at 5 m/s and
/// -45 deg, maximum speed 12 m/s, "state process noise standard deviation 0.1"; see
/// [`NcvParams::paper_figure_11`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NcvParams {
    /// Initial position, m.
    pub pos: DVec2,
    /// Initial speed, m/s (`0 <= speed_m_s <= speed_max_m_s`).
    pub speed_m_s: f64,
    /// Initial heading, rad, counter-clockwise from east.
    pub heading_rad: f64,
    /// Speed limit, m/s: the velocity is scaled back onto this speed whenever the noise
    /// pushes it above.
    pub speed_max_m_s: f64,
    /// Acceleration noise per axis, in (m/s)/sqrt(s): after time `t` without clamping each
    /// velocity component has wandered with standard deviation `accel_noise * sqrt(t)`,
    /// whatever the step. At `dt = 1 s` (the paper's sampling period) this is exactly a
    /// per-step acceleration standard deviation in m/s², which is how this crate reads the
    /// paper's "0.1".
    pub accel_noise_m_s_per_sqrt_s: f64,
}

impl NcvParams {
    /// The paper's kinematic target of figure 11: (200, 100) m, 5 m/s at -45 deg, maximum
    /// 12 m/s, noise 0.1.
    pub fn paper_figure_11() -> Self {
        Self {
            pos: DVec2::new(200.0, 100.0),
            speed_m_s: 5.0,
            heading_rad: (-45.0_f64).to_radians(),
            speed_max_m_s: 12.0,
            accel_noise_m_s_per_sqrt_s: 0.1,
        }
    }
}

/// A target with nearly constant velocity (NCV, the paper's "kinematic model").
///
/// Each step of length `dt` draws an acceleration `a ~ N(0, q/dt)` per axis
/// (`q = accel_noise²`), held constant over the step (piecewise-constant white-noise
/// acceleration). The velocity becomes `v1 = v0 + a dt`, scaled back to `speed_max_m_s` if
/// faster, and the position moves by the trapezoid `dt (v0 + v1) / 2`, which is exact for a
/// constant acceleration. So the velocity is a random walk with variance `q t` per axis,
/// independent of the step, and neither the velocity nor the mean velocity over a step ever
/// exceeds the maximum. (Position variance per step is `q dt³/4`, against `q dt³/3` for
/// continuous white noise: the difference is irrelevant at the paper's `dt = 1 s`.)
///
/// ```
/// use rand::SeedableRng;
/// use standoff_targets::{NcvParams, NearlyConstantVelocity, TargetModel};
///
/// let mut target = NearlyConstantVelocity::new(NcvParams::paper_figure_11())?;
/// let mut rng = rand_pcg::Pcg64::seed_from_u64(7);
/// for _ in 0..600 {
///     target.advance(1.0, &mut rng);
///     assert!(target.state().vel.length() <= 12.0 + 1e-9);
/// }
/// # Ok::<(), standoff_targets::TargetError>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct NearlyConstantVelocity {
    params: NcvParams,
    pos: DVec2,
    vel: DVec2,
}

impl NearlyConstantVelocity {
    /// A nearly-constant-velocity target from validated parameters.
    ///
    /// # Errors
    /// [`TargetError::NonFinitePoint`] for a non-finite `pos`;
    /// [`TargetError::InvalidParameter`] for a negative or non-finite speed, maximum speed or
    /// noise, or a non-finite heading; [`TargetError::SpeedAboveMax`] if the initial speed
    /// exceeds the maximum.
    pub fn new(params: NcvParams) -> Result<Self, TargetError> {
        let pos = validate::point(|| "pos".into(), params.pos)?;
        let speed = validate::non_negative("speed_m_s", params.speed_m_s)?;
        let heading = validate::finite("heading_rad", params.heading_rad)?;
        let max = validate::non_negative("speed_max_m_s", params.speed_max_m_s)?;
        validate::non_negative(
            "accel_noise_m_s_per_sqrt_s",
            params.accel_noise_m_s_per_sqrt_s,
        )?;
        if speed > max {
            return Err(TargetError::SpeedAboveMax { speed, max });
        }
        Ok(Self {
            params,
            pos,
            vel: speed * heading_vec(heading),
        })
    }

    /// The parameters the model was built from.
    pub fn params(&self) -> &NcvParams {
        &self.params
    }
}

impl TargetModel for NearlyConstantVelocity {
    fn state(&self) -> TargetState {
        TargetState {
            pos: self.pos,
            vel: self.vel,
        }
    }

    fn advance(&mut self, dt_s: f64, rng: &mut Pcg64) {
        if !usable_dt(dt_s) {
            return;
        }
        let noise = self.params.accel_noise_m_s_per_sqrt_s;
        let accel = if noise > 0.0 {
            let std = noise / dt_s.sqrt();
            let ax: f64 = rng.sample(StandardNormal);
            let ay: f64 = rng.sample(StandardNormal);
            std * DVec2::new(ax, ay)
        } else {
            DVec2::ZERO
        };
        let v0 = self.vel;
        let mut v1 = v0 + dt_s * accel;
        let max = self.params.speed_max_m_s;
        let speed = v1.length();
        if !speed.is_finite() {
            // Only reachable with absurd steps (e.g. dt of 1e-300): keep the old velocity.
            v1 = v0;
        } else if speed > max {
            v1 *= max / speed;
        }
        let pos = self.pos + 0.5 * dt_s * (v0 + v1);
        // A step that would carry the position beyond the range of f64 is ignored.
        if pos.is_finite() {
            self.pos = pos;
            self.vel = v1;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_abs_diff_eq;
    use rand::SeedableRng;

    fn params() -> NcvParams {
        NcvParams::paper_figure_11()
    }

    #[test]
    fn without_noise_is_constant_velocity() {
        let mut t = NearlyConstantVelocity::new(NcvParams {
            accel_noise_m_s_per_sqrt_s: 0.0,
            ..params()
        })
        .unwrap();
        let mut rng = Pcg64::seed_from_u64(3);
        for _ in 0..10 {
            t.advance(1.0, &mut rng);
        }
        let expected = DVec2::new(200.0, 100.0) + 50.0 * DVec2::new(1.0, -1.0).normalize();
        assert_abs_diff_eq!(t.state().pos.x, expected.x, epsilon = 1e-9);
        assert_abs_diff_eq!(t.state().pos.y, expected.y, epsilon = 1e-9);
    }

    #[test]
    fn velocity_variance_grows_like_q_t_whatever_the_step() {
        // Large noise, no clamping in practice (speed limit far away), 2000 runs.
        let q_std = 0.5;
        for dt in [1.0, 0.25] {
            let steps = (10.0 / dt) as usize;
            let n = 2000;
            let mut sum_sq = 0.0;
            for seed in 0..n {
                let mut t = NearlyConstantVelocity::new(NcvParams {
                    speed_m_s: 0.0,
                    speed_max_m_s: 1e6,
                    accel_noise_m_s_per_sqrt_s: q_std,
                    ..params()
                })
                .unwrap();
                let mut rng = Pcg64::seed_from_u64(seed);
                for _ in 0..steps {
                    t.advance(dt, &mut rng);
                }
                sum_sq += t.state().vel.x.powi(2);
            }
            // E[vx²] = q t = 0.25 * 10 = 2.5; the sample variance of n normals has relative
            // standard deviation sqrt(2/n) = 3.2 %: allow 4 sigma.
            let var = sum_sq / n as f64;
            assert_abs_diff_eq!(var, 2.5, epsilon = 2.5 * 4.0 * (2.0 / n as f64).sqrt());
        }
    }

    #[test]
    fn rejects_bad_parameters() {
        let bad = [
            NcvParams {
                speed_m_s: -1.0,
                ..params()
            },
            NcvParams {
                speed_m_s: f64::NAN,
                ..params()
            },
            NcvParams {
                speed_max_m_s: -1.0,
                ..params()
            },
            NcvParams {
                accel_noise_m_s_per_sqrt_s: -0.1,
                ..params()
            },
            NcvParams {
                accel_noise_m_s_per_sqrt_s: f64::NAN,
                ..params()
            },
            NcvParams {
                heading_rad: f64::INFINITY,
                ..params()
            },
            NcvParams {
                speed_m_s: 13.0,
                ..params()
            },
        ];
        for p in bad {
            assert!(NearlyConstantVelocity::new(p).is_err(), "{p:?}");
        }
    }
}
