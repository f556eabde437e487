//! Speed-based waypoints: one constant speed per polyline segment.

use glam::DVec2;
use rand_pcg::Pcg64;

use super::schedule::{Clock, Schedule};
use super::timed::checked_points;
use crate::model::usable_dt;
use crate::{TargetError, TargetModel, TargetState};

/// A target driving a polyline with one constant speed per segment, starting at the first
/// point at time 0 and stopping at the last (paper section 5, figure 11 lower left).
///
/// The paper lists seven speeds (10, 8, 7, 2, 15, 12, 14 m/s) for its five segments; this
/// crate uses the first five, one per segment in order, and its
/// [`crate::paper::FIGURE_11_SPEEDS_M_S`] holds exactly those five. The constructor demands
/// exactly one speed per segment.
///
/// A segment of zero length (a repeated point) takes no time.
///
/// ```
/// use glam::DVec2;
/// use standoff_targets::SpeedWaypoints;
///
/// let points = [DVec2::ZERO, DVec2::new(100.0, 0.0), DVec2::new(100.0, 50.0)];
/// let target = SpeedWaypoints::new(points, [10.0, 5.0])?;
/// assert_eq!(target.arrival_times_s(), &[0.0, 10.0, 20.0]);
/// assert_eq!(target.state_at(15.0).pos, DVec2::new(100.0, 25.0));
/// # Ok::<(), standoff_targets::TargetError>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct SpeedWaypoints {
    schedule: Schedule,
    speeds_m_s: Vec<f64>,
    clock: Clock,
}

impl SpeedWaypoints {
    /// Polyline `points` (m) driven at `speeds_m_s[i]` on the segment from point `i` to
    /// point `i + 1`.
    ///
    /// # Errors
    /// [`TargetError::TooFewWaypoints`] for fewer than two points;
    /// [`TargetError::NonFinitePoint`] for a non-finite point;
    /// [`TargetError::LengthMismatch`] unless there is exactly one speed per segment;
    /// [`TargetError::InvalidListValue`] for a speed that is not finite and positive.
    pub fn new(
        points: impl Into<Vec<DVec2>>,
        speeds_m_s: impl Into<Vec<f64>>,
    ) -> Result<Self, TargetError> {
        let points = checked_points(points.into())?;
        let speeds_m_s = speeds_m_s.into();
        if speeds_m_s.len() != points.len() - 1 {
            return Err(TargetError::LengthMismatch {
                name: "speeds_m_s",
                expected: points.len() - 1,
                found: speeds_m_s.len(),
                why: "one speed per segment between consecutive waypoints",
            });
        }
        let mut times_s = Vec::with_capacity(points.len());
        times_s.push(0.0);
        let mut t = 0.0;
        for (index, (&v, pair)) in speeds_m_s.iter().zip(points.windows(2)).enumerate() {
            if !(v.is_finite() && v > 0.0) {
                return Err(TargetError::InvalidListValue {
                    name: "speeds_m_s",
                    index,
                    value: v,
                    reason: "segment speeds must be finite and > 0",
                });
            }
            t += pair[0].distance(pair[1]) / v;
            times_s.push(t);
        }
        if !t.is_finite() {
            return Err(TargetError::InvalidParameter {
                name: "total travel time (s)",
                value: t,
                reason: "the waypoints are too far apart or the speeds too small",
            });
        }
        Ok(Self {
            schedule: Schedule::new(points, times_s),
            speeds_m_s,
            clock: Clock::default(),
        })
    }

    /// The state at time `t_s` (s since construction), independent of the stepping; from the
    /// last arrival time on, the target stands at the last point with zero velocity.
    pub fn state_at(&self, t_s: f64) -> TargetState {
        self.schedule.state_at(t_s)
    }

    /// When the target reaches each waypoint, s (the first is 0).
    pub fn arrival_times_s(&self) -> &[f64] {
        self.schedule.times_s()
    }

    /// The waypoints, m.
    pub fn points(&self) -> &[DVec2] {
        self.schedule.points()
    }

    /// The segment speeds, m/s.
    pub fn speeds_m_s(&self) -> &[f64] {
        &self.speeds_m_s
    }

    /// Time since construction, s.
    pub fn elapsed_s(&self) -> f64 {
        self.clock.now_s()
    }
}

impl TargetModel for SpeedWaypoints {
    fn state(&self) -> TargetState {
        self.schedule.state_at(self.clock.now_s())
    }

    fn advance(&mut self, dt_s: f64, _rng: &mut Pcg64) {
        if usable_dt(dt_s) {
            self.clock.add(dt_s);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_abs_diff_eq;

    #[test]
    fn speed_on_each_segment() {
        let pts = [DVec2::ZERO, DVec2::new(30.0, 40.0), DVec2::new(30.0, 0.0)];
        let t = SpeedWaypoints::new(pts, [5.0, 8.0]).unwrap();
        assert_abs_diff_eq!(t.arrival_times_s()[1], 10.0, epsilon = 1e-12);
        assert_abs_diff_eq!(t.arrival_times_s()[2], 15.0, epsilon = 1e-12);
        assert_abs_diff_eq!(t.state_at(3.0).vel.length(), 5.0, epsilon = 1e-12);
        assert_abs_diff_eq!(t.state_at(12.0).vel.length(), 8.0, epsilon = 1e-12);
    }

    #[test]
    fn rejects_bad_speeds() {
        let pts = [DVec2::ZERO, DVec2::X, DVec2::Y];
        for bad in [[1.0, -1.0], [1.0, 0.0], [f64::NAN, 1.0]] {
            assert!(matches!(
                SpeedWaypoints::new(pts, bad),
                Err(TargetError::InvalidListValue { .. })
            ));
        }
        assert!(matches!(
            SpeedWaypoints::new(pts, [1.0, 2.0, 3.0]),
            Err(TargetError::LengthMismatch { .. })
        ));
    }
}
