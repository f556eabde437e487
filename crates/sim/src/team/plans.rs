//! Joint destinations (`team.destinations = "joint"`, eq. J1-J2): the planned views the
//! members share over the link, and what each member knows of its teammates' plans.
//!
//! A member's plan is where its field of view will be centred over the horizon search's
//! look-ahead: the path of its chosen pursuit, or, while it tracks a mode of its cloud,
//! that mode extrapolated at its velocity (its orbit keeps the mode in view). It travels
//! with the member's report, as [`PLAN_KNOTS`] points evenly spaced in time from when it was
//! planned; the receiver reads it at its own look-ahead times, interpolating between the
//! points and extrapolating past the last at the last segment's velocity. A receiver uses
//! only the plan of the newest report that reached it: the plan its sender had when it sent
//! that report (the link's loss and latency apply to plans as to phases).

use std::collections::VecDeque;

use glam::DVec2;
use standoff_predict::TeammateView;

/// Points of a shared plan (the first at the planning time, then evenly to the horizon).
pub(crate) const PLAN_KNOTS: usize = 8;

/// A member's planned views over the look-ahead.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct SharedPlan {
    /// When it was planned (s).
    pub t0_s: f64,
    /// Time between two points (s), > 0.
    pub knot_s: f64,
    /// Centre of the view at `t0_s + q knot_s` (m).
    pub centres: [DVec2; PLAN_KNOTS],
    /// The member's field-of-view radius (m) and detection probability.
    pub fov_radius_m: f64,
    pub detection_probability: f64,
}

impl SharedPlan {
    /// The plan of a pursuit planned at `t0_s` from `start`: `path[k]` is the position at
    /// `t0_s + (k + 1) step_s`.
    pub fn pursuit(
        t0_s: f64,
        start: DVec2,
        path: &[DVec2],
        step_s: f64,
        sensor: (f64, f64),
    ) -> Option<Self> {
        if path.is_empty() || !step_s.is_finite() || step_s <= 0.0 {
            return None;
        }
        let span_s = path.len() as f64 * step_s;
        let knot_s = span_s / (PLAN_KNOTS - 1) as f64;
        let at = |t: f64| {
            // Position along start, path[0], path[1], ... at `t` s after `t0_s`.
            let x = t / step_s;
            let q = (x.floor() as usize).min(path.len() - 1);
            let a = if q == 0 { start } else { path[q - 1] };
            let b = path[q];
            a.lerp(b, (x - q as f64).clamp(0.0, 1.0))
        };
        Some(Self {
            t0_s,
            knot_s,
            centres: core::array::from_fn(|q| at(q as f64 * knot_s)),
            fov_radius_m: sensor.0,
            detection_probability: sensor.1,
        })
    }

    /// The plan of a member tracking a mode at `pos` moving at `vel`, planned at `t0_s` over
    /// `span_s`.
    pub fn tracking(t0_s: f64, pos: DVec2, vel: DVec2, span_s: f64, sensor: (f64, f64)) -> Self {
        let knot_s = (span_s / (PLAN_KNOTS - 1) as f64).max(1e-3);
        Self {
            t0_s,
            knot_s,
            centres: core::array::from_fn(|q| pos + vel * (q as f64 * knot_s)),
            fov_radius_m: sensor.0,
            detection_probability: sensor.1,
        }
    }

    /// The view's centre at `t_s` (m): the first point before `t0_s`, interpolated between
    /// points, extrapolated past the last at the last segment's velocity.
    pub fn at(&self, t_s: f64) -> DVec2 {
        let x = ((t_s - self.t0_s) / self.knot_s).max(0.0);
        let q = (x.floor() as usize).min(PLAN_KNOTS - 2);
        let (a, b) = (self.centres[q], self.centres[q + 1]);
        a + (b - a) * (x - q as f64)
    }
}

/// Every member's plans as sent, for the receivers to read the plan of the report they
/// hold; and the teammates' views handed to a planning member (reused buffers).
#[derive(Debug, Clone)]
pub(crate) struct PlanBoard {
    /// Per member: (sent at, plan), oldest first, kept for `keep_s`.
    sent: Vec<VecDeque<(f64, Option<SharedPlan>)>>,
    keep_s: f64,
    /// Scratch: the teammates' view centres, teammate-major, and their sensors.
    centres: Vec<DVec2>,
    sensors: Vec<(f64, f64)>,
}

