//! Search that commits: where to fly when the target is not in view, planned over a horizon
//! of several planning cycles instead of one (the paper's eq. 17-20 look one cycle ahead).
//!
//! # Why
//!
//! A lost road target's particles spread along every branch. Scored one cycle ahead, no
//! branch holds enough weight to win, the best candidate stays near the cloud's mean, and
//! the UAV circles where the target was while it drives away. The search here compares
//! whole pursuits of the cloud's branches over `horizon_s` instead, and keeps the branch it
//! chose unless another is clearly better.
//!
//! # Method ([`HorizonSearch::plan`])
//!
//! 1. The cloud, subsampled to at most `max_particles` by systematic resampling, is
//!    predicted forward by its mean motion ([`ParticlePredictor::predict_mean`]: base
//!    speeds, a branch drawn at each junction) in `step_s` steps to `horizon_s`, each
//!    step's positions kept.
//! 2. Its modes at the horizon ([`crate::modes`], linked at half the field-of-view radius)
//!    are the branches. Each branch's track is the weighted mean, at every step, of the
//!    particles that end in it.
//! 3. The plan for a branch: fly straight at the maximum airspeed to the first point of its
//!    track the UAV can reach in time (the intercept: ground speed from the wind triangle,
//!    after turning toward it at the maximum turn rate), then follow the track.
//! 4. Its score is the expected discounted probability of detecting the target at least once
//!    along the plan: each particle `i` survives the looks of steps `1..k` undetected with
//!    `s_ik = prod (1 - P_d [|p_i(t_j) - u(t_j)| <= R_c])` (the negative information the path
//!    gathers: a particle seen and missed counts once), and the score is
//!    `sum_k gamma^t_k sum_i w_i (s_i,k-1 - s_i,k)` with `gamma` = [`DISCOUNT_PER_S`] per
//!    second, so that sooner is better.
//! 5. Commitment: the branch whose horizon point is nearest the previous plan's goal (within
//!    the field-of-view radius) has its score raised by `switch_margin`; the UAV switches
//!    branches only for one at least that much better.
//!
//! The cost is `O(steps * max_particles * branches)` plus predicting the subsample, bounded
//! whatever the cloud's size (docs/performance.md).
//!
//! # Joint plans for a team ([`HorizonSearch::plan_joint`], eq. J1-J2)
//!
//! A team chooses greedily, one UAV after the other: each scores its branches by the
//! weight the views its teammates already chose leave uncovered. Teammate `j`'s view is
//! centred at `c_j(t_k)` at each look-ahead step ([`TeammateView`]); particle `i` escapes
//! the teammates at step `k` with (J1)
//! `o_ik = prod_j (1 - P_d,j [|p_i(t_k) - c_j(t_k)| <= R_j])`, and the team's survival
//! through step `k` is `T_ik = prod_{l <= k} o_il`. With the UAV's own plan its survival
//! is `T_ik s_ik`, and the plan's score is the gain of the team's discounted probability of
//! at least one detection (J2):
//! `sum_k gamma^t_k sum_i w_i (T_i,k-1 s_i,k-1 (1 - o_ik m_ik) - T_i,k-1 (1 - o_ik))`
//! (`m_ik = 1 - P_d [|p_i(t_k) - u(t_k)| <= R_c]`, so `s_ik = s_i,k-1 m_ik`): the team's
//! score with the plan minus its score without. Adding a looker never delays the first
//! detection, so the gain is never negative; without teammates it is step 4's score.
//! The extra cost is `O(steps * max_particles * (teammates + branches))`.

use glam::DVec2;
use rand_pcg::Pcg64;

use crate::modes::Modes;
use crate::predictor::ParticlePredictor;

/// Discount per second of a later detection (a detection 30 s ahead counts 0.55).
pub const DISCOUNT_PER_S: f64 = 0.98;

