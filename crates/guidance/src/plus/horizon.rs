//! (P15) Receding-horizon turn-limited orbit: the headings and airspeeds of the next few
//! samples that keep the *sampled* range nearest the standoff radius.
//!
//! The model is the simulator's sampled step in the target frame with the drift held constant
//! over the horizon (the target's predicted constant-velocity motion, P13):
//! `theta_{j+1} = theta_j + u_j`, `p_{j+1} = p_j + dt (V_j e(theta_{j+1}) + d)` with
//! `|u_j| <= w_lim(V_j) dt` and `V_j` in the airspeed band. `refine` minimises
//! `J = sum_j (|p_{j+1}| - R)^2` over the `2 H` moves by a projected Gauss-Newton
//! (Levenberg-Marquardt) iteration on the box of limits, starting from a feasible plan and
//! accepting only steps that lower `J`.

use crate::math::{ceil, sqrt, square};
use glam::DVec2;
use standoff_geometry::{heading_vec, wrap_angle};

use super::orbit::speed_band;
use crate::UavLimits;

/// Longest horizon `refine` plans over (samples); longer plans are cut to it.
pub const MAX_HORIZON: usize = 24;

/// The horizon (P15): the samples of one full turn at the turn-rate limit at the minimum
/// airspeed, `ceil(2 pi / (w_lim(v_min) dt))`, so that every plan sees a whole turn
/// (the downwind half included), within `2..=MAX_HORIZON`.
pub fn full_turn_steps(limits: &UavLimits, dt_s: f64) -> usize {
    let turn = limits.turn_rate_limit_rad_s(speed_band(limits).0) * dt_s;
    let steps = ceil(core::f64::consts::TAU / turn);
    if steps.is_finite() && steps >= 2.0 {
        (steps as usize).min(MAX_HORIZON)
    } else if steps < 2.0 {
        2
    } else {
        MAX_HORIZON
    }
}

/// The grid step of the plan (P15) for the control step `dt_s` (s): `dt_s`, or, when
/// that is finer, the step whose [`MAX_HORIZON`] samples span one full turn at the
/// turn-rate limit at the minimum airspeed (`2 pi / (w_lim(v_min) MAX_HORIZON)`), so that
/// the plan still sees a whole turn at 10-50 Hz. The command flown is the plan's first
/// heading and airspeed, re-planned every control step. Edges: no turn capability, or a
/// non-finite `dt_s`, gives `dt_s`.
pub fn plan_dt_s(limits: &UavLimits, dt_s: f64) -> f64 {
    let w = limits.turn_rate_limit_rad_s(speed_band(limits).0);
    let grid = core::f64::consts::TAU / (w * MAX_HORIZON as f64);
    if grid.is_finite() && dt_s.is_finite() && grid > dt_s {
        grid
    } else {
        dt_s
    }
}

/// Weight of the pull toward the start plan (P15), per m^2 of move displacement: a
/// change of one move by 1 m costs as much as 0.01 m of range error over the horizon.
/// It breaks ties: where the start is already as good as any plan (an exact hold, P10)
/// the refined plan stays on it instead of wandering along the circle.
const TIE_WEIGHT: f64 = 1e-4;

/// Most Gauss-Newton iterations per `refine` call.
const MAX_ITERATIONS: usize = 40;

/// Most damping increases (x4 each) per iteration before `refine` stops.
const MAX_DAMPING_TRIES: usize = 8;

/// One planned sample: the heading change taken at the sample and the airspeed flown
/// until the next.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Move {
    /// Heading change at the sample (rad, counter-clockwise positive).
    pub turn_rad: f64,
    /// Airspeed over the sample (m/s).
    pub speed_m_s: f64,
}

/// The sampled UAV in the target frame, from the current sample on (eq. P1, the simulator's
/// heading-then-move step).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HorizonModel {
    /// UAV position minus target position now (m).
    pub rel_pos: DVec2,
    /// UAV heading now, before this sample's turn (rad).
    pub heading_rad: f64,
    /// Drift `d = wind - target_vel`, held constant over the horizon (m/s).
    pub drift_vel: DVec2,
    /// Sample period (s).
    pub dt_s: f64,
    /// Standoff radius `R` (m).
    pub radius_m: f64,
    /// UAV limits.
    pub limits: UavLimits,
}

