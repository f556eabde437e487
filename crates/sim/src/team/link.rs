//! The team's communication link: periodic broadcasts, seeded per-copy loss, a fixed
//! latency, timeouts, and who listens to whom.
//!
//! Each member still flying sends its report every message period (at samples). Each copy
//! to a listener is lost with the loss probability, drawn from the link's own random
//! stream in a fixed order (receivers in scenario order, then their neighbours in ring
//! order), so a run is reproducible whatever the thread count. A copy arrives `latency_s`
//! after it was sent; a listener keeps the newest report of each neighbour and merges the
//! sender's list of members it knows to be lost. A neighbour silent for longer than the
//! timeout is dropped for good.

use std::collections::VecDeque;

use glam::DVec2;
use rand::Rng;
use rand_pcg::Pcg64;

use super::settings::{LinkSettings, Neighbours};

/// Slack for comparing sample times with send and arrival times (s).
const TIME_EPS_S: f64 = 1e-9;

/// A member's look at the target with `[predictor]`: where it looked from, and the measured
/// position if it detected the target.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Look {
    /// The looker's position (m).
    pub from: DVec2,
    /// The measured target position (m), `None` for a miss.
    pub seen: Option<DVec2>,
}

/// What a member tells the others about itself.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Report {
    /// When it was sent (s).
    pub t_s: f64,
    /// Phase about the sender's reference in the direction of flight (rad, eq. T1).
    pub phase_rad: f64,
    /// Angular rate about the reference (rad/s).
    pub phase_rate_rad_s: f64,
    /// Position (m).
    pub pos: DVec2,
    /// The members the sender knows to be lost (bit `i` for member `i`).
    pub lost: u64,
    /// With `[predictor]`: its latest look.
    pub look: Option<Look>,
}

impl Report {
    /// The reported phase extrapolated to `t_s` at the reported rate (rad).
    pub fn phase_at(&self, t_s: f64) -> f64 {
        self.phase_rad + self.phase_rate_rad_s * (t_s - self.t_s)
    }
}

/// Counts of message copies over a run.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub(crate) struct LinkCounts {
    /// Copies sent (one per listener).
    pub sent: u64,
    /// Copies lost.
    pub lost: u64,
    /// Copies that arrived more than one message period after they were sent.
    pub late: u64,
}

/// One member's side of the link.
#[derive(Debug, Clone)]
struct Member {
    /// Copies on their way to this member: the batch they were sent in (its sequence
    /// number) and the sender, in the order sent (arrival order: the latency is fixed).
    inbox: VecDeque<(u64, usize)>,
    /// The newest report of each member (indexed by sender).
    last: Vec<Option<Report>>,
    /// Members this one knows to be lost (bit per member).
    lost: u64,
    /// When it sends next (s).
    next_send_s: f64,
    /// Whom it listens to, recomputed when `lost` changes.
    listens: Vec<usize>,
}

/// The reports sent at one sample, broadcast once: every copy of them arrives at the same
/// time (the latency is fixed), so listeners' inboxes hold indices into it.
#[derive(Debug, Clone)]
struct Batch {
    /// When its copies arrive (s).
    arrival_s: f64,
    /// The report of each member that sent (indexed by sender).
    reports: Vec<Option<Report>>,
}

/// The link of a team of `n <= 64` members.
#[derive(Debug, Clone)]
pub(crate) struct Link {
    settings: LinkSettings,
    neighbours: Neighbours,
    rng: Pcg64,
    members: Vec<Member>,
    /// Batches on their way, oldest first; the first has sequence number `first_batch`.
    batches: VecDeque<Batch>,
    first_batch: u64,
    /// Batches delivered, kept for reuse (no allocation per sample once the link runs).
    spare: Vec<Batch>,
    counts: LinkCounts,
    /// When some member first dropped each member (s).
    noticed_s: Vec<Option<f64>>,
    /// Looks delivered at this exchange: (receiver, look), in delivery order.
    looks: Vec<(usize, Look)>,
}

impl Link {
    /// The link of `n` members (at most 64) with its own random stream `rng`.
    pub fn new(settings: LinkSettings, neighbours: Neighbours, n: usize, rng: Pcg64) -> Self {
        let members = (0..n)
            .map(|i| Member {
                inbox: VecDeque::new(),
                last: vec![None; n],
                lost: 0,
                next_send_s: 0.0,
                listens: listens(i, n, 0, neighbours),
            })
            .collect();
        Self {
            settings,
            neighbours,
            rng,
            members,
            batches: VecDeque::new(),
            first_batch: 0,
            spare: Vec::new(),
            counts: LinkCounts::default(),
            noticed_s: vec![None; n],
            looks: Vec::new(),
        }
    }

