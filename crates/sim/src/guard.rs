//! The obstacle guard: keeps every flown segment out of the no-fly zones, whatever the
//! guidance law or the avoidance plan commands, by always holding a verified escape.
//!
//! # The mechanism
//!
//! The simulator knows the UAV's motion exactly: the heading-then-move step of
//! [`UavState::step`] in a steady, known wind. So it can *fly a manoeuvre ahead* and check
//! every segment of it against the real shapes of the known obstacles. The guard keeps, at
//! every sample, a **backup**: a manoeuvre from the current state whose every flown segment,
//! for all time, keeps at least [`GUARD_CLEARANCE_M`] from every known obstacle. Then:
//!
//! 1. The nominal command (the law's, or the plan's) is flown one step ahead. If that step
//!    is clear and a new backup can be verified from the state it reaches, the nominal
//!    command is flown and the new backup kept.
//! 2. Otherwise the UAV flies the backup's next command, and the rest of the backup stays
//!    verified from the state it reaches.
//!
//! By induction, once a backup exists, every flown segment keeps the clearance (**the
//! guarantee**), for any law, planner, target and heading, as long as no new obstacle
//! invalidates the backup (see below).
//!
//! # The escapes
//!
//! A backup ends in a manoeuvre that can be flown forever and so is checked in finite time:
//!
//! - **Holding loop**: a closed pattern in the ground frame ([`HoldLoop`]): dwell legs at
//!   `psi_u -+ beta` about the upwind heading `psi_u`, joined by a turn through upwind and a
//!   turn through downwind, every heading change within one step's turn limit, and `beta`
//!   solved so that the air displacement cancels the wind's drift over one period exactly.
//!   It repeats its first period (to rounding, below 1e-9 m a period), so checking one period
//!   checks all of them. It exists for any wind below the loop's airspeed.
//! - **Ray**: a steady heading held forever (checked against the obstacles' bounding
//!   circles, so it is conservative for polygons).
//!
//! An escape is entered by commanding its first heading until it is reached (a turn at the
//! turn limit), in either orientation (clockwise or counter-clockwise loops), at any phase
//! of the loop, at the minimum or the maximum airspeed: some hundred candidates, tried in the
//! order of the turn they need, the first verified one kept.
//!
//! # When the guarantee holds, and when the run says it does not
//!
//! The guarantee needs a backup at the first sample and after every appearance of an
//! obstacle. The run is flagged (`obstacle_unavoidable`, with a warning giving the time)
//! when there is none: a start too close to a zone for any escape (within the conditions of
//! `docs/obstacles.md`, a start one safety margin outside the inflated zones always has one),
//! an obstacle appearing across the UAV's backup with no escape left (an obstacle appearing
//! at least [`Guard::reach_m`] away from the UAV can never do that), or a wind at or above
//! the airspeed with no clear ray downwind.

use glam::DVec2;
use standoff_geometry::{heading_vec, wrap_angle};
use standoff_guidance::{GuidanceCommand, UavLimits, UavState};
use standoff_obstacles::{Obstacle, ObstacleField};
use std::f64::consts::{FRAC_PI_2, PI, TAU};

/// Clearance (m) the guard keeps between every flown segment and the real obstacle shapes.
pub const GUARD_CLEARANCE_M: f64 = 1.0;

/// Largest number of steps in one loop period or one entry turn: beyond it (a turn limit
/// tiny against the sample period) the guard has no loop.
const MAX_LOOP_STEPS: usize = 4096;

/// At most this many entry phases per loop are tried (evenly spaced from the nearest one),
/// and at most this many ray headings per side: a short sample period makes loops of hundreds
/// of steps, and trying every phase of each would cost their square.
const MAX_PHASES_PER_LOOP: usize = 32;
/// See [`MAX_PHASES_PER_LOOP`].
const MAX_RAYS_PER_SIDE: usize = 16;

/// A heading counts as reached within this (rad).
const REACHED_RAD: f64 = 1e-9;

/// A closed holding pattern in the ground frame (see the module docs): the heading of each
/// step of one period, flown at one airspeed.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct HoldLoop {
    /// Heading after each step's turn (rad), in flight order; consecutive headings (and the
    /// last to the first) differ by less than one step's turn limit.
    pub(crate) headings_rad: Vec<f64>,
    /// Airspeed of every step (m/s).
    pub(crate) speed_m_s: f64,
    /// Largest distance between two points of one period's ground track (m).
    pub(crate) diameter_m: f64,
    /// Ground displacement over one period (m): zero up to rounding.
    pub(crate) closure_m: f64,
}