impl HorizonModel {
    /// True when every number is finite and the period and radius positive: the only
    /// models `refine` plans for.
    pub fn is_valid(&self) -> bool {
        self.rel_pos.is_finite()
            && self.heading_rad.is_finite()
            && self.drift_vel.is_finite()
            && self.dt_s.is_finite()
            && self.dt_s > 0.0
            && self.radius_m.is_finite()
            && self.radius_m > 0.0
            && self.limits.clamp_speed(f64::MAX) < 1e6
    }

    /// The largest heading change at airspeed `speed_m_s` (rad): `w_lim(V) dt`.
    fn turn_bound_rad(&self, speed_m_s: f64) -> f64 {
        self.limits.turn_rate_limit_rad_s(speed_m_s) * self.dt_s
    }

    /// Clamps every move into the limits: airspeed into the band, then the turn into the
    /// bound at that airspeed (a NaN turn, or any turn when the bound is NaN, becomes 0).
    pub fn project(&self, moves: &mut [Move]) {
        for m in moves {
            m.speed_m_s = self.limits.clamp_speed(m.speed_m_s);
            let b = self.turn_bound_rad(m.speed_m_s);
            m.turn_rad = if m.turn_rad.is_nan() || b.is_nan() || b < 0.0 {
                0.0
            } else {
                m.turn_rad.clamp(-b, b)
            };
        }
    }

    /// The positions after each move, `p_1 ..= p_H`, written to `out` (as many as fit),
    /// and the unit heading vectors flown, written to `headings`.
    fn roll_out(&self, moves: &[Move], out: &mut [DVec2], headings: &mut [DVec2]) {
        let (mut p, mut theta) = (self.rel_pos, self.heading_rad);
        for ((m, slot), h) in moves.iter().zip(out.iter_mut()).zip(headings.iter_mut()) {
            theta += m.turn_rad;
            let e = heading_vec(theta);
            p += self.dt_s * (m.speed_m_s * e + self.drift_vel);
            *slot = p;
            *h = e;
        }
    }

    /// The cost `J = sum_j (|p_{j+1}| - R)^2` of a plan (m^2).
    pub fn cost(&self, moves: &[Move]) -> f64 {
        let (mut p, mut theta, mut sum) = (self.rel_pos, self.heading_rad, 0.0);
        for m in moves {
            theta += m.turn_rad;
            p += self.dt_s * (m.speed_m_s * heading_vec(theta) + self.drift_vel);
            sum += square(p.length() - self.radius_m);
        }
        sum
    }
}

/// Improves the feasible plan `moves` (at most [`MAX_HORIZON`] long; extra moves are left
/// as they are) in place so that [`HorizonModel::cost`] is as low as the iteration finds,
/// and returns the cost. Never raises the cost: each step is projected onto the limits
/// ([`HorizonModel::project`]) and kept only if it lowers it.
///
/// The iteration (P15): with residuals `r_j = |p_{j+1}| - R`, unit radials `n_j`, and
/// `e(theta)`, `e_perp(theta)` the heading vector and its left normal,
/// `dr_j / dV_i = dt n_j . e(theta_{i+1})` and
/// `dr_j / du_m = dt n_j . sum_{i = m}^{j} V_i e_perp(theta_{i+1})` (zero for `i, m > j`).
/// Moves at a limit whose gradient points outward stay fixed; the others take the
/// Levenberg-Marquardt step `(J^T J + lambda diag(J^T J)) delta = -J^T r`.
///
/// Edges: an invalid model ([`HorizonModel::is_valid`]) or an empty plan leaves `moves`
/// unchanged (projected onto the limits) and returns its cost, which may then be NaN.
// Never inlined: the working memory is then on this frame only, not on its callers'
// (whose other paths, `refine_with` with the caller's memory, need little stack).
#[inline(never)]
pub fn refine(model: &HorizonModel, moves: &mut [Move]) -> f64 {
    refine_with(model, moves, &mut HorizonScratch::new())
}

/// Variables of the longest plan: a turn and an airspeed per move.
const MAX_VARS: usize = 2 * MAX_HORIZON;

/// Entries of the lower triangle of the normal matrix of the longest plan.
const MAX_TRI: usize = MAX_VARS * (MAX_VARS + 1) / 2;