    /// One sample at `t_s`: members whose `reports[i]` is `Some` (still flying) send if their
    /// period is up, copies are lost or queued, copies due by now arrive, and silent
    /// neighbours are dropped. `reports[i] = None` marks a member that no longer flies, for
    /// good: what is on its way to it is dropped.
    ///
    /// O(n) with [`Neighbours::Ring`]: each report is stored once per sample (a batch) and
    /// each copy is a sender's index in its listener's inbox.
    pub fn exchange(&mut self, t_s: f64, reports: &[Option<Report>]) {
        let n = self.members.len();
        let flies = |i: usize| reports.get(i).is_some_and(Option::is_some);
        let mut batch = self.spare.pop().unwrap_or_else(|| Batch {
            arrival_s: 0.0,
            reports: Vec::with_capacity(n),
        });
        batch.arrival_s = t_s + self.settings.latency_s;
        batch.reports.clear();
        let mut any = false;
        for (i, m) in self.members.iter_mut().enumerate() {
            let mut sent = None;
            if let Some(Some(r)) = reports.get(i)
                && t_s + TIME_EPS_S >= m.next_send_s
            {
                sent = Some(Report { lost: m.lost, ..*r });
                any = true;
                while m.next_send_s <= t_s + TIME_EPS_S {
                    m.next_send_s += self.settings.message_period_s;
                }
            }
            batch.reports.push(sent);
        }
        let seq = self.first_batch + self.batches.len() as u64;
        for (r, m) in self.members.iter_mut().enumerate() {
            if !flies(r) {
                m.inbox.clear();
                continue;
            }
            if !any {
                continue;
            }
            for &s in &m.listens {
                if batch.reports[s].is_none() {
                    continue;
                }
                self.counts.sent += 1;
                let p = self.settings.loss_probability;
                if p > 0.0 && self.rng.random::<f64>() < p {
                    self.counts.lost += 1;
                    continue;
                }
                m.inbox.push_back((seq, s));
            }
        }
        if any {
            self.batches.push_back(batch);
        } else {
            self.spare.push(batch);
        }
        let late_after_s = self.settings.message_period_s;
        self.looks.clear();
        let (first_batch, batches) = (self.first_batch, &self.batches);
        for (r, m) in self.members.iter_mut().enumerate() {
            if !flies(r) {
                continue;
            }
            let mut lost = m.lost;
            while let Some(&(seq, s)) = m.inbox.front() {
                let batch = &batches[(seq - first_batch) as usize];
                let arrive = batch.arrival_s;
                if arrive > t_s + TIME_EPS_S {
                    break;
                }
                m.inbox.pop_front();
                let Some(report) = batch.reports[s].as_ref() else {
                    continue;
                };
                if arrive - report.t_s > late_after_s + TIME_EPS_S {
                    self.counts.late += 1;
                }
                if m.last[s].as_ref().is_none_or(|old| old.t_s < report.t_s) {
                    m.last[s] = Some(*report);
                    if let Some(look) = report.look {
                        self.looks.push((r, look));
                    }
                }
                lost |= report.lost;
            }
            // Silence: a listened neighbour with no report newer than the timeout.
            for &s in &m.listens {
                let heard_s = m.last[s].as_ref().map_or(0.0, |rep| rep.t_s);
                if t_s - heard_s > self.settings.timeout_s + TIME_EPS_S {
                    lost |= 1 << s;
                }
            }
            lost &= !(1u64 << r);
            if lost != m.lost {
                for s in 0..n {
                    if lost & !m.lost & (1 << s) != 0 && self.noticed_s[s].is_none() {
                        self.noticed_s[s] = Some(t_s);
                    }
                }
                m.lost = lost;
                m.listens = listens(r, n, lost, self.neighbours);
            }
        }
        // Every member still flying has taken what arrived by now: those batches are done.
        while self
            .batches
            .front()
            .is_some_and(|b| b.arrival_s <= t_s + TIME_EPS_S)
        {
            if let Some(b) = self.batches.pop_front() {
                self.spare.push(b);
            }
            self.first_batch += 1;
        }
    }

    /// The members `i` knows to be lost (bit per member).
    pub fn lost_known_by(&self, i: usize) -> u64 {
        self.members[i].lost
    }

    /// The newest report `i` has of `j`, unless `i` knows `j` to be lost.
    pub fn report(&self, i: usize, j: usize) -> Option<&Report> {
        let m = &self.members[i];
        if m.lost & (1 << j) != 0 {
            return None;
        }
        m.last[j].as_ref()
    }

    /// Whom member `i` listens to now.
    pub fn listens(&self, i: usize) -> &[usize] {
        &self.members[i].listens
    }

    /// The looks delivered at the last exchange: (receiver, look).
    pub fn looks(&self) -> &[(usize, Look)] {
        &self.looks
    }

    /// Copies sent, lost and late so far.
    pub fn counts(&self) -> LinkCounts {
        self.counts
    }

    /// When some member first dropped member `j` (s), if any did.
    pub fn noticed_s(&self, j: usize) -> Option<f64> {
        self.noticed_s[j]
    }
}

/// The member before `i` (ahead in the scenario's order, cyclic) that is not in `lost`, or
/// `None` when no other member is left.
pub(crate) fn ahead_of(i: usize, n: usize, lost: u64) -> Option<usize> {
    (1..n)
        .map(|d| (i + n - d) % n)
        .find(|&j| lost & (1 << j) == 0)
}