/// At most this many branches (the heaviest modes at the horizon) are compared.
pub const MAX_BRANCHES: usize = 8;

/// Settings of the horizon search.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SearchSettings {
    /// How far ahead plans are compared, s (default 21: seven look-ahead steps).
    pub horizon_s: f64,
    /// Time step of the look-ahead, s (default 3: a UAV at 20 m/s moves 60 m per step, less
    /// than a 50 m view's diameter).
    pub step_s: f64,
    /// Particles the look-ahead predicts (a systematic subsample of larger clouds; default
    /// 64).
    pub max_particles: usize,
    /// Score bonus of the branch the UAV already follows (default 0.1: switch for a branch
    /// 10 % better).
    pub switch_margin: f64,
}

impl Default for SearchSettings {
    fn default() -> Self {
        Self {
            horizon_s: 21.0,
            step_s: 3.0,
            max_particles: 64,
            switch_margin: 0.1,
        }
    }
}

/// The searching UAV.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SearchUav {
    /// Position, m.
    pub pos: DVec2,
    /// Heading, rad.
    pub heading_rad: f64,
    /// Maximum airspeed, m/s.
    pub speed_max_m_s: f64,
    /// Maximum turn rate, rad/s.
    pub turn_rate_max_rad_s: f64,
    /// Wind velocity, m/s.
    pub wind_vel: DVec2,
    /// Field-of-view radius, m.
    pub fov_radius_m: f64,
    /// Probability of detecting a target in view.
    pub detection_probability: f64,
}

/// A teammate's view along the look-ahead, for [`HorizonSearch::plan_joint`] (eq. J1).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TeammateView<'a> {
    /// Centre of its field of view at each look-ahead step `t_k = (k + 1) step_s` from now,
    /// m ([`HorizonSearch::steps`] points; a shorter list holds its last point, an empty one
    /// covers nothing).
    pub centres: &'a [DVec2],
    /// Its field-of-view radius, m.
    pub fov_radius_m: f64,
    /// Its probability of detecting a target in view (clamped to `[0, 1]`).
    pub detection_probability: f64,
}

/// The chosen plan.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SearchPlan {
    /// Where to fly straight now, m: the intercept point on the chosen branch.
    pub aim: DVec2,
    /// The branch's point at the horizon, m.
    pub goal: DVec2,
    /// The plan's score (see the module docs), in `[0, 1]`; with teammates, the team's gain
    /// (eq. J2).
    pub score: f64,
    /// The probability that this UAV detects the target at least once along the plan.
    pub detection_probability: f64,
    /// Weight share of the chosen branch at the horizon.
    pub branch_weight: f64,
}

/// Ground speed along the unit direction `dir` at airspeed `airspeed` in wind `wind`
/// (the wind triangle), 0 where the UAV cannot hold that direction.
///
/// ```
/// use glam::DVec2;
/// use standoff_predict::search::ground_speed_along;
/// // 20 m/s into a 5 m/s head wind makes 15 m/s; a cross wind costs less.
/// assert!((ground_speed_along(DVec2::X, 20.0, DVec2::new(-5.0, 0.0)) - 15.0).abs() < 1e-12);
/// let cross = ground_speed_along(DVec2::X, 20.0, DVec2::new(0.0, 5.0));
/// assert!((cross - 375f64.sqrt()).abs() < 1e-12);
/// ```
pub fn ground_speed_along(dir: DVec2, airspeed: f64, wind: DVec2) -> f64 {
    let along = wind.dot(dir);
    let across = wind.perp_dot(dir);
    let disc = airspeed * airspeed - across * across;
    if disc.is_finite() && disc > 0.0 {
        (along + disc.sqrt()).max(0.0)
    } else {
        0.0
    }
}