/// Working memory of the receding-horizon plan of [`crate::TangentLyapunovPlus`], about 31 KB, for
/// [`TangentLyapunovPlus::command_with`](crate::TangentLyapunovPlus::command_with): made once (boxed, or in a
/// static, at start-up) and reused from command to command, so that a flight-controller
/// task with a small stack keeps it elsewhere ([`crate::GuidanceLaw::command`] makes one
/// on its own stack). The Jacobian of the longest plan, its normal matrix and the Cholesky
/// factor (1152 and 1176 `f64` each) are most of it. Its content between calls does not
/// matter: every entry is written before it is read, so results are the same whatever
/// plans it held before.
///
/// ```
/// use standoff_guidance::HorizonScratch;
/// let scratch = Box::new(HorizonScratch::new()); // once, at start-up
/// assert!(size_of::<HorizonScratch>() < 32 * 1024);
/// # drop(scratch);
/// ```
#[derive(Clone)]
pub struct HorizonScratch {
    start: [f64; MAX_VARS],
    tie: [f64; MAX_VARS],
    lin: Linearisation,
    jac: [[f64; MAX_VARS]; MAX_HORIZON],
    grad: [f64; MAX_VARS],
    free: [usize; MAX_VARS],
    gauss: [f64; MAX_TRI],
    normal: [f64; MAX_TRI],
    step: [f64; MAX_VARS],
    trial: [Move; MAX_HORIZON],
}

impl HorizonScratch {
    /// Zeroed working memory.
    pub const fn new() -> Self {
        const ZERO: Move = Move {
            turn_rad: 0.0,
            speed_m_s: 0.0,
        };
        Self {
            start: [0.0; MAX_VARS],
            tie: [0.0; MAX_VARS],
            lin: Linearisation {
                res: [0.0; MAX_HORIZON],
                radial: [DVec2::ZERO; MAX_HORIZON],
                headings: [DVec2::ZERO; MAX_HORIZON],
            },
            jac: [[0.0; MAX_VARS]; MAX_HORIZON],
            grad: [0.0; MAX_VARS],
            free: [0; MAX_VARS],
            gauss: [0.0; MAX_TRI],
            normal: [0.0; MAX_TRI],
            step: [0.0; MAX_VARS],
            trial: [ZERO; MAX_HORIZON],
        }
    }
}

impl Default for HorizonScratch {
    fn default() -> Self {
        Self::new()
    }
}

impl core::fmt::Debug for HorizonScratch {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.write_str("HorizonScratch")
    }
}