impl HoldLoop {
    /// The holding loop (G1) flown at `speed_m_s` with at most `max_turn_rad` of heading
    /// change per step of `dt_s`, in the steady `wind_vel`, counter-clockwise (`ccw`) or
    /// clockwise.
    ///
    /// Relative to the upwind heading `psi_u`, one period is: `m` steps at `-beta`, `k - 1`
    /// steps turning through upwind to `+beta`, `m` steps at `+beta`, `K - 1` steps turning
    /// through downwind back to `-beta`, with `k = ceil(pi / a)`, `K = ceil(2 pi / a)` (`a`
    /// the turn per step, so every turn step is within it for any `beta` in `[0, pi/2]`).
    /// The headings are symmetric about `psi_u`, so the crosswind displacement cancels; the
    /// along-wind closure `F(beta) = sum cos(phi_j) - P W / V` is `>= 0` at `beta = 0` for
    /// the chosen `m` and `< 0` at `beta = pi / 2`, and is solved by bisection.
    ///
    /// `None` when the wind is at or above the airspeed, the turn per step is not positive,
    /// or the loop would need more than [`MAX_LOOP_STEPS`] steps.
    pub(crate) fn new(
        speed_m_s: f64,
        max_turn_rad: f64,
        wind_vel: DVec2,
        dt_s: f64,
        ccw: bool,
    ) -> Option<Self> {
        let w = wind_vel.length();
        let a = max_turn_rad.min(PI);
        if !(speed_m_s > 0.0 && w.is_finite() && w < speed_m_s && a > 0.0 && dt_s > 0.0) {
            return None;
        }
        let ratio = w / speed_m_s;
        // Whole step counts, with a little slack so that a turn limit dividing pi exactly
        // gives the exact count (a heading change equal to the limit is flown exactly).
        let count = |x: f64| (x - 1e-9).ceil().max(1.0);
        let big_k = count(TAU / a).max(2.0);
        let k_max = count(PI / a);
        // The shortest period over the turn counts k through upwind that have a root.
        let mut best: Option<(f64, usize, usize, f64)> = None; // (period, k, m, beta_max)
        let mut k = 1.0;
        while k <= k_max {
            let m = ((big_k * ratio / (1.0 - ratio) - k + 2.0) / 2.0)
                .ceil()
                .max(1.0);
            let period = 2.0 * m + k + big_k - 2.0;
            let beta_max = (k * a / 2.0).min(FRAC_PI_2);
            if period <= MAX_LOOP_STEPS as f64
                && best.is_none_or(|b| period < b.0)
                && closure(m as usize, k as usize, big_k as usize, ratio, beta_max) < 0.0
            {
                best = Some((period, k as usize, m as usize, beta_max));
            }
            k += 1.0;
        }
        let (_, k, m, beta_max) = best?;
        let big_k = big_k as usize;
        let (mut lo, mut hi) = (0.0, beta_max);
        for _ in 0..80 {
            let mid = 0.5 * (lo + hi);
            if closure(m, k, big_k, ratio, mid) >= 0.0 {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        let upwind = if w > 0.0 { (-wind_vel).to_angle() } else { 0.0 };
        let sign = if ccw { 1.0 } else { -1.0 };
        let headings_rad: Vec<f64> = relative_headings(m, k, big_k, 0.5 * (lo + hi))
            .into_iter()
            .map(|p| wrap_angle(upwind + sign * p))
            .collect();
        let mut pos = DVec2::ZERO;
        let mut track = Vec::with_capacity(headings_rad.len() + 1);
        track.push(pos);
        for &h in &headings_rad {
            pos += dt_s * (speed_m_s * heading_vec(h) + wind_vel);
            track.push(pos);
        }
        let diameter_m = track
            .iter()
            .flat_map(|a| track.iter().map(move |b| a.distance(*b)))
            .fold(0.0, f64::max);
        Some(Self {
            headings_rad,
            speed_m_s,
            diameter_m,
            closure_m: pos.length(),
        })
    }
}

/// One period of the loop's headings relative to upwind (rad): `m` at `-beta`, `k - 1`
/// turning through upwind, `m` at `+beta`, `big_k - 1` turning through downwind.
fn relative_headings(m: usize, k: usize, big_k: usize, beta: f64) -> Vec<f64> {
    let mut phi = Vec::with_capacity(2 * m + k + big_k);
    phi.extend(std::iter::repeat_n(-beta, m));
    phi.extend((1..k).map(|j| -beta + 2.0 * beta * j as f64 / k as f64));
    phi.extend(std::iter::repeat_n(beta, m));
    phi.extend((1..big_k).map(|j| beta + (TAU - 2.0 * beta) * j as f64 / big_k as f64));
    phi
}

/// Along-wind closure of [`relative_headings`] in units of one step's air displacement:
/// `sum cos(phi_j) - P W / V`; zero for a closed loop.
fn closure(m: usize, k: usize, big_k: usize, ratio: f64, beta: f64) -> f64 {
    let phi = relative_headings(m, k, big_k, beta);
    phi.iter().map(|p| p.cos()).sum::<f64>() - phi.len() as f64 * ratio
}

/// How a backup ends.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Terminal {
    /// The guard's loop of this index, forever.
    Loop(usize),
    /// This heading at this airspeed, forever.
    Ray { heading_rad: f64, speed_m_s: f64 },
}

/// A manoeuvre from the current state: command the heading of `cursor` until it is reached,
/// then the next one (loops) or the same one (rays).
#[derive(Debug, Clone, Copy, PartialEq)]
struct Escape {
    terminal: Terminal,
    /// Loop phase being commanded (unused for rays).
    cursor: usize,
}

/// The guard's knowledge of a safe way on.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Backup {
    /// No verified escape (the run is flagged).
    None,
    /// Every known obstacle is farther than [`Guard::reach_m`]: any escape is clear.
    Free,
    /// This escape, verified from the current state.
    Escape(Escape),
}

