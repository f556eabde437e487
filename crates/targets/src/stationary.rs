//! A target that does not move.

use glam::DVec2;
use rand_pcg::Pcg64;

use crate::{TargetError, TargetModel, TargetState, validate};

/// A stationary target (paper section 5, the wind cases of figure 12).
///
/// Its velocity is always zero and `advance` never changes it.
///
/// ```
/// use glam::DVec2;
/// use rand::SeedableRng;
/// use standoff_targets::{Stationary, TargetModel};
///
/// let mut target = Stationary::new(DVec2::new(10.0, -5.0))?;
/// target.advance(1.0, &mut rand_pcg::Pcg64::seed_from_u64(1));
/// assert_eq!(target.state().pos, DVec2::new(10.0, -5.0));
/// assert_eq!(target.state().vel, DVec2::ZERO);
/// # Ok::<(), standoff_targets::TargetError>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Stationary {
    pos: DVec2,
}

impl Stationary {
    /// A target standing at `pos` (m).
    ///
    /// # Errors
    /// [`TargetError::NonFinitePoint`] if `pos` has a NaN or infinite coordinate.
    pub fn new(pos: DVec2) -> Result<Self, TargetError> {
        Ok(Self {
            pos: validate::point(|| "pos".into(), pos)?,
        })
    }
}

impl TargetModel for Stationary {
    fn state(&self) -> TargetState {
        TargetState {
            pos: self.pos,
            vel: DVec2::ZERO,
        }
    }

    fn advance(&mut self, _dt_s: f64, _rng: &mut Pcg64) {}
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;

    #[test]
    fn stays_put() {
        let mut t = Stationary::new(DVec2::new(1.0, 2.0)).unwrap();
        let mut rng = Pcg64::seed_from_u64(0);
        for _ in 0..10 {
            t.advance(0.5, &mut rng);
        }
        assert_eq!(t.state().pos, DVec2::new(1.0, 2.0));
        assert_eq!(t.state().vel, DVec2::ZERO);
    }

    #[test]
    fn rejects_nan_position() {
        assert!(matches!(
            Stationary::new(DVec2::new(f64::NAN, 0.0)),
            Err(TargetError::NonFinitePoint { .. })
        ));
    }
}