/// `refine` with the working memory `scratch` (reused, never allocated): the same
/// result, bit for bit, with a few hundred bytes of stack.
///
/// The normal matrix (lower triangle, row by row) is built once per iteration, and copied,
/// damped and factored for each damping try.
pub fn refine_with(model: &HorizonModel, moves: &mut [Move], scratch: &mut HorizonScratch) -> f64 {
    model.project(moves);
    let h = moves.len().min(MAX_HORIZON);
    let moves = &mut moves[..h];
    if h == 0 || !model.is_valid() || !model.cost(moves).is_finite() {
        return model.cost(moves);
    }
    let HorizonScratch {
        start,
        tie,
        lin,
        jac,
        grad,
        free,
        gauss,
        normal,
        step,
        trial,
    } = scratch;
    let n = 2 * h;
    let dt = model.dt_s;
    // Tie-break toward the start (P15): weight per variable, in m^2 per unit^2.
    for (j, m) in moves.iter().enumerate() {
        start[j] = m.turn_rad;
        start[h + j] = m.speed_m_s;
        tie[j] = TIE_WEIGHT * square(m.speed_m_s * dt);
        tie[h + j] = TIE_WEIGHT * dt * dt;
    }
    let (start, tie) = (&start[..n], &tie[..n]);
    let total = |moves: &[Move]| {
        let pull: f64 = moves
            .iter()
            .enumerate()
            .map(|(j, m)| {
                tie[j] * square(m.turn_rad - start[j])
                    + tie[h + j] * square(m.speed_m_s - start[h + j])
            })
            .sum();
        model.cost(moves) + pull
    };
    let mut cost = total(moves);
    let mut lambda = 1e-3;
    for _ in 0..MAX_ITERATIONS {
        lin.update(model, moves);
        for (j, row) in jac[..h].iter_mut().enumerate() {
            lin.jacobian_row(moves, j, dt, &mut row[..n]);
        }
        let (jac, res) = (&jac[..h], &lin.res[..h]);
        let grad = &mut grad[..n];
        for (c, g) in grad.iter_mut().enumerate() {
            let value = if c < h {
                moves[c].turn_rad
            } else {
                moves[c - h].speed_m_s
            };
            *g = jac.iter().zip(res).map(|(row, r)| row[c] * r).sum::<f64>()
                + tie[c] * (value - start[c]);
        }
        // Free set: drop variables held at a limit by a gradient pointing outward.
        let mut nf = 0;
        for (c, &g) in grad.iter().enumerate() {
            let (value, lo, hi) = bounds(model, moves, c);
            let pinned = (value <= lo && g > 0.0) || (value >= hi && g < 0.0);
            if !pinned {
                free[nf] = c;
                nf += 1;
            }
        }
        if nf == 0 {
            break;
        }
        let free = &free[..nf];
        // J^T J + tie over the free variables (lower triangle), damped below per try.
        let tri = nf * (nf + 1) / 2;
        let gauss = &mut gauss[..tri];
        let mut k = 0;
        for (a, &ca) in free.iter().enumerate() {
            for &cb in &free[..=a] {
                gauss[k] = jac.iter().map(|row| row[ca] * row[cb]).sum();
                k += 1;
            }
            gauss[k - 1] += tie[ca];
        }
        let mut improved = false;
        for _ in 0..MAX_DAMPING_TRIES {
            let normal = &mut normal[..tri];
            normal.copy_from_slice(gauss);
            for (a, &ca) in free.iter().enumerate() {
                let d = tri_index(a, a);
                normal[d] = gauss[d] + (lambda * gauss[d] + 1e-12);
                step[a] = -grad[ca];
            }
            if !cholesky_solve(normal, &mut step[..nf]) {
                lambda *= 10.0;
                continue;
            }
            trial[..h].copy_from_slice(moves);
            for (a, &c) in free.iter().enumerate() {
                if c < h {
                    trial[c].turn_rad += step[a];
                } else {
                    trial[c - h].speed_m_s += step[a];
                }
            }
            model.project(&mut trial[..h]);
            let trial_cost = total(&trial[..h]);
            if trial_cost < cost {
                let gain = cost - trial_cost;
                moves.copy_from_slice(&trial[..h]);
                cost = trial_cost;
                lambda = (lambda / 3.0).max(1e-9);
                improved = gain > 1e-10 * (1.0 + cost);
                break;
            }
            lambda *= 4.0;
        }
        if !improved {
            break;
        }
    }
    model.cost(moves)
}

/// Position of entry `(i, j)`, `j <= i`, of a lower triangle stored row by row.
fn tri_index(i: usize, j: usize) -> usize {
    i * (i + 1) / 2 + j
}

/// What the Jacobian of a plan of at most [`MAX_HORIZON`] moves is built from: the
/// residuals `r_j = |p_{j+1}| - R`, the unit radials `n_j` (zero at the target) and the
/// unit heading vectors flown.
#[derive(Clone)]
struct Linearisation {
    res: [f64; MAX_HORIZON],
    radial: [DVec2; MAX_HORIZON],
    headings: [DVec2; MAX_HORIZON],
}

impl Linearisation {
    /// Linearises the plan `moves` (at most [`MAX_HORIZON`] long; the positions go
    /// through `radial`).
    fn update(&mut self, model: &HorizonModel, moves: &[Move]) {
        let h = moves.len().min(MAX_HORIZON);
        model.roll_out(&moves[..h], &mut self.radial, &mut self.headings);
        for j in 0..h {
            let pos = self.radial[j];
            let r = pos.length();
            self.res[j] = r - model.radius_m;
            self.radial[j] = if r > 0.0 { pos / r } else { DVec2::ZERO };
        }
    }

    /// Row `j` of the Jacobian of the residuals of `moves` (`h` long, `out` `2 h` long):
    /// columns the turns `0..h`, then the speeds `h..2h`, zero beyond sample `j`.
    fn jacobian_row(&self, moves: &[Move], j: usize, dt: f64, out: &mut [f64]) {
        let h = moves.len();
        let radial = self.radial[j];
        let mut turn_sum = DVec2::ZERO;
        for i in (0..=j).rev() {
            let e = self.headings[i];
            turn_sum += moves[i].speed_m_s * e.perp();
            out[i] = dt * radial.dot(turn_sum);
            out[h + i] = dt * radial.dot(e);
        }
        for c in (j + 1)..h {
            out[c] = 0.0;
            out[h + c] = 0.0;
        }
    }
}