/// The obstacles a sample checks against: every known one (rays, the reach test) and the
/// known ones near enough to touch an escape's segments.
#[derive(Debug, Clone, Copy)]
struct Known<'a> {
    all: &'a [Obstacle],
    known: &'a [usize],
    near: &'a [usize],
}

impl<'a> Known<'a> {
    fn known(self) -> impl Iterator<Item = &'a Obstacle> {
        self.known.iter().map(move |&i| &self.all[i])
    }

    fn near(self) -> impl Iterator<Item = &'a Obstacle> {
        self.near.iter().map(move |&i| &self.all[i])
    }
}

/// Why the guard had no verified escape at some sample.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Unguarded {
    /// At the first sample.
    Start,
    /// When an obstacle appeared.
    Appeared,
    /// Later (only possible after one of the above).
    Later,
}

/// One UAV's guard (see the module docs).
#[derive(Debug, Clone)]
pub(crate) struct Guard {
    limits: UavLimits,
    wind_vel: DVec2,
    dt_s: f64,
    loops: Vec<HoldLoop>,
    ray_speeds_m_s: Vec<f64>,
    /// Steps an entry turn may take (a half turn at the slowest turn limit, plus one).
    entry_steps: usize,
    reach_m: f64,
    backup: Backup,
    /// Indices of the obstacles known so far (the set only grows).
    known: Vec<usize>,
    /// Scratch: the known obstacles within reach of this sample's escapes.
    near: Vec<usize>,
    /// Scratch: the candidate escapes of a search.
    candidates: Vec<(f64, Escape)>,
    started: bool,
    /// First sample without a verified escape: time (s) and why.
    pub(crate) unguarded: Option<(f64, Unguarded)>,
    /// Samples at which the guard overrode the nominal command.
    pub(crate) overrides: u64,
}

