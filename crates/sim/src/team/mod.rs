//! Teams of UAVs on one target (`[team]`): spacing on the standoff circle, the link, the
//! give-way rule and the team's metrics.
//!
//! Each sample of a team run (`crate::run`): every member still flying measures its phase
//! about its reference (the target, or its estimate with `[predictor]`) and broadcasts it
//! over the link (`link.rs`); each member's coordination law (eq. T2-T5, `phase.rs`) turns
//! what reached it (its neighbours' reports, extrapolated to now) into the airspeed and the
//! circle its own guidance law flies; the give-way rule (`separation.rs`) then has later
//! members give way to earlier ones; the metrics (`metrics.rs`) measure the true phases.
//!
//! Public here: the validated `[team]` table ([`TeamSettings`] and its parts) and the
//! summary's [`TeamSummary`]; the scenario format is in
//! `docs/scenario-format.md`, the equations in `docs/equations.md`.

pub(crate) mod link;
pub(crate) mod metrics;
pub(crate) mod phase;
pub(crate) mod plans;
pub(crate) mod separation;
pub(crate) mod settings;

use core::f64::consts::TAU;

use glam::DVec2;
use rand_pcg::Pcg64;
use standoff_guidance::{GuidanceCommand, UavState};

use crate::keyed::Keyed;
use crate::scenario::UavConfig;
use link::{Link, Report, ahead_of, behind_of};
use metrics::{TeamLoss, TeamMetricsAcc, TeamSummary};
use phase::{GapErrors, Shape, Situation};
use plans::{PlanBoard, SharedPlan};
use separation::{Member, Scratch};
pub use settings::{Coordination, Destinations, LinkSettings, Neighbours, Spacing, TeamSettings};

/// The random stream of the link (`Pcg64::new(seed, LINK_STREAM)`): apart from the
/// target's and every UAV's (`2 i + 1`).
const LINK_STREAM: u128 = 1 << 100;

/// A member's own measurement at a sample, about its reference.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Own {
    /// Position relative to its reference (m) and direction of flight (`+1`
    /// counter-clockwise) its phase was measured with.
    pub rel_pos: DVec2,
    pub sign: f64,
    /// Phase (rad, eq. T1).
    pub phase_rad: f64,
    /// Angular rate (rad/s).
    pub phase_rate_rad_s: f64,
    /// Position (m).
    pub pos: DVec2,
    /// With `[predictor]`: its look at this sample.
    pub look: Option<link::Look>,
    /// With joint destinations: its planned views.
    pub plan: Option<SharedPlan>,
}

/// A team during a run.
#[derive(Debug, Clone)]
pub(crate) struct TeamRun {
    settings: TeamSettings,
    n: usize,
    link: Link,
    acc: TeamMetricsAcc,
    /// Wanted offsets behind member 0 (rad), for [`Spacing::Offsets`].
    offsets_rad: Option<Vec<f64>>,
    /// When each member stops flying (s).
    lost_at_s: Vec<Option<f64>>,
    /// With joint destinations: the plans the members sent.
    plans: Option<PlanBoard>,
    /// Scratch: the reports of this sample, the members for the give-way rule, the
    /// buffers of the give-way rule and of the step separation, the positions after a
    /// step, the true gap errors.
    reports: Vec<Option<Report>>,
    /// This sample's own measurements: relative position, sign, phase.
    measured: Vec<Option<(DVec2, f64, f64)>>,
    members: Vec<Member>,
    scratch: Scratch,
    after: Vec<DVec2>,
    errors: Vec<f64>,
    /// Lost members whose re-spacing is measured: (member, lost at).
    losses: Vec<(usize, f64)>,
    /// The first lock time seen after each loss (s).
    lock_after_loss: Vec<Option<f64>>,
}