/// Residuals `r_j = |p_{j+1}| - R` of the plan `moves` (at most [`MAX_HORIZON`] long)
/// and their Jacobian: row `j`, columns the turns `0..h`, then the speeds `h..2h`.
#[cfg(test)]
fn linearise(
    model: &HorizonModel,
    moves: &[Move],
    res: &mut [f64; MAX_HORIZON],
    jac: &mut [[f64; 2 * MAX_HORIZON]; MAX_HORIZON],
) {
    let h = moves.len().min(MAX_HORIZON);
    let mut lin = HorizonScratch::new().lin;
    lin.update(model, &moves[..h]);
    for j in 0..h {
        res[j] = lin.res[j];
        lin.jacobian_row(&moves[..h], j, model.dt_s, &mut jac[j][..2 * h]);
    }
}

/// Value and limits of variable `c` (turns `0..h`, then speeds).
fn bounds(model: &HorizonModel, moves: &[Move], c: usize) -> (f64, f64, f64) {
    let h = moves.len();
    if c < h {
        let b = model.turn_bound_rad(moves[c].speed_m_s);
        (moves[c].turn_rad, -b, b)
    } else {
        let (lo, hi) = speed_band(&model.limits);
        (moves[c - h].speed_m_s, lo, hi)
    }
}

/// Solves `a x = b` for the symmetric positive definite `a` of `b.len() = n` rows, given
/// as its lower triangle row by row (`n (n + 1) / 2` entries), in place (Cholesky; `a`
/// becomes its factor, `b` becomes `x`). False if `a` is not numerically positive definite.
fn cholesky_solve(a: &mut [f64], b: &mut [f64]) -> bool {
    let n = b.len();
    let dot = |x: &[f64], y: &[f64]| x.iter().zip(y).map(|(p, q)| p * q).sum::<f64>();
    for j in 0..n {
        let rj = tri_index(j, 0);
        let d = a[rj + j] - dot(&a[rj..rj + j], &a[rj..rj + j]);
        if d.is_nan() || d <= 0.0 {
            return false;
        }
        let d = sqrt(d);
        a[rj + j] = d;
        for i in (j + 1)..n {
            let ri = tri_index(i, 0);
            let v = (a[ri + j] - dot(&a[ri..ri + j], &a[rj..rj + j])) / d;
            a[ri + j] = v;
        }
    }
    for i in 0..n {
        let ri = tri_index(i, 0);
        b[i] = (b[i] - dot(&a[ri..ri + i], &b[..i])) / a[ri + i];
    }
    for i in (0..n).rev() {
        let s: f64 = ((i + 1)..n).map(|k| a[tri_index(k, i)] * b[k]).sum();
        b[i] = (b[i] - s) / a[tri_index(i, i)];
    }
    true
}