impl Guard {
    /// A guard for a UAV with `limits`, sampled every `dt_s`, in the steady `wind_vel`.
    pub(crate) fn new(limits: UavLimits, wind_vel: DVec2, dt_s: f64) -> Self {
        let mut speeds = vec![limits.clamp_speed(limits.speed_min_m_s)];
        let v_max = limits.clamp_speed(limits.speed_max_m_s);
        if v_max != speeds[0] {
            speeds.push(v_max);
        }
        let loops: Vec<HoldLoop> = speeds
            .iter()
            .flat_map(|&v| {
                let turn = limits.turn_rate_limit_rad_s(v) * dt_s;
                [true, false]
                    .into_iter()
                    .filter_map(move |ccw| HoldLoop::new(v, turn, wind_vel, dt_s, ccw))
            })
            .collect();
        let slowest_turn = speeds
            .iter()
            .map(|&v| limits.turn_rate_limit_rad_s(v) * dt_s)
            .fold(f64::INFINITY, f64::min);
        let entry_steps = if slowest_turn > 0.0 {
            ((PI / slowest_turn).ceil() as usize).min(MAX_LOOP_STEPS) + 1
        } else {
            1
        };
        let ground_max = v_max + wind_vel.length();
        let reach_m = entry_steps as f64 * ground_max * dt_s
            + loops.iter().map(|l| l.diameter_m).fold(0.0, f64::max);
        Self {
            limits,
            wind_vel,
            dt_s,
            loops,
            ray_speeds_m_s: speeds,
            entry_steps,
            reach_m,
            backup: Backup::None,
            known: Vec::new(),
            near: Vec::new(),
            candidates: Vec::new(),
            started: false,
            unguarded: None,
            overrides: 0,
        }
    }

    /// Distance (m) beyond which no obstacle can touch any escape from the UAV's position
    /// (G3): an obstacle appearing at least this far away never leaves the UAV without one.
    pub(crate) fn reach_m(&self) -> f64 {
        self.reach_m
    }

    /// The command to fly at `t_s` from `state`, given the `nominal` one: the nominal
    /// command when it keeps a verified escape, else the backup's next command. Returns the
    /// command and whether the guard overrode the nominal one.
    pub(crate) fn filter(
        &mut self,
        field: &ObstacleField,
        t_s: f64,
        state: UavState,
        nominal: GuidanceCommand,
    ) -> (GuidanceCommand, bool) {
        let obstacles = field.obstacles();
        let known_now = obstacles.iter().filter(|o| o.is_known_at(t_s)).count();
        let appeared = known_now != self.known.len();
        if appeared {
            self.known.clear();
            self.known
                .extend((0..obstacles.len()).filter(|&i| obstacles[i].is_known_at(t_s)));
        }
        if self.known.is_empty() {
            self.backup = Backup::Free;
            self.started = true;
            return (nominal, false);
        }
        // Every escape of this sample (from here or from one step on) stays within
        // `reach_m + (V_max + W) dt` of the UAV: its segments need only the obstacles that
        // come that close (rays are checked against every known obstacle).
        let known_idx = std::mem::take(&mut self.known);
        let mut near = std::mem::take(&mut self.near);
        let mut candidates = std::mem::take(&mut self.candidates);
        let range = self.reach_m
            + (self.limits.speed_max_m_s + self.wind_vel.length()) * self.dt_s
            + GUARD_CLEARANCE_M;
        near.clear();
        near.extend(known_idx.iter().copied().filter(|&i| {
            let c = obstacles[i].bounding_circle();
            let gap = state.pos.distance(c.center) - c.radius;
            gap.is_nan() || gap <= range // NaN counts as near: checked, never skipped
        }));
        let out = self.filter_among(
            Known {
                all: obstacles,
                known: &known_idx,
                near: &near,
            },
            t_s,
            state,
            nominal,
            appeared,
            &mut candidates,
        );
        self.known = known_idx;
        self.near = near;
        self.candidates = candidates;
        out
    }