/// The horizon search with its buffers (reused across cycles: nothing is allocated once
/// they have grown).
#[derive(Debug, Clone)]
pub struct HorizonSearch {
    settings: SearchSettings,
    ahead: Option<ParticlePredictor>,
    /// Positions of the look-ahead particles, step-major: `steps * particles`.
    snapshots: Vec<DVec2>,
    modes: Modes,
    /// Branch tracks, branch-major: `branches * steps`.
    tracks: Vec<DVec2>,
    survival: Vec<f64>,
    scratch_path: Vec<DVec2>,
    /// The chosen plan's path (one point per step).
    best_path: Vec<DVec2>,
    /// With teammates: `o_ik` of eq. J1, step-major, and the team's survival `T_i`.
    escape: Vec<f64>,
    team: Vec<f64>,
    previous_goal: Option<DVec2>,
}

impl HorizonSearch {
    /// A search with `settings` (a step or horizon that is not finite and positive is
    /// replaced by its default).
    pub fn new(settings: SearchSettings) -> Self {
        let d = SearchSettings::default();
        let ok = |x: f64| x.is_finite() && x > 0.0;
        let settings = SearchSettings {
            horizon_s: if ok(settings.horizon_s) {
                settings.horizon_s
            } else {
                d.horizon_s
            },
            step_s: if ok(settings.step_s) {
                settings.step_s
            } else {
                d.step_s
            },
            max_particles: settings.max_particles.max(1),
            switch_margin: if settings.switch_margin.is_finite() {
                settings.switch_margin.max(0.0)
            } else {
                d.switch_margin
            },
        };
        Self {
            settings,
            ahead: None,
            snapshots: Vec::new(),
            modes: Modes::new(),
            tracks: Vec::new(),
            survival: Vec::new(),
            scratch_path: Vec::new(),
            best_path: Vec::new(),
            escape: Vec::new(),
            team: Vec::new(),
            previous_goal: None,
        }
    }

    /// The settings.
    pub fn settings(&self) -> &SearchSettings {
        &self.settings
    }

    /// Forgets the branch followed so far (e.g. once the target is found again).
    pub fn reset(&mut self) {
        self.previous_goal = None;
    }

    /// The number of look-ahead steps, `ceil(horizon_s / step_s)` (at most 1000): step `k`
    /// (from 0) looks `(k + 1) step_s` ahead.
    pub fn steps(&self) -> usize {
        ((self.settings.horizon_s / self.settings.step_s).ceil() as usize).clamp(1, 1000)
    }

    /// The UAV's position at each look-ahead step of the last plan returned (empty before
    /// the first, and after a plan that returned `None`).
    pub fn path(&self) -> &[DVec2] {
        &self.best_path
    }

    /// The plan for `uav` against the cloud of `pf` (see the module docs); `None` for an
    /// empty cloud or when no branch can be formed (all weights zero).
    pub fn plan(
        &mut self,
        pf: &ParticlePredictor,
        uav: &SearchUav,
        rng: &mut Pcg64,
    ) -> Option<SearchPlan> {
        self.plan_joint(pf, uav, &[], rng)
    }

