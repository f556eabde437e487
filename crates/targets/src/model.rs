//! The target state and the trait every target motion model implements.

use glam::DVec2;
use rand_pcg::Pcg64;

/// Position and velocity of a ground target in the local east-north frame.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct TargetState {
    /// Position, m (east = x, north = y).
    pub pos: DVec2,
    /// Ground velocity, m/s.
    pub vel: DVec2,
}

/// A ground target moving in the plane.
///
/// `state` reads the current position and velocity; `advance` moves the target by one time
/// step. Every model is deterministic: the same construction, the same sequence of `dt_s` and
/// the same `rng` seed give the same trajectory. Deterministic models never touch `rng`.
///
/// `advance` with `dt_s <= 0`, NaN or infinite `dt_s` leaves the target unchanged (time does
/// not run backwards), for every model; so does a step so large that the position would
/// leave the range of `f64`. The state is always finite.
pub trait TargetModel: Send + Sync + std::fmt::Debug {
    /// Current position and velocity.
    fn state(&self) -> TargetState;

    /// Moves the target forward by `dt_s` seconds, drawing any randomness from `rng`.
    fn advance(&mut self, dt_s: f64, rng: &mut Pcg64);
}

/// Whether `dt_s` is a usable forward time step (finite and > 0).
pub(crate) fn usable_dt(dt_s: f64) -> bool {
    dt_s.is_finite() && dt_s > 0.0
}