    /// [`Guard::filter`] once the known and near obstacles are listed.
    fn filter_among(
        &mut self,
        known: Known<'_>,
        t_s: f64,
        state: UavState,
        nominal: GuidanceCommand,
        appeared: bool,
        candidates: &mut Vec<(f64, Escape)>,
    ) -> (GuidanceCommand, bool) {
        if appeared || !self.started {
            let still = match self.backup {
                Backup::Free => self.is_free(state.pos, known),
                Backup::Escape(e) => self.verify(e, state, known),
                Backup::None => false,
            };
            if !still {
                self.backup = self.search(state, known, true, candidates);
                if self.backup == Backup::None {
                    let why = if !self.started {
                        Unguarded::Start
                    } else {
                        Unguarded::Appeared
                    };
                    self.unguarded.get_or_insert((t_s, why));
                }
            }
            self.started = true;
        }
        // The nominal command, if it keeps an escape.
        let mut next = state;
        next.step(&nominal, &self.limits, self.wind_vel, self.dt_s);
        if segment_clearance(state.pos, next.pos, known, GUARD_CLEARANCE_M) >= GUARD_CLEARANCE_M {
            let backup = self.search(next, known, true, candidates);
            if backup != Backup::None {
                self.backup = backup;
                return (nominal, false);
            }
        }
        let escape = match self.backup {
            Backup::Escape(e) => Some(e),
            Backup::Free => match self.search(state, known, false, candidates) {
                Backup::Escape(e) => Some(e),
                _ => None,
            },
            Backup::None => None,
        };
        // No verified escape (flagged): the least bad one.
        let Some(mut e) = escape.or_else(|| self.best_effort(state, known, candidates)) else {
            return (nominal, false);
        };
        if escape.is_none() {
            self.unguarded.get_or_insert((t_s, Unguarded::Later));
        }
        let cmd = self.command(e, nominal);
        let mut after = state;
        after.step(&cmd, &self.limits, self.wind_vel, self.dt_s);
        self.advance(&mut e, after.heading_rad);
        self.backup = if escape.is_some() {
            Backup::Escape(e)
        } else {
            Backup::None
        };
        self.overrides += 1;
        (cmd, true)
    }

    /// The command of escape `e` (the nominal command's mode and feasibility are kept).
    fn command(&self, e: Escape, nominal: GuidanceCommand) -> GuidanceCommand {
        let (heading_rad, speed_m_s) = match e.terminal {
            Terminal::Loop(l) => (
                self.loops[l].headings_rad[e.cursor],
                self.loops[l].speed_m_s,
            ),
            Terminal::Ray {
                heading_rad,
                speed_m_s,
            } => (heading_rad, speed_m_s),
        };
        let mut cmd = nominal;
        cmd.heading_rad = heading_rad;
        cmd.speed_m_s = speed_m_s;
        cmd
    }

    /// Moves a loop escape's cursor on once its heading is reached; whether it moved.
    fn advance(&self, e: &mut Escape, heading_rad: f64) -> bool {
        let (target, len) = match e.terminal {
            Terminal::Loop(l) => (
                self.loops[l].headings_rad[e.cursor],
                self.loops[l].headings_rad.len(),
            ),
            Terminal::Ray { heading_rad, .. } => (heading_rad, 1),
        };
        let reached = wrap_angle(heading_rad - target).abs() <= REACHED_RAD;
        if reached && len > 1 {
            e.cursor = (e.cursor + 1) % len;
        }
        reached
    }

    /// Whether every known obstacle is farther from `pos` than the reach of any loop escape
    /// (never without a loop: a ray reaches arbitrarily far).
    fn is_free(&self, pos: DVec2, known: Known<'_>) -> bool {
        !self.loops.is_empty()
            && known.known().all(|o| {
                let c = o.bounding_circle();
                pos.distance(c.center) - c.radius > self.reach_m + GUARD_CLEARANCE_M
            })
    }

    /// A verified escape from `state`, or [`Backup::Free`] when everything is out of reach
    /// and `allow_free`.
    fn search(
        &self,
        state: UavState,
        known: Known<'_>,
        allow_free: bool,
        candidates: &mut Vec<(f64, Escape)>,
    ) -> Backup {
        if allow_free && self.is_free(state.pos, known) {
            return Backup::Free;
        }
        self.candidates(state, candidates);
        candidates
            .iter()
            .map(|&(_, e)| e)
            .find(|&e| self.verify(e, state, known))
            .map_or(Backup::None, Backup::Escape)
    }