impl TeamRun {
    /// The team of `uavs` (all of a scenario's, 2 to 64) for a run with `seed`.
    pub fn new(settings: &TeamSettings, uavs: &[UavConfig], seed: u64) -> Self {
        let n = uavs.len();
        let rng = Pcg64::new(u128::from(seed), LINK_STREAM);
        let offsets_rad = match &settings.spacing {
            Spacing::Even => None,
            Spacing::Offsets(o) => Some(o.clone()),
        };
        let mut losses: Vec<(usize, f64)> = uavs
            .iter()
            .enumerate()
            .filter_map(|(i, u)| u.lost_at_s.map(|t| (i, t)))
            .collect();
        losses.sort_by(|a, b| a.1.total_cmp(&b.1));
        Self {
            n,
            link: Link::new(settings.link, settings.neighbours, n, rng),
            acc: TeamMetricsAcc::new(0.0),
            offsets_rad,
            lost_at_s: uavs.iter().map(|u| u.lost_at_s).collect(),
            plans: (settings.destinations == Destinations::Joint).then(|| {
                let l = settings.link;
                PlanBoard::new(n, l.latency_s + l.timeout_s + l.message_period_s + 1.0)
            }),
            reports: vec![None; n],
            measured: vec![None; n],
            members: Vec::with_capacity(n),
            scratch: Scratch::default(),
            after: Vec::with_capacity(n),
            errors: Vec::with_capacity(n),
            lock_after_loss: vec![None; losses.len()],
            losses,
            settings: settings.clone(),
        }
    }

    /// Sets the start of the steady-state window (s).
    pub fn with_steady_state_from(mut self, from_s: f64) -> Self {
        self.acc = TeamMetricsAcc::new(from_s);
        self
    }

    /// Member `i` still flies at `t_s`.
    pub fn alive(&self, i: usize, t_s: f64) -> bool {
        self.lost_at_s[i].is_none_or(|l| t_s < l)
    }

    /// The link's exchange at `t_s`: `own[i]` is member `i`'s measurement (`None` once it no
    /// longer flies).
    pub fn exchange(&mut self, t_s: f64, own: impl Iterator<Item = Option<Own>>) {
        for (i, ((slot, m), o)) in self
            .reports
            .iter_mut()
            .zip(&mut self.measured)
            .zip(own)
            .enumerate()
        {
            if let (Some(board), Some(o)) = (self.plans.as_mut(), o.as_ref()) {
                board.record(i, t_s, o.plan);
            }
            *m = o.as_ref().map(|o| (o.rel_pos, o.sign, o.phase_rad));
            *slot = o.map(|o| Report {
                t_s,
                phase_rad: o.phase_rad,
                phase_rate_rad_s: o.phase_rate_rad_s,
                pos: o.pos,
                lost: 0,
                look: o.look,
            });
        }
        self.link.exchange(t_s, &self.reports);
    }

    /// Member `i`'s phase at `rel_pos` from its reference, flying in direction `sign` (rad,
    /// eq. T1): the one it measured for this sample's exchange when these are the inputs it
    /// was measured with (bit for bit), else computed.
    pub fn phase_rad(&self, i: usize, rel_pos: DVec2, sign: f64) -> f64 {
        let same = |a: f64, b: f64| a.to_bits() == b.to_bits();
        match self.measured[i] {
            Some((r, s, p)) if same(r.x, rel_pos.x) && same(r.y, rel_pos.y) && same(s, sign) => p,
            _ => phase::phase_rad(rel_pos, sign),
        }
    }

