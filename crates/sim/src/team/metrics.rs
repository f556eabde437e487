//! The team's summary: phase lock, phase error, separation, joint views, messages, losses.

use serde::Serialize;

use super::link::LinkCounts;

/// Gaps within this of the wanted spacing count as locked (deg).
pub const LOCK_TOLERANCE_DEG: f64 = 5.0;

/// A member lost during the run.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[non_exhaustive]
pub struct TeamLoss {
    /// The lost UAV's name.
    pub uav: String,
    /// When it stopped flying (s).
    pub lost_at_s: f64,
    /// When a teammate first dropped it after its silence (s), null if none did.
    pub noticed_at_s: Option<f64>,
    /// The first time after the loss from which every gap of the remaining members stays
    /// within 5 deg of the wanted spacing until the end (s), null if never.
    pub respaced_at_s: Option<f64>,
}

/// The `team` object of the summary (`docs/scenario-format.md`).
#[derive(Debug, Clone, PartialEq, Serialize)]
#[non_exhaustive]
pub struct TeamSummary {
    /// The coordination law's key.
    pub coordination: String,
    /// The first time from which every gap stays within 5 deg of the wanted spacing until
    /// the end (s), null if never.
    pub phase_lock_time_s: Option<f64>,
    /// RMS of the gap errors over the steady-state window (deg), null if it holds no
    /// sample with two members.
    pub phase_error_rms_deg: Option<f64>,
    /// Largest gap error in the steady-state window (deg).
    pub phase_error_max_deg: Option<f64>,
    /// The smallest distance between two members still flying, over every step (m).
    pub min_separation_m: Option<f64>,
    /// Share of samples with the target in the view of at least one member.
    pub team_fov_fraction: f64,
    /// Share of samples with the target in the views of two or more members.
    pub multi_view_fraction: f64,
    /// Message copies sent (one per listener).
    pub messages_sent: u64,
    /// Copies lost.
    pub messages_lost: u64,
    /// Copies that arrived more than one message period after they were sent.
    pub messages_late: u64,
    /// Samples at which a member gave way to another (summed over members).
    pub give_way_samples: u64,
    /// Members lost during the run.
    pub losses: Vec<TeamLoss>,
}

/// Accumulates the team metrics sample by sample.
#[derive(Debug, Clone)]
pub(crate) struct TeamMetricsAcc {
    steady_from_s: f64,
    /// The last sample time at which some gap was off by more than the tolerance.
    last_unlocked_s: Option<f64>,
    /// The first sample time after `last_unlocked_s`.
    first_after_unlocked_s: Option<f64>,
    sq_sum: f64,
    count: u64,
    max_deg: f64,
    min_sep_m: f64,
    samples: u64,
    in_one: u64,
    in_two: u64,
    give_way: u64,
}

impl TeamMetricsAcc {
    /// Steady-state window from `steady_from_s`.
    pub fn new(steady_from_s: f64) -> Self {
        Self {
            steady_from_s,
            last_unlocked_s: None,
            first_after_unlocked_s: None,
            sq_sum: 0.0,
            count: 0,
            max_deg: 0.0,
            min_sep_m: f64::INFINITY,
            samples: 0,
            in_one: 0,
            in_two: 0,
            give_way: 0,
        }
    }

    /// One sample: the gap errors of the members flying (rad), how many have the target in
    /// view, and how many gave way.
    pub fn sample(&mut self, t_s: f64, gap_errors_rad: &[f64], in_view: usize, gave_way: usize) {
        let worst_deg = gap_errors_rad
            .iter()
            .map(|e| e.abs().to_degrees())
            .fold(0.0, f64::max);
        let locked = gap_errors_rad.is_empty() || worst_deg <= LOCK_TOLERANCE_DEG;
        if !locked {
            self.last_unlocked_s = Some(t_s);
            self.first_after_unlocked_s = None;
        } else if self.first_after_unlocked_s.is_none() {
            self.first_after_unlocked_s = Some(t_s);
        }
        if t_s >= self.steady_from_s && !gap_errors_rad.is_empty() {
            for e in gap_errors_rad {
                let d = e.to_degrees();
                self.sq_sum += d * d;
                self.count += 1;
            }
            self.max_deg = self.max_deg.max(worst_deg);
        }
        self.samples += 1;
        self.in_one += u64::from(in_view >= 1);
        self.in_two += u64::from(in_view >= 2);
        self.give_way += gave_way as u64;
    }

    /// A distance between two members during a step (m).
    pub fn separation(&mut self, d_m: f64) {
        if d_m.is_finite() {
            self.min_sep_m = self.min_sep_m.min(d_m);
        }
    }

    /// The smallest distance between two members so far (m; infinite before any).
    pub fn min_separation_m(&self) -> f64 {
        self.min_sep_m
    }

    /// The first time from which the team stays locked to the end, if it is locked at the
    /// end.
    pub fn lock_time_s(&self) -> Option<f64> {
        self.first_after_unlocked_s
    }

    /// The summary.
    pub fn finish(
        &self,
        coordination: &str,
        counts: LinkCounts,
        losses: Vec<TeamLoss>,
    ) -> TeamSummary {
        let share = |n: u64| {
            if self.samples > 0 {
                n as f64 / self.samples as f64
            } else {
                0.0
            }
        };
        let rms = (self.count > 0).then(|| (self.sq_sum / self.count as f64).sqrt());
        TeamSummary {
            coordination: coordination.to_owned(),
            phase_lock_time_s: self.lock_time_s(),
            phase_error_rms_deg: rms.filter(|v| v.is_finite()),
            phase_error_max_deg: (self.count > 0).then_some(self.max_deg),
            min_separation_m: self.min_sep_m.is_finite().then_some(self.min_sep_m),
            team_fov_fraction: share(self.in_one),
            multi_view_fraction: share(self.in_two),
            messages_sent: counts.sent,
            messages_lost: counts.lost,
            messages_late: counts.late,
            give_way_samples: self.give_way,
            losses,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn lock_time_is_the_start_of_the_last_locked_stretch() {
        let mut acc = TeamMetricsAcc::new(5.0);
        let big = 10f64.to_radians();
        let small = 1f64.to_radians();
        for (t, e) in [
            (0.0, big),
            (1.0, small),
            (2.0, big),
            (3.0, small),
            (4.0, small),
        ] {
            acc.sample(t, &[e, -e], 1, 0);
        }
        assert_eq!(acc.lock_time_s(), Some(3.0));
        acc.sample(5.0, &[big], 2, 1);
        assert_eq!(acc.lock_time_s(), None);
        let s = acc.finish("phase", LinkCounts::default(), vec![]);
        assert_relative_eq!(s.phase_error_rms_deg.unwrap(), 10.0, epsilon = 1e-9);
        assert_relative_eq!(s.multi_view_fraction, 1.0 / 6.0, epsilon = 1e-12);
        assert_eq!(s.give_way_samples, 1);
        assert_eq!(s.min_separation_m, None);
    }
}