    /// Every escape from `state`, into `candidates`: each loop at its phase nearest to the
    /// heading and at up to [`MAX_PHASES_PER_LOOP`] phases in all, each ray heading a whole
    /// number of turn steps to either side (up to a half turn, at most
    /// [`MAX_RAYS_PER_SIDE`]), smallest turn first (loops before rays on ties).
    fn candidates(&self, state: UavState, candidates: &mut Vec<(f64, Escape)>) {
        candidates.clear();
        for (l, lp) in self.loops.iter().enumerate() {
            let turn = |p: usize| wrap_angle(lp.headings_rad[p] - state.heading_rad).abs();
            let period = lp.headings_rad.len();
            // The phase nearest to the heading (entered in one step: the start condition of
            // docs/obstacles.md), then every `stride`-th phase after it.
            let nearest = (0..period)
                .min_by(|&a, &b| turn(a).total_cmp(&turn(b)))
                .unwrap_or(0);
            let stride = period.div_ceil(MAX_PHASES_PER_LOOP).max(1);
            for p in (0..period).step_by(stride).map(|j| (nearest + j) % period) {
                candidates.push((
                    turn(p),
                    Escape {
                        terminal: Terminal::Loop(l),
                        cursor: p,
                    },
                ));
            }
        }
        for &v in &self.ray_speeds_m_s {
            let step = self.limits.turn_rate_limit_rad_s(v) * self.dt_s;
            if step.is_nan() || step <= 0.0 {
                continue;
            }
            let n = ((PI / step).ceil() as usize).min(MAX_LOOP_STEPS);
            let stride = n.div_ceil(MAX_RAYS_PER_SIDE).max(1);
            for j in (0..=n).step_by(stride) {
                let turn = (j as f64 * step).min(PI);
                for side in [1.0, -1.0] {
                    if j == 0 && side < 0.0 {
                        continue;
                    }
                    candidates.push((
                        turn,
                        Escape {
                            terminal: Terminal::Ray {
                                heading_rad: wrap_angle(state.heading_rad + side * turn),
                                speed_m_s: v,
                            },
                            cursor: 0,
                        },
                    ));
                }
            }
        }
        candidates.sort_by(|a, b| a.0.total_cmp(&b.0));
    }

    /// Whether escape `e` flown from `state` keeps [`GUARD_CLEARANCE_M`] from every known
    /// obstacle forever.
    fn verify(&self, e: Escape, state: UavState, known: Known<'_>) -> bool {
        self.clearance(e, state, known, GUARD_CLEARANCE_M, GUARD_CLEARANCE_M) >= GUARD_CLEARANCE_M
    }

    /// The smallest clearance (m) from the known obstacles of escape `e` flown from `state`
    /// forever: the entry turn and one full loop period, or the entry turn and the ray beyond
    /// it. Stops as soon as it falls below `floor` (the value returned is then below `floor`
    /// but not necessarily the smallest). `-inf` for an escape that does not settle into its
    /// loop or ray. Exact from the real shapes below `exact_below` (see
    /// [`segment_clearance`]).
    fn clearance(
        &self,
        mut e: Escape,
        state: UavState,
        known: Known<'_>,
        floor: f64,
        exact_below: f64,
    ) -> f64 {
        let mut s = state;
        let dummy = GuidanceCommand::new(0.0, 0.0);
        // Loop: entry, then `period` steps that each reach their heading.
        let period = match e.terminal {
            Terminal::Loop(l) => self.loops[l].headings_rad.len(),
            Terminal::Ray { .. } => 0,
        };
        let mut worst = f64::INFINITY;
        let mut entered = false;
        let mut loop_steps = 0;
        for _ in 0..self.entry_steps + period + 1 {
            let cmd = self.command(e, dummy);
            let before = s.pos;
            s.step(&cmd, &self.limits, self.wind_vel, self.dt_s);
            worst = worst.min(segment_clearance(before, s.pos, known, exact_below));
            if worst < floor {
                return worst;
            }
            let reached = self.advance(&mut e, s.heading_rad);
            match e.terminal {
                Terminal::Ray { .. } if reached => {
                    let ground = cmd.speed_m_s * heading_vec(s.heading_rad) + self.wind_vel;
                    return worst.min(ray_clearance(s.pos, ground, known));
                }
                Terminal::Ray { .. } => {}
                Terminal::Loop(_) if entered => {
                    if !reached {
                        return f64::NEG_INFINITY; // a loop step must reach its heading
                    }
                    loop_steps += 1;
                    if loop_steps == period {
                        return worst;
                    }
                }
                Terminal::Loop(_) => entered = reached,
            }
        }
        f64::NEG_INFINITY
    }

    /// Without a verified escape: the candidate from `state` whose smallest clearance is the
    /// largest (the least bad way on), `None` only without any candidate.
    fn best_effort(
        &self,
        state: UavState,
        known: Known<'_>,
        candidates: &mut Vec<(f64, Escape)>,
    ) -> Option<Escape> {
        self.candidates(state, candidates);
        let mut best: Option<(f64, Escape)> = None;
        for &(_, e) in candidates.iter() {
            let floor = best.map_or(f64::NEG_INFINITY, |(c, _)| c);
            let c = self.clearance(e, state, known, floor, f64::INFINITY);
            if best.is_none_or(|(b, _)| c > b) {
                best = Some((c, e));
            }
        }
        best.map(|(_, e)| e)
    }
}

