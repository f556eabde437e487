//! A target moving in a straight line at constant speed.

use glam::DVec2;
use rand_pcg::Pcg64;
use standoff_geometry::heading_vec;

use crate::model::usable_dt;
use crate::{TargetError, TargetModel, TargetState, validate};

/// A target with constant velocity (paper section 5, figure 13: 5 m/s at pi/10, or 12 m/s
/// due east, from the origin).
///
/// Each step is the paper's eq. 12, `m_t = m'_t + dt V_t cos beta`, `n_t = n'_t + dt V_t sin beta`
/// (heading `beta`). The position is computed from the elapsed time, `pos0 + t * vel`, not
/// accumulated, so it does not drift with many small steps.
///
/// ```
/// use glam::DVec2;
/// use rand::SeedableRng;
/// use standoff_targets::{ConstantVelocity, TargetModel};
///
/// let mut target = ConstantVelocity::new(DVec2::ZERO, 12.0, 0.0)?; // 12 m/s due east
/// let mut rng = rand_pcg::Pcg64::seed_from_u64(1);
/// for _ in 0..10 {
///     target.advance(1.0, &mut rng);
/// }
/// assert!((target.state().pos - DVec2::new(120.0, 0.0)).length() < 1e-9);
/// # Ok::<(), standoff_targets::TargetError>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct ConstantVelocity {
    start_pos: DVec2,
    vel: DVec2,
    elapsed_s: f64,
}

impl ConstantVelocity {
    /// A target starting at `pos` (m) with `speed_m_s` along `heading_rad` (counter-clockwise
    /// from east). A speed of zero gives a stationary target.
    ///
    /// # Errors
    /// [`TargetError::NonFinitePoint`] for a non-finite `pos`;
    /// [`TargetError::InvalidParameter`] for a negative or non-finite `speed_m_s` or a
    /// non-finite `heading_rad`.
    pub fn new(pos: DVec2, speed_m_s: f64, heading_rad: f64) -> Result<Self, TargetError> {
        let start_pos = validate::point(|| "pos".into(), pos)?;
        let speed = validate::non_negative("speed_m_s", speed_m_s)?;
        let heading = validate::finite("heading_rad", heading_rad)?;
        Ok(Self {
            start_pos,
            vel: speed * heading_vec(heading),
            elapsed_s: 0.0,
        })
    }

    /// Time since construction, s.
    pub fn elapsed_s(&self) -> f64 {
        self.elapsed_s
    }
}

impl TargetModel for ConstantVelocity {
    fn state(&self) -> TargetState {
        TargetState {
            pos: self.start_pos + self.elapsed_s * self.vel,
            vel: self.vel,
        }
    }

    /// Steps that would carry the position beyond the range of `f64` are ignored.
    fn advance(&mut self, dt_s: f64, _rng: &mut Pcg64) {
        let next_s = self.elapsed_s + dt_s;
        if usable_dt(dt_s) && (self.start_pos + next_s * self.vel).is_finite() {
            self.elapsed_s = next_s;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_abs_diff_eq;
    use rand::SeedableRng;
    use std::f64::consts::PI;

    #[test]
    fn moves_along_heading() {
        let mut t = ConstantVelocity::new(DVec2::new(1.0, 1.0), 5.0, PI / 10.0).unwrap();
        let mut rng = Pcg64::seed_from_u64(0);
        for _ in 0..20 {
            t.advance(0.5, &mut rng);
        }
        let expected =
            DVec2::new(1.0, 1.0) + 50.0 * DVec2::new((PI / 10.0).cos(), (PI / 10.0).sin());
        assert_abs_diff_eq!(t.state().pos.x, expected.x, epsilon = 1e-9);
        assert_abs_diff_eq!(t.state().pos.y, expected.y, epsilon = 1e-9);
        assert_abs_diff_eq!(t.state().vel.length(), 5.0, epsilon = 1e-12);
    }

    #[test]
    fn ignores_unusable_steps() {
        let mut t = ConstantVelocity::new(DVec2::ZERO, 5.0, 0.0).unwrap();
        let mut rng = Pcg64::seed_from_u64(0);
        t.advance(-1.0, &mut rng);
        t.advance(f64::NAN, &mut rng);
        t.advance(f64::INFINITY, &mut rng);
        assert_eq!(t.state().pos, DVec2::ZERO);
    }

    #[test]
    fn rejects_bad_parameters() {
        for speed in [-1.0, f64::NAN, f64::INFINITY] {
            let err = ConstantVelocity::new(DVec2::ZERO, speed, 0.0).unwrap_err();
            assert!(err.to_string().contains("speed_m_s"), "{err}");
        }
        let err = ConstantVelocity::new(DVec2::ZERO, 1.0, f64::NAN).unwrap_err();
        assert!(err.to_string().contains("heading_rad"), "{err}");
    }
}
