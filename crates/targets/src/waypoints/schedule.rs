//! Private piecewise-linear schedule shared by the waypoint models.

use glam::DVec2;

use crate::TargetState;

/// Waypoints with non-decreasing arrival times (equal times: an instantaneous segment).
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Schedule {
    points: Vec<DVec2>,
    times_s: Vec<f64>,
}

impl Schedule {
    /// Caller guarantees: `points.len() == times_s.len() >= 2`, everything finite, times
    /// non-decreasing.
    pub(crate) fn new(points: Vec<DVec2>, times_s: Vec<f64>) -> Self {
        debug_assert!(points.len() == times_s.len() && points.len() >= 2);
        Self { points, times_s }
    }

    pub(crate) fn points(&self) -> &[DVec2] {
        &self.points
    }

    pub(crate) fn times_s(&self) -> &[f64] {
        &self.times_s
    }

    /// State at time `t_s`: before the first time (or NaN) the target waits at the first
    /// point, from the last time on it stands at the last point; on `[t_i, t_i+1)` it moves
    /// from point `i` to point `i+1` at constant velocity.
    pub(crate) fn state_at(&self, t_s: f64) -> TargetState {
        let n = self.points.len();
        let first = self.times_s[0];
        let last = self.times_s[n - 1];
        if t_s.is_nan() || t_s < first {
            return TargetState {
                pos: self.points[0],
                vel: DVec2::ZERO,
            };
        }
        if t_s >= last {
            return TargetState {
                pos: self.points[n - 1],
                vel: DVec2::ZERO,
            };
        }
        // Segment i: the last i with times[i] <= t (instantaneous segments are skipped).
        let i = self.times_s.partition_point(|&ti| ti <= t_s) - 1;
        let (t0, t1) = (self.times_s[i], self.times_s[i + 1]);
        let (p0, p1) = (self.points[i], self.points[i + 1]);
        let duration = t1 - t0;
        let vel = (p1 - p0) / duration;
        TargetState {
            pos: p0 + (t_s - t0) * vel,
            vel,
        }
    }
}

/// Elapsed time as a Neumaier-compensated sum of steps, so that many small steps add up to
/// the exact total to within one rounding.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub(crate) struct Clock {
    sum: f64,
    compensation: f64,
}

impl Clock {
    /// Adds a step; a step that would overflow `f64` is ignored (the schedule has long
    /// ended by then).
    pub(crate) fn add(&mut self, dt_s: f64) {
        let t = self.sum + dt_s;
        if !t.is_finite() {
            return;
        }
        if self.sum.abs() >= dt_s.abs() {
            self.compensation += (self.sum - t) + dt_s;
        } else {
            self.compensation += (dt_s - t) + self.sum;
        }
        self.sum = t;
    }

    pub(crate) fn now_s(&self) -> f64 {
        self.sum + self.compensation
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_abs_diff_eq;

    #[test]
    fn clock_sums_tenths_exactly() {
        let mut c = Clock::default();
        let mut naive = 0.0;
        for _ in 0..100_000 {
            c.add(0.1);
            naive += 0.1;
        }
        assert_abs_diff_eq!(c.now_s(), 10_000.0, epsilon = 1e-12);
        // The plain sum is measurably off, which is why the clock exists.
        assert!((naive - 10_000.0_f64).abs() > 1e-9);
    }

    #[test]
    fn instantaneous_segment_is_skipped() {
        let s = Schedule::new(
            vec![DVec2::ZERO, DVec2::X, DVec2::new(1.0, 1.0)],
            vec![0.0, 1.0, 1.0],
        );
        assert_eq!(s.state_at(1.0).pos, DVec2::new(1.0, 1.0));
        assert_eq!(s.state_at(0.5).pos, DVec2::new(0.5, 0.0));
        assert_eq!(s.state_at(f64::NAN).pos, DVec2::ZERO);
    }
}