/// The smallest signed clearance (m) of the segment `a`-`b` from the known obstacles: from
/// the real shapes where their bounding circles come closer than `exact_below`, else the
/// bounding circles' clearance (a lower bound, `>= exact_below`).
fn segment_clearance(a: DVec2, b: DVec2, known: Known<'_>, exact_below: f64) -> f64 {
    let mut worst = f64::INFINITY;
    for o in known.near() {
        let c = o.bounding_circle();
        let bound = segment_point_distance(a, b, c.center) - c.radius;
        if bound >= worst {
            continue;
        }
        worst = if bound < exact_below {
            worst.min(o.signed_distance_to_segment(a, b))
        } else {
            bound
        };
    }
    worst
}

/// The smallest clearance (m) of the ray from `from` along `dir` from the known obstacles'
/// bounding circles (conservative for other shapes; a zero `dir` is the point `from`).
fn ray_clearance(from: DVec2, dir: DVec2, known: Known<'_>) -> f64 {
    known
        .known()
        .map(|o| {
            let c = o.bounding_circle();
            let len2 = dir.length_squared();
            let t = if len2 > 0.0 {
                ((c.center - from).dot(dir) / len2).max(0.0)
            } else {
                0.0
            };
            (from + t * dir).distance(c.center) - c.radius
        })
        .fold(f64::INFINITY, f64::min)
}