/// Heading after the first move of a plan, wrapped to (-pi, pi].
pub fn first_heading_rad(model: &HorizonModel, moves: &[Move]) -> f64 {
    wrap_angle(model.heading_rad + moves.first().map_or(0.0, |m| m.turn_rad))
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    fn model(drift: DVec2) -> HorizonModel {
        HorizonModel {
            rel_pos: DVec2::new(0.0, -30.0),
            heading_rad: 0.0,
            drift_vel: drift,
            dt_s: 1.0,
            radius_m: 30.0,
            limits: crate::plus::tests::band_limits(),
        }
    }

    #[test]
    fn jacobian_matches_finite_differences() {
        let mut m = model(DVec2::new(-5.0, 1.0));
        m.dt_s = 0.7;
        let plan: Vec<Move> = (0..6)
            .map(|k| Move {
                turn_rad: 0.1 * k as f64 - 0.2,
                speed_m_s: 11.0 + k as f64,
            })
            .collect();
        let mut res = [0.0; MAX_HORIZON];
        let mut jac = [[0.0; 2 * MAX_HORIZON]; MAX_HORIZON];
        linearise(&m, &plan, &mut res, &mut jac);
        let step = 1e-6;
        for c in 0..12 {
            let residuals = |s: f64| {
                let mut p = plan.clone();
                if c < 6 {
                    p[c].turn_rad += s;
                } else {
                    p[c - 6].speed_m_s += s;
                }
                let mut r = [0.0; MAX_HORIZON];
                linearise(&m, &p, &mut r, &mut [[0.0; 2 * MAX_HORIZON]; MAX_HORIZON]);
                r
            };
            let (up, down) = (residuals(step), residuals(-step));
            for (j, row) in jac.iter().take(6).enumerate() {
                let numeric = (up[j] - down[j]) / (2.0 * step);
                assert_relative_eq!(numeric, row[c], epsilon = 1e-6, max_relative = 1e-6);
            }
        }
        // The residuals are the cost's terms.
        let sum: f64 = res[..6].iter().map(|r| r * r).sum();
        assert_relative_eq!(sum, m.cost(&plan), epsilon = 1e-9);
    }

    #[test]
    fn refine_never_raises_the_cost_and_keeps_the_limits() {
        let m = model(DVec2::new(-5.0, 0.0));
        let mut plan = [Move {
            turn_rad: 0.3,
            speed_m_s: 15.0,
        }; 16];
        let before = m.cost(&plan);
        let after = refine(&m, &mut plan);
        assert!(after < before, "{after} vs {before}");
        assert_relative_eq!(after, m.cost(&plan), epsilon = 1e-12);
        for mv in plan {
            assert!((10.0..=20.0).contains(&mv.speed_m_s));
            assert!(mv.turn_rad.abs() <= 30f64.to_radians() + 1e-15);
        }
    }

    #[test]
    fn invalid_models_leave_the_plan_projected() {
        let mut m = model(DVec2::ZERO);
        m.dt_s = f64::NAN;
        let mut plan = [Move {
            turn_rad: 9.0,
            speed_m_s: f64::NAN,
        }; 3];
        refine(&m, &mut plan);
        assert!(
            plan.iter()
                .all(|mv| mv.speed_m_s == 10.0 && mv.turn_rad.abs() < 0.6)
        );
    }

    #[test]
    fn refine_turns_onto_the_circle_and_refine_with_is_refine_bit_for_bit() {
        // Stationary target, calm air, on a 30 m circle heading north (counter-clockwise):
        // flying straight leaves the circle; the refined plan turns and stays near it.
        let model = HorizonModel {
            rel_pos: DVec2::new(30.0, 0.0),
            heading_rad: 1.7,
            drift_vel: DVec2::ZERO,
            dt_s: 1.0,
            radius_m: 30.0,
            limits: UavLimits::constant_speed(10.0, 0.5),
        };
        let mut plan = [Move {
            turn_rad: 0.0,
            speed_m_s: 10.0,
        }; 8];
        let mut with_scratch = plan;
        let straight = model.cost(&plan);
        let refined = refine(&model, &mut plan);
        assert!(refined < 0.01 * straight);
        assert!(plan.iter().all(|m| m.turn_rad > 0.0 && m.turn_rad <= 0.5));
        // The caller's working memory gives the same plan and cost, bit for bit.
        let mut scratch = HorizonScratch::new();
        assert_eq!(
            refine_with(&model, &mut with_scratch, &mut scratch),
            refined
        );
        assert_eq!(with_scratch, plan);
    }

    #[test]
    fn cost_of_one_straight_sample() {
        // Calm air, stationary target, 10 m/s: one straight sample from (30, -5) east
        // ends at (40, -5), sqrt(1625) - 30 = 10.31 m outside a 30 m circle.
        let model = HorizonModel {
            rel_pos: DVec2::new(30.0, -5.0),
            heading_rad: 0.0,
            drift_vel: DVec2::ZERO,
            dt_s: 1.0,
            radius_m: 30.0,
            limits: UavLimits::constant_speed(10.0, 0.5),
        };
        let j = model.cost(&[Move {
            turn_rad: 0.0,
            speed_m_s: 10.0,
        }]);
        assert!((j - (1625f64.sqrt() - 30.0).powi(2)).abs() < 1e-9);
    }

    #[test]
    fn plan_dt_spans_a_turn_in_max_horizon() {
        let limits = UavLimits::constant_speed(10.0, 30f64.to_radians());
        assert_eq!(plan_dt_s(&limits, 1.0), 1.0);
        assert!((plan_dt_s(&limits, 0.02) - 0.5).abs() < 1e-12); // a 12 s turn in 24 steps
    }

    #[test]
    fn full_turn_steps_capped() {
        let limits = UavLimits::constant_speed(10.0, 30f64.to_radians());
        assert_eq!(full_turn_steps(&limits, 1.0), 12);
        assert_eq!(full_turn_steps(&limits, 0.1), 24); // capped
    }
}
