//! Time-based waypoints: waypoint `i` is reached at time `t_i`.

use glam::DVec2;
use rand_pcg::Pcg64;

use super::schedule::{Clock, Schedule};
use crate::model::usable_dt;
use crate::{TargetError, TargetModel, TargetState, validate};

/// A target that reaches waypoint `i` at time `t_i` (s since construction), moves at constant
/// speed in between, and stops at the last waypoint (paper section 5, figure 11 lower right:
/// see [`crate::paper`]).
///
/// If `t_0 > 0` the target waits at the first waypoint until `t_0`. Two consecutive equal
/// points make it pause there between their times.
///
/// ```
/// use glam::DVec2;
/// use rand::SeedableRng;
/// use standoff_targets::{TargetModel, TimedWaypoints};
///
/// let points = [DVec2::ZERO, DVec2::new(100.0, 0.0), DVec2::new(100.0, 50.0)];
/// let mut target = TimedWaypoints::new(points, [0.0, 10.0, 20.0])?;
/// let mut rng = rand_pcg::Pcg64::seed_from_u64(0);
/// for _ in 0..10 {
///     target.advance(1.0, &mut rng);
/// }
/// assert_eq!(target.state().pos, DVec2::new(100.0, 0.0));
/// assert_eq!(target.state().vel, DVec2::new(0.0, 5.0)); // now on the 50 m, 10 s segment
/// # Ok::<(), standoff_targets::TargetError>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct TimedWaypoints {
    schedule: Schedule,
    clock: Clock,
}

impl TimedWaypoints {
    /// Waypoints `points` (m) reached at `times_s` (s).
    ///
    /// # Errors
    /// [`TargetError::TooFewWaypoints`] for fewer than two points;
    /// [`TargetError::NonFinitePoint`] for a non-finite point;
    /// [`TargetError::LengthMismatch`] unless there is one time per point;
    /// [`TargetError::InvalidListValue`] for a negative or non-finite time;
    /// [`TargetError::TimesNotIncreasing`] unless the times increase strictly.
    pub fn new(
        points: impl Into<Vec<DVec2>>,
        times_s: impl Into<Vec<f64>>,
    ) -> Result<Self, TargetError> {
        let points = checked_points(points.into())?;
        let times_s = times_s.into();
        if times_s.len() != points.len() {
            return Err(TargetError::LengthMismatch {
                name: "times_s",
                expected: points.len(),
                found: times_s.len(),
                why: "one time per waypoint",
            });
        }
        for (index, &t) in times_s.iter().enumerate() {
            if !(t.is_finite() && t >= 0.0) {
                return Err(TargetError::InvalidListValue {
                    name: "times_s",
                    index,
                    value: t,
                    reason: "waypoint times must be finite and >= 0",
                });
            }
            if index > 0 && t <= times_s[index - 1] {
                return Err(TargetError::TimesNotIncreasing {
                    index,
                    value: t,
                    previous: times_s[index - 1],
                });
            }
        }
        Ok(Self {
            schedule: Schedule::new(points, times_s),
            clock: Clock::default(),
        })
    }

    /// The state at time `t_s` (s since construction), independent of the stepping.
    /// Before the first time the target waits at the first point; from the last time on it
    /// stands at the last point with zero velocity. NaN gives the first point.
    pub fn state_at(&self, t_s: f64) -> TargetState {
        self.schedule.state_at(t_s)
    }

    /// Time since construction, s.
    pub fn elapsed_s(&self) -> f64 {
        self.clock.now_s()
    }

    /// The waypoints, m.
    pub fn points(&self) -> &[DVec2] {
        self.schedule.points()
    }

    /// The arrival times, s.
    pub fn times_s(&self) -> &[f64] {
        self.schedule.times_s()
    }
}

impl TargetModel for TimedWaypoints {
    fn state(&self) -> TargetState {
        self.schedule.state_at(self.clock.now_s())
    }

    fn advance(&mut self, dt_s: f64, _rng: &mut Pcg64) {
        if usable_dt(dt_s) {
            self.clock.add(dt_s);
        }
    }
}

/// At least two points, all finite.
pub(super) fn checked_points(points: Vec<DVec2>) -> Result<Vec<DVec2>, TargetError> {
    if points.len() < 2 {
        return Err(TargetError::TooFewWaypoints {
            count: points.len(),
        });
    }
    for (i, &p) in points.iter().enumerate() {
        validate::point(|| format!("waypoint {i}"), p)?;
    }
    Ok(points)
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_abs_diff_eq;

    #[test]
    fn waits_before_first_time() {
        let t = TimedWaypoints::new([DVec2::ZERO, DVec2::X * 10.0], [5.0, 10.0]).unwrap();
        assert_eq!(t.state_at(2.0).pos, DVec2::ZERO);
        assert_eq!(t.state_at(2.0).vel, DVec2::ZERO);
        assert_abs_diff_eq!(t.state_at(7.5).pos.x, 5.0, epsilon = 1e-12);
        assert_eq!(t.state_at(100.0).pos, DVec2::X * 10.0);
        assert_eq!(t.state_at(100.0).vel, DVec2::ZERO);
    }

    #[test]
    fn rejects_bad_times() {
        let pts = [DVec2::ZERO, DVec2::X, DVec2::Y];
        assert!(matches!(
            TimedWaypoints::new(pts, [0.0, 1.0]),
            Err(TargetError::LengthMismatch { .. })
        ));
        assert!(matches!(
            TimedWaypoints::new(pts, [0.0, 2.0, 2.0]),
            Err(TargetError::TimesNotIncreasing { index: 2, .. })
        ));
        assert!(matches!(
            TimedWaypoints::new(pts, [-1.0, 2.0, 3.0]),
            Err(TargetError::InvalidListValue { index: 0, .. })
        ));
    }
}