/// Distance (m) from `p` to the segment `a`-`b`.
fn segment_point_distance(a: DVec2, b: DVec2, p: DVec2) -> f64 {
    let ab = b - a;
    let len2 = ab.length_squared();
    let t = if len2 > 0.0 {
        ((p - a).dot(ab) / len2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    (a + t * ab).distance(p)
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_abs_diff_eq;

    /// Flies `lp` for `periods` periods from the origin; the ground track must come back.
    #[test]
    fn hold_loops_close_in_any_wind_below_the_airspeed() {
        for &(v, turn_deg, w) in &[
            (14.0, 30.0, 0.0),
            (14.0, 30.0, 7.0),
            (10.0, 30.0, 5.0),
            (20.0, 15.0, 9.9),
            (14.0, 60.0, 13.0),
            (14.0, 5.0, 3.0),
        ] {
            for toward_deg in [0.0, 37.0, 90.0, 200.0, 315.0] {
                for ccw in [true, false] {
                    let wind = w * heading_vec(f64::to_radians(toward_deg));
                    let a = f64::to_radians(turn_deg);
                    let lp = HoldLoop::new(v, a, wind, 1.0, ccw).unwrap();
                    assert!(lp.closure_m < 1e-9, "closure {} m", lp.closure_m);
                    let n = lp.headings_rad.len();
                    for j in 0..n {
                        let d = wrap_angle(lp.headings_rad[(j + 1) % n] - lp.headings_rad[j]);
                        assert!(d.abs() <= a * (1.0 + 1e-8), "step {j}: turn {d} > {a}");
                        assert!(if ccw { d >= -1e-12 } else { d <= 1e-12 });
                    }
                    assert!(lp.diameter_m > 0.0 && lp.diameter_m.is_finite());
                }
            }
        }
    }

    #[test]
    fn no_loop_at_or_above_the_airspeed() {
        assert!(HoldLoop::new(14.0, 0.5, DVec2::new(14.0, 0.0), 1.0, true).is_none());
        assert!(HoldLoop::new(14.0, 0.0, DVec2::ZERO, 1.0, true).is_none());
    }

    #[test]
    fn calm_loop_turns_once_round() {
        let lp = HoldLoop::new(14.0, 30f64.to_radians(), DVec2::ZERO, 1.0, true).unwrap();
        let total: f64 = (0..lp.headings_rad.len())
            .map(|j| {
                let n = lp.headings_rad.len();
                wrap_angle(lp.headings_rad[(j + 1) % n] - lp.headings_rad[j])
            })
            .sum();
        assert_abs_diff_eq!(total, TAU, epsilon = 1e-9);
    }

    fn uav() -> UavLimits {
        UavLimits::constant_speed(14.0, 30f64.to_radians())
    }

    fn field(obstacles: Vec<Obstacle>) -> ObstacleField {
        ObstacleField::new(obstacles)
    }

    /// Heading straight at a wall of obstacles with a law that ignores them: the guard turns
    /// away in time and every flown segment keeps the clearance.
    #[test]
    fn guard_keeps_a_blind_law_out_of_the_obstacle() {
        for w in [0.0, 3.0, 7.0] {
            for toward_deg in [0.0, 90.0, 180.0, 270.0] {
                let wind = w * heading_vec(f64::to_radians(toward_deg));
                let f = field(vec![
                    Obstacle::circle(DVec2::new(300.0, 0.0), 60.0).unwrap(),
                ]);
                let mut g = Guard::new(uav(), wind, 1.0);
                let mut s = UavState::new(DVec2::ZERO, 0.0, 14.0);
                let straight = GuidanceCommand::new(0.0, 14.0);
                let mut worst = f64::INFINITY;
                for k in 0..200 {
                    let (cmd, _) = g.filter(&f, k as f64, s, straight);
                    let before = s.pos;
                    s.step(&cmd, &uav(), wind, 1.0);
                    worst = worst.min(f.segment_clearance_m(before, s.pos, k as f64));
                }
                assert!(g.unguarded.is_none(), "wind {w} toward {toward_deg}");
                if w == 0.0 {
                    assert!(g.overrides > 0, "the guard had to turn the UAV away");
                }
                assert!(
                    worst >= GUARD_CLEARANCE_M,
                    "wind {w} toward {toward_deg}: {worst}"
                );
            }
        }
    }

    #[test]
    fn a_start_inside_an_obstacle_is_reported() {
        let f = field(vec![Obstacle::circle(DVec2::ZERO, 60.0).unwrap()]);
        let mut g = Guard::new(uav(), DVec2::ZERO, 1.0);
        let s = UavState::new(DVec2::new(10.0, 0.0), 0.0, 14.0);
        let cmd = GuidanceCommand::new(0.0, 14.0);
        g.filter(&f, 0.0, s, cmd);
        assert_eq!(g.unguarded, Some((0.0, Unguarded::Start)));
    }
}

#[cfg(test)]
mod start_condition {
    use super::*;

    /// The start condition (G2) of `docs/obstacles.md`, derived: from any heading, the loop phase
    /// nearest to it is one step away (the loop's headings go round in steps within the turn
    /// limit), so the escape "enter the loop there and hold it" keeps within
    /// `(V + W) dt + D` (D the loop's diameter) of the start. That is at most two safety
    /// margins (one outside the inflated zone) everywhere in the stated conditions: wind up to
    /// half the airspeed, turn limits 10-90 deg/s, samples of 0.1-2 s, airspeeds 5-40 m/s; so
    /// a start `2 m + GUARD_CLEARANCE_M` from every obstacle has a verified escape.
    #[test]
    fn a_start_one_margin_outside_the_inflated_zones_has_an_escape() {
        let mut worst: f64 = 0.0;
        for v in [5.0, 10.0, 14.0, 20.0, 40.0] {
            for turn_deg in [10.0, 15.0, 20.0, 30.0, 45.0, 60.0, 90.0] {
                for ratio in [0.0, 0.1, 0.25, 0.4, 0.5] {
                    for dt in [0.1, 0.25, 0.5, 1.0, 2.0] {
                        let a = f64::to_radians(turn_deg);
                        let w = ratio * v;
                        for toward in [0.0, 1.0, 2.5] {
                            let wind = w * heading_vec(toward);
                            let lp = HoldLoop::new(v, a * dt, wind, dt, true).unwrap();
                            let margin = standoff_obstacles::safety_margin_m(v, a, dt)
                                + standoff_obstacles::wind_margin_m(w, a);
                            let need = (v + w) * dt + lp.diameter_m + GUARD_CLEARANCE_M;
                            let start = 2.0 * margin + GUARD_CLEARANCE_M;
                            assert!(
                                need <= start,
                                "V {v} turn {turn_deg} W/V {ratio} dt {dt}: {need} > {start}"
                            );
                            worst = worst.max(need / start);
                        }
                    }
                }
            }
        }
        assert!(worst > 0.5, "the bound is not vacuous: {worst}");
    }
}