/// The member after `i` (behind it, cyclic) that is not in `lost`.
pub(crate) fn behind_of(i: usize, n: usize, lost: u64) -> Option<usize> {
    (1..n).map(|d| (i + d) % n).find(|&j| lost & (1 << j) == 0)
}

/// Whom member `i` of `n` listens to, with the members in `lost` left out: with
/// [`Neighbours::Ring`] the two nearest on each side (distinct, nearest first), with
/// [`Neighbours::All`] every other member.
fn listens(i: usize, n: usize, lost: u64, neighbours: Neighbours) -> Vec<usize> {
    let alive = |j: usize| j != i && lost & (1 << j) == 0;
    match neighbours {
        Neighbours::All => (0..n).filter(|&j| alive(j)).collect(),
        Neighbours::Ring => {
            let mut out: Vec<usize> = Vec::with_capacity(4);
            let ahead = (1..n).map(|d| (i + n - d) % n).filter(|&j| alive(j));
            let behind = (1..n).map(|d| (i + d) % n).filter(|&j| alive(j));
            for j in ahead.take(2).chain(behind.take(2)) {
                if !out.contains(&j) {
                    out.push(j);
                }
            }
            out
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;

    fn settings(loss: f64, latency_s: f64) -> LinkSettings {
        LinkSettings {
            message_period_s: 1.0,
            latency_s,
            loss_probability: loss,
            timeout_s: 3.0,
        }
    }

    fn report(t_s: f64, phase_rad: f64) -> Option<Report> {
        Some(Report {
            t_s,
            phase_rad,
            phase_rate_rad_s: 0.1,
            pos: DVec2::ZERO,
            lost: 0,
            look: None,
        })
    }

    #[test]
    fn a_ring_listens_to_two_on_each_side_and_closes_over_a_loss() {
        assert_eq!(listens(0, 6, 0, Neighbours::Ring), vec![5, 4, 1, 2]);
        assert_eq!(listens(0, 3, 0, Neighbours::Ring), vec![2, 1]);
        assert_eq!(listens(0, 6, 1 << 5, Neighbours::Ring), vec![4, 3, 1, 2]);
        assert_eq!(listens(2, 4, 0, Neighbours::All), vec![0, 1, 3]);
        assert_eq!(ahead_of(0, 4, 1 << 3), Some(2));
        assert_eq!(behind_of(3, 4, 1), Some(1));
        assert_eq!(ahead_of(0, 1, 0), None);
    }

    #[test]
    fn reports_arrive_after_the_latency_and_extrapolate() {
        let mut link = Link::new(
            settings(0.0, 1.0),
            Neighbours::Ring,
            2,
            Pcg64::seed_from_u64(1),
        );
        link.exchange(0.0, &[report(0.0, 0.0), report(0.0, 1.0)]);
        assert_eq!(link.report(0, 1), None);
        link.exchange(1.0, &[report(1.0, 0.1), report(1.0, 1.1)]);
        let r = *link.report(0, 1).unwrap();
        assert_eq!(r.t_s, 0.0);
        approx::assert_relative_eq!(r.phase_at(1.0), 1.1, epsilon = 1e-12);
        assert_eq!(
            link.counts(),
            LinkCounts {
                sent: 4,
                lost: 0,
                late: 0
            }
        );
    }

    #[test]
    fn a_silent_member_is_dropped_after_the_timeout_and_the_others_hear_of_it() {
        let mut link = Link::new(
            settings(0.0, 0.0),
            Neighbours::Ring,
            3,
            Pcg64::seed_from_u64(1),
        );
        for k in 0..10 {
            let t = k as f64;
            let third = if k < 2 { report(t, 2.0) } else { None };
            link.exchange(t, &[report(t, 0.0), report(t, 1.0), third]);
        }
        // Last heard at t = 1 s, timeout 3 s: dropped at t = 5 s by both listeners.
        assert_eq!(link.noticed_s(2), Some(5.0));
        assert_eq!(link.lost_known_by(0), 1 << 2);
        assert_eq!(link.report(0, 2), None);
        assert_eq!(link.noticed_s(0), None);
    }

    #[test]
    fn losses_follow_the_probability_and_the_seed() {
        let run = |seed| {
            let never_silent = LinkSettings {
                timeout_s: 1e9,
                ..settings(0.3, 0.0)
            };
            let mut link = Link::new(never_silent, Neighbours::All, 5, Pcg64::seed_from_u64(seed));
            for k in 0..400 {
                let t = k as f64;
                let r: Vec<_> = (0..5).map(|i| report(t, i as f64)).collect();
                link.exchange(t, &r);
            }
            link.counts()
        };
        let c = run(7);
        assert_eq!(c, run(7));
        assert_eq!(c.sent, 400 * 20);
        let share = c.lost as f64 / c.sent as f64;
        assert!((share - 0.3).abs() < 0.02, "{share}");
    }
}