    /// The teammates' looks delivered at the last exchange: (receiver, look).
    pub fn take_looks(&self) -> impl Iterator<Item = (usize, link::Look)> + '_ {
        self.link.looks().iter().copied()
    }

    /// With joint destinations: the views that the members before `i` plan, as the newest
    /// of their reports that reached `i` told, at `i`'s look-ahead times
    /// `t_s + (k + 1) step_s`, `k < steps` (eq. J1); empty otherwise.
    pub fn teammate_views(
        &mut self,
        i: usize,
        t_s: f64,
        steps: usize,
        step_s: f64,
    ) -> Vec<standoff_predict::TeammateView<'_>> {
        let link = &self.link;
        match self.plans.as_mut() {
            Some(board) => board.views(
                (0..i).filter_map(|j| link.report(i, j).map(|r| (j, r.t_s))),
                t_s,
                steps,
                step_s,
            ),
            None => Vec::new(),
        }
    }

    /// The wanted gap from member `behind` forward to member `ahead` (rad), with `lost`
    /// members left out.
    fn wanted_gap_rad(&self, ahead: usize, behind: usize, lost: u64) -> f64 {
        match &self.offsets_rad {
            Some(o) => phase::gap_rad(-o[ahead], -o[behind]).max(1e-9),
            None => {
                let flying = self.n - lost.count_ones() as usize;
                TAU / flying.max(1) as f64
            }
        }
    }

    /// Member `i`'s gap errors from what reached it: its phase `phase_rad` now against its
    /// neighbours' reports extrapolated to `t_s`. With even spacing the neighbours are the
    /// nearest ahead and behind in phase among those it listens to; with offsets, the
    /// nearest ahead and behind in the scenario's order.
    fn gap_errors(&self, i: usize, t_s: f64, phase_rad: f64) -> GapErrors {
        let lost = self.link.lost_known_by(i);
        let theirs = |j: usize| self.link.report(i, j).map(|r| r.phase_at(t_s));
        if self.offsets_rad.is_none() {
            let wanted = self.wanted_gap_rad(0, 0, lost);
            // Forward gaps to every neighbour heard of: the smallest is the gap ahead, the
            // largest closes the circle behind.
            let mut ahead: Option<f64> = None;
            let mut behind: Option<f64> = None;
            for &j in self.link.listens(i) {
                if let Some(p) = theirs(j) {
                    let g = phase::gap_rad(p, phase_rad);
                    ahead = Some(ahead.map_or(g, |a| a.min(g)));
                    behind = Some(behind.map_or(g, |b| b.max(g)));
                }
            }
            return GapErrors {
                ahead_rad: ahead.map(|g| g - wanted),
                behind_rad: behind.map(|g| (TAU - g) - wanted),
            };
        }
        let err = |j: Option<usize>, ahead_side: bool| {
            let j = j?;
            let p = theirs(j)?;
            Some(if ahead_side {
                phase::gap_rad(p, phase_rad) - self.wanted_gap_rad(j, i, lost)
            } else {
                phase::gap_rad(phase_rad, p) - self.wanted_gap_rad(i, j, lost)
            })
        };
        GapErrors {
            ahead_rad: err(ahead_of(i, self.n, lost), true),
            behind_rad: err(behind_of(i, self.n, lost), false),
        }
    }

    /// What member `i`'s coordination law asks at `t_s` ([`Shape`]), in situation `s`;
    /// `None` with [`Coordination::None`].
    pub fn shape(&self, i: usize, t_s: f64, s: &Situation) -> Option<Shape> {
        let phase_rad = self.phase_rad(i, s.rel_pos, s.sign);
        match self.settings.coordination {
            Coordination::None => None,
            Coordination::Phase => Some(phase::phase_law(
                s,
                self.gap_errors(i, t_s, phase_rad),
                self.settings.phase_gain_1_s,
            )),
            Coordination::Dcf => Some(phase::dcf(
                s,
                self.gap_errors(i, t_s, phase_rad),
                self.settings.dcf_gain_m_rad,
            )),
        }
    }

    /// The give-way rule over this sample's commands (`states[i]`, `cmds[i]` per member);
    /// nothing with [`Coordination::None`]. Returns how many gave way.
    pub fn separate(
        &mut self,
        t_s: f64,
        states: impl Iterator<Item = (UavState, standoff_guidance::UavLimits)>,
        cmds: &mut [GuidanceCommand],
        wind_vel: DVec2,
        dt_s: f64,
    ) -> usize {
        if self.settings.coordination == Coordination::None {
            return 0;
        }
        self.members.clear();
        for (i, (state, limits)) in states.enumerate() {
            let alive = self.alive(i, t_s);
            self.members.push(Member {
                state,
                limits,
                alive,
            });
        }
        separation::give_way(
            &self.members,
            cmds,
            wind_vel,
            dt_s,
            self.settings.min_separation_m,
            &mut self.scratch,
        )
    }

    /// The metrics of sample `t_s`: the true phases `true_phase_rad[i]` of the members
    /// (about the true target), how many see the target, how many gave way. With even
    /// spacing the gaps are those between members adjacent in phase; with offsets, between
    /// members adjacent in the scenario's order.
    pub fn measure(&mut self, t_s: f64, true_phase_rad: &[f64], in_view: usize, gave_way: usize) {
        let lost = (0..self.n)
            .filter(|&i| !self.alive(i, t_s))
            .fold(0u64, |m, i| m | (1 << i));
        let mut errors = std::mem::take(&mut self.errors);
        errors.clear();
        let flying = self.n - lost.count_ones() as usize;
        if flying >= 2 {
            if self.offsets_rad.is_none() {
                let wanted = TAU / flying as f64;
                errors.extend(
                    (0..self.n)
                        .filter(|&i| lost & (1 << i) == 0)
                        .map(|i| phase::rem_tau(true_phase_rad[i])),
                );
                // Equal under `total_cmp` is equal bit for bit: an unstable sort gives the same.
                errors.sort_unstable_by(f64::total_cmp);
                let first = errors[0];
                for k in 0..flying {
                    let next = if k + 1 < flying {
                        errors[k + 1]
                    } else {
                        first + TAU
                    };
                    errors[k] = next - errors[k] - wanted;
                }
            } else {
                for i in (0..self.n).filter(|&i| lost & (1 << i) == 0) {
                    if let Some(ahead) = ahead_of(i, self.n, lost) {
                        let g = phase::gap_rad(true_phase_rad[ahead], true_phase_rad[i]);
                        let e = g - self.wanted_gap_rad(ahead, i, lost);
                        // A gap of almost a full turn is a member just ahead of its leader.
                        errors.push(if e > 0.5 * TAU { e - TAU } else { e });
                    }
                }
            }
        }
        self.acc.sample(t_s, &errors, in_view, gave_way);
        self.errors = errors;
        let lock = self.acc.lock_time_s();
        for (k, &(_, lost_at)) in self.losses.iter().enumerate() {
            self.lock_after_loss[k] = lock.filter(|&l| l >= lost_at);
        }
    }

    /// The separation of the step from `t_s`: member `i` flew in a straight line from
    /// `before[i]` to `after` (its `i`-th item) over `dt_s`; the smallest distance between two
    /// members still flying at `t_s` enters `min_separation_m` (exactly: see
    /// [`separation::min_step_distance_m`]).
    pub fn step_separation(
        &mut self,
        t_s: f64,
        before: &[DVec2],
        after: impl Iterator<Item = DVec2>,
        dt_s: f64,
    ) {
        self.after.clear();
        self.after.extend(after);
        let lost_at_s = &self.lost_at_s;
        let flies = |i: usize| lost_at_s[i].is_none_or(|l| t_s < l);
        if let Some(d) = separation::min_step_distance_m(
            before,
            &self.after,
            flies,
            dt_s,
            self.acc.min_separation_m(),
            &mut self.scratch,
        ) {
            self.acc.separation(d);
        }
    }

    /// The team's summary.
    pub fn finish(&self, uavs: &[UavConfig]) -> TeamSummary {
        let losses = self
            .losses
            .iter()
            .zip(&self.lock_after_loss)
            .map(|(&(i, lost_at_s), &respaced)| TeamLoss {
                uav: uavs[i].name.clone(),
                lost_at_s,
                noticed_at_s: self.link.noticed_s(i),
                respaced_at_s: respaced,
            })
            .collect();
        self.acc
            .finish(self.settings.coordination.key(), self.link.counts(), losses)
    }
}

#[cfg(test)]
pub(crate) mod tests {
    use standoff_guidance::UavLimits;

    /// The team scenarios' UAV: 10-20 m/s, 30 deg/s.
    pub(crate) fn band_10_20() -> UavLimits {
        UavLimits {
            speed_min_m_s: 10.0,
            speed_max_m_s: 20.0,
            turn_rate_max_rad_s: 30f64.to_radians(),
            min_turn_radius_m: None,
        }
    }
}