    /// The plan for `uav` in a team whose members before it chose the views `teammates`
    /// (eq. J1-J2 in the module docs): each branch scored by the team's gain. With no
    /// teammates this is [`HorizonSearch::plan`], result for result; with teammates the
    /// same random numbers are drawn, so a plan depends on them only through its score.
    pub fn plan_joint(
        &mut self,
        pf: &ParticlePredictor,
        uav: &SearchUav,
        teammates: &[TeammateView<'_>],
        rng: &mut Pcg64,
    ) -> Option<SearchPlan> {
        self.best_path.clear();
        let s = self.settings;
        let steps = self.steps();
        let ahead = match &mut self.ahead {
            Some(a) => {
                a.subsample_from(pf, s.max_particles, rng);
                a
            }
            None => {
                let mut a = pf.clone();
                a.subsample_from(pf, s.max_particles, rng);
                self.ahead.insert(a)
            }
        };
        let n = ahead.len();
        self.snapshots.clear();
        for _ in 0..steps {
            ahead.predict_mean(s.step_s, rng);
            self.snapshots.extend_from_slice(ahead.positions());
        }
        let weights = ahead.weights();
        let total: f64 = weights.iter().filter(|w| w.is_finite() && **w > 0.0).sum();
        if n == 0 || total.is_nan() || total <= 0.0 {
            return None;
        }
        let link_m = 0.5 * uav.fov_radius_m;
        // Only the branches' membership and weights matter here, not their velocities.
        self.modes
            .compute(ahead.positions(), weights, |_| DVec2::ZERO, link_m);
        let branches = self.modes.modes().len().min(MAX_BRANCHES);
        if branches == 0 {
            return None;
        }
        // Branch tracks: weighted means of their particles at each step.
        self.tracks.clear();
        self.tracks.resize(branches * steps, DVec2::ZERO);
        let mut branch_w = [0.0f64; MAX_BRANCHES];
        for (i, &w) in weights.iter().enumerate() {
            if let Some(b) = self.modes.label(i).filter(|&b| b < branches) {
                branch_w[b] += w;
            }
        }
        for k in 0..steps {
            let snap = &self.snapshots[k * n..(k + 1) * n];
            for (i, &p) in snap.iter().enumerate() {
                if let Some(b) = self.modes.label(i).filter(|&b| b < branches) {
                    self.tracks[b * steps + k] += weights[i] / branch_w[b] * p;
                }
            }
        }
        let base = if teammates.is_empty() {
            None
        } else {
            escapes(&self.snapshots, n, teammates, &mut self.escape);
            Some(team_score(
                &self.escape,
                weights,
                total,
                s.step_s,
                &mut self.team,
            ))
        };
        let mut best: Option<(f64, usize, SearchPlan)> = None;
        for (b, &weight) in branch_w.iter().enumerate().take(branches) {
            let track = &self.tracks[b * steps..(b + 1) * steps];
            let (aim, intercept) = intercept(uav, track, s.step_s);
            fill_path(&mut self.scratch_path, uav, aim, intercept, track, s.step_s);
            let (score, p_detect) = match base {
                None => score_path(
                    &self.scratch_path,
                    &self.snapshots,
                    weights,
                    total,
                    uav,
                    s.step_s,
                    &mut self.survival,
                ),
                Some(base) => {
                    let (with, p) = score_joint(
                        &self.scratch_path,
                        &self.snapshots,
                        &self.escape,
                        weights,
                        total,
                        uav,
                        s.step_s,
                        (&mut self.survival, &mut self.team),
                    );
                    ((with - base).clamp(0.0, 1.0), p)
                }
            };
            let goal = track[steps - 1];
            let committed = self
                .previous_goal
                .is_some_and(|g| (g - goal).length() <= uav.fov_radius_m);
            let ranked = if committed {
                score * (1.0 + s.switch_margin)
            } else {
                score
            };
            let plan = SearchPlan {
                aim,
                goal,
                score,
                detection_probability: p_detect,
                branch_weight: weight / total,
            };
            if best.is_none_or(|(r, _, _)| ranked > r) {
                best = Some((ranked, b, plan));
                self.best_path.clone_from(&self.scratch_path);
            }
        }
        let Some((_, _, plan)) = best else {
            self.best_path.clear();
            return None;
        };
        self.previous_goal = Some(plan.goal);
        Some(plan)
    }
}

/// The first point of `track` (one point per step of `step_s`) that the UAV can reach in
/// time flying straight at full airspeed after turning toward it, and its step; the last
/// point (and the last step) when none can be reached.
fn intercept(uav: &SearchUav, track: &[DVec2], step_s: f64) -> (DVec2, usize) {
    let last = track.len() - 1;
    for (k, &p) in track.iter().enumerate() {
        let t = (k + 1) as f64 * step_s;
        if time_to_reach(uav, p) <= t {
            return (p, k);
        }
    }
    (track[last], last)
}

/// Time for the UAV to fly straight to `p`: the turn toward it at the maximum rate, then
/// the distance at the ground speed the wind allows in that direction (infinite where it
/// allows none).
fn time_to_reach(uav: &SearchUav, p: DVec2) -> f64 {
    let a = Approach::to(uav, p);
    if a.dist_m < 1e-9 {
        0.0
    } else if a.ground_m_s > 0.0 {
        a.turn_s + a.dist_m / a.ground_m_s
    } else {
        f64::INFINITY
    }
}

/// A straight approach from the UAV to a point: direction (east for a point at the UAV),
/// distance, the time to turn toward it at the maximum rate, and the ground speed the wind
/// allows along it at the maximum airspeed.
struct Approach {
    dir: DVec2,
    dist_m: f64,
    turn_s: f64,
    ground_m_s: f64,
}

impl Approach {
    fn to(uav: &SearchUav, p: DVec2) -> Self {
        let d = p - uav.pos;
        let dist_m = d.length();
        let dir = if dist_m > 1e-9 { d / dist_m } else { DVec2::X };
        let heading = DVec2::from_angle(uav.heading_rad);
        Self {
            dir,
            dist_m,
            turn_s: heading.angle_to(dir).abs() / uav.turn_rate_max_rad_s.max(1e-9),
            ground_m_s: ground_speed_along(dir, uav.speed_max_m_s, uav.wind_vel),
        }
    }
}

/// The UAV's position at each step of a plan: straight toward `aim` (reached at step
/// `intercept` or earlier), then along `track`.
fn fill_path(
    path: &mut Vec<DVec2>,
    uav: &SearchUav,
    aim: DVec2,
    intercept: usize,
    track: &[DVec2],
    step_s: f64,
) {
    path.clear();
    let a = Approach::to(uav, aim);
    for (k, &p) in track.iter().enumerate() {
        let t = (k + 1) as f64 * step_s;
        let flown = (a.ground_m_s * (t - a.turn_s)).clamp(0.0, a.dist_m);
        let u = uav.pos + a.dir * flown;
        path.push(if k >= intercept && flown >= a.dist_m {
            p
        } else {
            u
        });
    }
}

/// The score of a path (module docs, step 4) and its probability of at least one detection.
fn score_path(
    path: &[DVec2],
    snapshots: &[DVec2],
    weights: &[f64],
    total: f64,
    uav: &SearchUav,
    step_s: f64,
    survival: &mut Vec<f64>,
) -> (f64, f64) {
    let n = weights.len();
    survival.clear();
    survival.resize(n, 1.0);
    let r2 = uav.fov_radius_m * uav.fov_radius_m;
    let miss = 1.0 - uav.detection_probability.clamp(0.0, 1.0);
    let mut score = 0.0;
    let mut discount = 1.0;
    let per_step = DISCOUNT_PER_S.powf(step_s);
    for (k, &u) in path.iter().enumerate() {
        discount *= per_step;
        let snap = &snapshots[k * n..(k + 1) * n];
        let mut found = 0.0;
        for ((&p, &w), s) in snap.iter().zip(weights).zip(survival.iter_mut()) {
            if (p - u).length_squared() <= r2 && w > 0.0 {
                found += w * *s * (1.0 - miss);
                *s *= miss;
            }
        }
        score += discount * found;
    }
    let detected = detected_weight(weights, survival);
    (
        (score / total).clamp(0.0, 1.0),
        (detected / total).clamp(0.0, 1.0),
    )
}

/// `o_ik` of eq. J1 into `escape` (step-major, `n` particles per step): the probability
/// that particle `i` at step `k` escapes every teammate's view.
fn escapes(snapshots: &[DVec2], n: usize, teammates: &[TeammateView<'_>], escape: &mut Vec<f64>) {
    escape.clear();
    escape.resize(snapshots.len(), 1.0);
    let steps = snapshots.len().checked_div(n).unwrap_or(0);
    for view in teammates {
        let Some(&last) = view.centres.last() else {
            continue;
        };
        let r2 = view.fov_radius_m * view.fov_radius_m;
        let miss = 1.0 - view.detection_probability.clamp(0.0, 1.0);
        for k in 0..steps {
            let c = view.centres.get(k).copied().unwrap_or(last);
            let snap = &snapshots[k * n..(k + 1) * n];
            for (&p, o) in snap.iter().zip(&mut escape[k * n..(k + 1) * n]) {
                if (p - c).length_squared() <= r2 {
                    *o *= miss;
                }
            }
        }
    }
}

/// The teammates' discounted score alone: `sum_k gamma^t_k sum_i w_i T_i,k-1 (1 - o_ik)`
/// over the total weight (the subtrahend of eq. J2). `team` is scratch.
fn team_score(
    escape: &[f64],
    weights: &[f64],
    total: f64,
    step_s: f64,
    team: &mut Vec<f64>,
) -> f64 {
    let n = weights.len();
    team.clear();
    team.resize(n, 1.0);
    let per_step = DISCOUNT_PER_S.powf(step_s);
    let (mut score, mut discount) = (0.0, 1.0);
    for o in escape.chunks_exact(n.max(1)) {
        discount *= per_step;
        let mut found = 0.0;
        for ((&w, &o), t) in weights.iter().zip(o).zip(team.iter_mut()) {
            if w > 0.0 {
                found += w * *t * (1.0 - o);
                *t *= o;
            }
        }
        score += discount * found;
    }
    score / total
}

/// The team's discounted score with the UAV's `path` added (the minuend of eq. J2) and the
/// UAV's own probability of at least one detection. `scratch` holds `s_i` and `T_i`.
#[allow(clippy::too_many_arguments)]
fn score_joint(
    path: &[DVec2],
    snapshots: &[DVec2],
    escape: &[f64],
    weights: &[f64],
    total: f64,
    uav: &SearchUav,
    step_s: f64,
    scratch: (&mut Vec<f64>, &mut Vec<f64>),
) -> (f64, f64) {
    let n = weights.len();
    let (survival, team) = scratch;
    survival.clear();
    survival.resize(n, 1.0);
    team.clear();
    team.resize(n, 1.0);
    let r2 = uav.fov_radius_m * uav.fov_radius_m;
    let miss = 1.0 - uav.detection_probability.clamp(0.0, 1.0);
    let per_step = DISCOUNT_PER_S.powf(step_s);
    let (mut score, mut discount) = (0.0, 1.0);
    for (k, &u) in path.iter().enumerate() {
        discount *= per_step;
        let snap = &snapshots[k * n..(k + 1) * n];
        let o = &escape[k * n..(k + 1) * n];
        let mut found = 0.0;
        for ((((&p, &w), &o), s), t) in snap
            .iter()
            .zip(weights)
            .zip(o)
            .zip(survival.iter_mut())
            .zip(team.iter_mut())
        {
            if w > 0.0 {
                let m = if (p - u).length_squared() <= r2 {
                    miss
                } else {
                    1.0
                };
                found += w * *t * *s * (1.0 - o * m);
                *s *= m;
                *t *= o;
            }
        }
        score += discount * found;
    }
    let detected = detected_weight(weights, survival);
    (score / total, (detected / total).clamp(0.0, 1.0))
}

/// The weight of the particles a path would detect at least once: the sum over particles
/// of positive weight `w` of `w (1 - s)`, `s` the particle's survival of the path's looks.
fn detected_weight(weights: &[f64], survival: &[f64]) -> f64 {
    weights
        .iter()
        .zip(survival.iter())
        .filter(|(w, _)| **w > 0.0)
        .map(|(w, s)| w * (1.0 - s))
        .sum()
}