/// Slack for matching a report's send time (s).
const TIME_EPS_S: f64 = 1e-9;

impl PlanBoard {
    /// The board of `n` members whose reports are dropped after `keep_s` (the link's
    /// latency plus its timeout plus a message period is enough).
    pub fn new(n: usize, keep_s: f64) -> Self {
        Self {
            sent: vec![VecDeque::new(); n],
            keep_s,
            centres: Vec::new(),
            sensors: Vec::new(),
        }
    }

    /// Member `i`'s plan at `t_s` (what its report of `t_s` carries, if it sends one).
    pub fn record(&mut self, i: usize, t_s: f64, plan: Option<SharedPlan>) {
        let q = &mut self.sent[i];
        while q.front().is_some_and(|&(t, _)| t < t_s - self.keep_s) {
            q.pop_front();
        }
        q.push_back((t_s, plan));
    }

    /// The plan member `j` had when it sent at `sent_s`.
    fn plan(&self, j: usize, sent_s: f64) -> Option<SharedPlan> {
        self.sent[j]
            .iter()
            .rev()
            .find(|(t, _)| (t - sent_s).abs() <= TIME_EPS_S)
            .and_then(|&(_, p)| p)
    }

    /// The views of `teammates` (member, send time of the newest report of it received), at
    /// the look-ahead times `t_s + (k + 1) step_s`, `k < steps`.
    pub fn views(
        &mut self,
        teammates: impl Iterator<Item = (usize, f64)>,
        t_s: f64,
        steps: usize,
        step_s: f64,
    ) -> Vec<TeammateView<'_>> {
        self.centres.clear();
        self.sensors.clear();
        for (j, sent_s) in teammates {
            if let Some(p) = self.plan(j, sent_s) {
                self.centres
                    .extend((0..steps).map(|k| p.at(t_s + (k + 1) as f64 * step_s)));
                self.sensors.push((p.fov_radius_m, p.detection_probability));
            }
        }
        self.centres
            .chunks_exact(steps.max(1))
            .zip(&self.sensors)
            .map(
                |(centres, &(fov_radius_m, detection_probability))| TeammateView {
                    centres,
                    fov_radius_m,
                    detection_probability,
                },
            )
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_pursuit_is_read_back_at_its_own_steps_and_extrapolated_past_its_end() {
        let start = DVec2::new(0.0, 0.0);
        let path: Vec<DVec2> = (1..=7).map(|k| DVec2::new(30.0 * k as f64, 0.0)).collect();
        let p = SharedPlan::pursuit(10.0, start, &path, 3.0, (50.0, 0.7)).unwrap();
        for (k, &want) in path.iter().enumerate() {
            let got = p.at(10.0 + (k + 1) as f64 * 3.0);
            assert!((got - want).length() < 1e-9, "{k}: {got} {want}");
        }
        assert!((p.at(5.0) - start).length() < 1e-12);
        // 2 s past the end at the last segment's 10 m/s.
        assert!((p.at(33.0) - DVec2::new(230.0, 0.0)).length() < 1e-9);
    }

    #[test]
    fn a_tracked_mode_is_extrapolated_at_its_velocity() {
        let vel = DVec2::new(3.0, -4.0);
        let p = SharedPlan::tracking(2.0, DVec2::new(1.0, 1.0), vel, 21.0, (50.0, 1.0));
        for t in [2.0, 7.5, 23.0, 30.0] {
            let want = DVec2::new(1.0, 1.0) + vel * (t - 2.0);
            assert!((p.at(t) - want).length() < 1e-9, "{t}");
        }
    }

    #[test]
    fn the_board_gives_the_plan_of_the_report_held_and_forgets_old_ones() {
        let mut board = PlanBoard::new(2, 5.0);
        let plan =
            |x: f64| SharedPlan::tracking(0.0, DVec2::new(x, 0.0), DVec2::ZERO, 21.0, (50.0, 1.0));
        for t in 0..10 {
            board.record(0, t as f64, Some(plan(t as f64)));
        }
        let views = board.views([(0, 7.0)].into_iter(), 9.0, 3, 3.0);
        assert_eq!(views.len(), 1);
        assert_eq!(views[0].centres, &[DVec2::new(7.0, 0.0); 3][..]);
        // Sent at 2 s: older than 5 s at 9 s, forgotten.
        assert!(board.views([(0, 2.0)].into_iter(), 9.0, 3, 3.0).is_empty());
    }
}
