//! The paper's planner (section 4): most-effective-obstacle (MEO) forward search with tangent
//! detours on both sides, dependent MEOs, and the shortest complete path kept.

use crate::error::PlanError;
use crate::exact;
use crate::path::PathPiece;
use crate::plan::{Plan, PlanOutcome};
use crate::problem::Problem;
use crate::tangents::{arc_angle, directed_tangent};
use glam::DVec2;
use standoff_geometry::Circle;

/// Bounds of the paper planner's search, so that it always terminates quickly.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct PaperConfig {
    /// Most obstacles one path may go around (the depth of the forward search). Default 32.
    pub max_depth: usize,
    /// Most dependent MEOs chained while looking for a clear tangent leg (Figure 10 right:
    /// the leg to C crosses A, so A is gone around first; if that leg crosses another, ...).
    /// Default 8.
    pub max_dependent_chain: usize,
    /// Most search states expanded in total; the best path found so far is kept when it is
    /// reached. Default 20 000.
    pub max_expansions: usize,
}

impl Default for PaperConfig {
    fn default() -> Self {
        Self {
            max_depth: 32,
            max_dependent_chain: 8,
            max_expansions: 20_000,
        }
    }
}

/// The paper's obstacle avoidance (section 4): path from `start` to `goal` around `circles`
/// by the most-effective-obstacle forward search.
///
/// From the current point (the start, or the departure point towards the goal on the circle
/// just gone around), the straight path-line to the goal is intersected with every circle
/// (eq. 20 of section 4; note the paper numbers two equations (20): this is the line-circle
/// system, not the UAV-to-candidate distance of section 3.3.2). If it crosses none, the path
/// is complete. Otherwise the circle it enters first is the *most effective obstacle* (MEO)
/// and the path follows a tangent to it, on both sides (two branches). If that tangent leg
/// itself crosses another circle, that one is a *dependent MEO* (Figure 10 right) and is gone
/// around first, again on both sides, up to [`PaperConfig::max_dependent_chain`] deep. Each
/// branch continues along the circle it reached to the point where its tangent towards the
/// goal leaves it, and repeats (Figure 10 left: x1 -> x2 around A, then x2 -> y2 meets B, ...).
/// Depth-first, nearer side first, pruned when the length so far plus the straight distance
/// to the goal cannot beat the best complete path; the shortest complete path is returned.
///
/// A path never goes around the same circle twice. Overlapping circles are handled as their
/// union, as in [`crate::plan_exact`] (the paper assumes none overlap): an arc that would run
/// into an overlapping circle makes that circle the next obstacle to go around. The path is made of
/// tangent segments, arcs and outward corners, all in free space, so it is never shorter than
/// the exact planner's (the shortest path of all); it can be longer: the MEO order fixes the
/// sequence of obstacles, and the path touches every MEO even when a straight leg past it
/// to the next one would be shorter.
///
/// Replanned every cycle in closed loop, its route can jump from one cycle to the next (the
/// MEO sequence changes as the UAV moves), which is why the exact planner is the default; in
/// random fields it is longer than the exact path in about 3 % of cases (mean ratio 1.0004).
///
/// Edge cases as [`crate::plan_exact`]. If the search finds no complete path within
/// [`PaperConfig`]'s bounds (e.g. a maze where going around the MEO never clears the line to
/// the goal), the exact planner's path is returned as [`PlanOutcome::ExactFallback`] (an
/// unreachable goal stays [`PlanOutcome::Unreachable`]).
///
/// Errors: a non-finite start, goal, circle centre or radius.
///
/// ```
/// use standoff_obstacles::{plan_exact, plan_paper, PaperConfig, PlanOutcome};
/// use standoff_geometry::Circle;
/// use glam::DVec2;
/// let circles = [Circle::new(DVec2::new(0.0, 5.0), 10.0), Circle::new(DVec2::new(40.0, -5.0), 10.0)];
/// let (s, g) = (DVec2::new(-40.0, 0.0), DVec2::new(80.0, 0.0));
/// let paper = plan_paper(s, g, &circles, &PaperConfig::default()).unwrap();
/// let exact = plan_exact(s, g, &circles).unwrap();
/// assert_eq!(paper.outcome, PlanOutcome::Found);
/// assert!(exact.path.length_m <= paper.path.length_m + 1e-9);
/// ```
pub fn plan_paper(
    start: DVec2,
    goal: DVec2,
    circles: &[Circle],
    config: &PaperConfig,
) -> Result<Plan, PlanError> {
    let problem = Problem::new(start, goal, circles)?;
    if problem.start().distance(problem.goal()) == 0.0 {
        return Ok(problem.finish(Vec::new(), PlanOutcome::Found));
    }
    let mut search = Search {
        p: &problem,
        cfg: config,
        used: vec![false; problem.n],
        pieces: Vec::new(),
        best: None,
        expansions: 0,
    };
    let s = problem.start_index();
    search.visit(s, 1.0, problem.start(), 0.0, 0);
    match search.best {
        Some((_, pieces)) => Ok(problem.finish(pieces, PlanOutcome::Found)),
        None => {
            let mut plan = exact::plan_exact(start, goal, circles)?;
            if plan.reachable() {
                plan.outcome = PlanOutcome::ExactFallback;
            }
            Ok(plan)
        }
    }
}

/// A tangent leg from the current circle to a circle to go around.
struct Leg {
    to: usize,
    dir: f64,
    depart: DVec2,
    arrive: DVec2,
    cost: f64,
}

struct Search<'a> {
    p: &'a Problem,
    cfg: &'a PaperConfig,
    used: Vec<bool>,
    pieces: Vec<PathPiece>,
    best: Option<(f64, Vec<PathPiece>)>,
    expansions: usize,
}

impl Search<'_> {
    fn best_len(&self) -> f64 {
        self.best.as_ref().map_or(f64::INFINITY, |b| b.0)
    }

    /// Arc of circle `i` from `from` to `to` in direction `dir` as a piece (none for a point).
    fn arc(&self, i: usize, from: DVec2, to: DVec2, dir: f64) -> Option<PathPiece> {
        let circle = self.p.all[i];
        (circle.radius > 0.0 && from != to).then_some(PathPiece::Arc {
            circle,
            from,
            to,
            ccw: dir > 0.0,
        })
    }

    /// The ways to leave circle `i` (at `point`, travelling `dir`) on a straight leg tangent
    /// to circle `to` on side `side`: `[0]` along the circle to the departure point of the
    /// tangent (an arc, then the leg), `[1]` straight from `point` itself (a corner, as the
    /// paper's polyline x1 -> x2 -> x3 of Figure 10 has; only from a circle, and only if the
    /// leg points out of it). Each with the first circle its leg crosses, if any.
    fn departures(
        &self,
        i: usize,
        dir: f64,
        point: DVec2,
        to: usize,
        side: f64,
    ) -> [Option<Departure>; 2] {
        let p = self.p;
        let from = p.all[i];
        let arc = directed_tangent(&from, dir, &p.all[to], side).map(|(q, t)| {
            let angle = if from.radius > 0.0 {
                arc_angle(from.center, point, q, dir)
            } else {
                0.0
            };
            // An arc running into an overlapping circle is blocked by that circle: it is
            // the one to go around next.
            let blocker = p
                .arc_blocker(i, point, angle, dir)
                .or_else(|| p.first_blocker(q, t, i, to));
            Departure {
                depart: q,
                arrive: t,
                cost: from.radius * angle + q.distance(t),
                blocker,
            }
        });
        let corner = (from.radius > 0.0)
            .then(|| directed_tangent(&Circle::new(point, 0.0), 1.0, &p.all[to], side))
            .flatten()
            .and_then(|(_, t)| {
                let blocker = p.first_blocker(point, t, usize::MAX, to);
                // A leg into the circle it leaves is no way out.
                (blocker != Some(i)).then(|| Departure {
                    depart: point,
                    arrive: t,
                    cost: point.distance(t),
                    blocker,
                })
            });
        [arc, corner]
    }

    /// Search state: on circle `i` (or the start), travelling `dir`, at `point`, `g` metres
    /// flown, `depth` circles gone around.
    fn visit(&mut self, i: usize, dir: f64, point: DVec2, g: f64, depth: usize) {
        self.expansions += 1;
        if self.expansions > self.cfg.max_expansions {
            return;
        }
        let (goal, gi) = (self.p.goal(), self.p.goal_index());
        let ways = self.departures(i, dir, point, gi, 1.0);
        // The path-line to the goal is clear: a complete path.
        let clear = ways
            .iter()
            .flatten()
            .filter(|w| w.blocker.is_none())
            .min_by(|a, b| a.cost.total_cmp(&b.cost));
        if let Some(w) = clear {
            if g + w.cost < self.best_len() {
                let mut pieces = self.pieces.clone();
                pieces.extend(self.arc(i, point, w.depart, dir));
                pieces.push(PathPiece::Line {
                    from: w.depart,
                    to: goal,
                });
                self.best = Some((g + w.cost, pieces));
            }
            return;
        }
        // Otherwise the circle the path-line enters first is the most effective obstacle.
        let Some(meo) = ways.iter().flatten().find_map(|w| w.blocker) else {
            return;
        };
        if depth >= self.cfg.max_depth {
            return;
        }
        let mut legs = Vec::new();
        let mut chain = Vec::new();
        self.legs_to(i, dir, point, meo, &mut chain, &mut legs);
        legs.sort_by(|a, b| {
            (a.cost + a.arrive.distance(goal)).total_cmp(&(b.cost + b.arrive.distance(goal)))
        });
        for leg in legs {
            if self.used[leg.to] || g + leg.cost + leg.arrive.distance(goal) >= self.best_len() {
                continue;
            }
            let mark = self.pieces.len();
            if let Some(a) = self.arc(i, point, leg.depart, dir) {
                self.pieces.push(a);
            }
            self.pieces.push(PathPiece::Line {
                from: leg.depart,
                to: leg.arrive,
            });
            self.used[leg.to] = true;
            self.visit(leg.to, leg.dir, leg.arrive, g + leg.cost, depth + 1);
            self.used[leg.to] = false;
            self.pieces.truncate(mark);
        }
    }

    /// Clear tangent legs from circle `i` (direction `dir`, at `point`) around `target`, on
    /// both sides (the cheaper of [`Search::departures`]); a leg blocked by another circle
    /// makes that one the (dependent) target.
    fn legs_to(
        &self,
        i: usize,
        dir: f64,
        point: DVec2,
        target: usize,
        chain: &mut Vec<usize>,
        out: &mut Vec<Leg>,
    ) {
        chain.push(target);
        for side in [1.0, -1.0] {
            let ways = self.departures(i, dir, point, target, side);
            let clear = ways
                .iter()
                .flatten()
                .filter(|w| w.blocker.is_none())
                .min_by(|a, b| a.cost.total_cmp(&b.cost));
            if let Some(w) = clear {
                let leg = Leg {
                    to: target,
                    dir: side,
                    depart: w.depart,
                    arrive: w.arrive,
                    cost: w.cost,
                };
                match out.iter_mut().find(|l| l.to == target && l.dir == side) {
                    Some(old) if old.cost > leg.cost => *old = leg,
                    Some(_) => {}
                    None => out.push(leg),
                }
                continue;
            }
            if let Some(dep) = ways.iter().flatten().find_map(|w| w.blocker)
                && !chain.contains(&dep)
                && chain.len() < self.cfg.max_dependent_chain
            {
                self.legs_to(i, dir, point, dep, chain, out);
            }
        }
        chain.pop();
    }
}

/// One way of leaving a circle: departure point, arrival point, cost (arc + leg), and the
/// first circle the leg crosses.
struct Departure {
    depart: DVec2,
    arrive: DVec2,
    cost: f64,
    blocker: Option<usize>,
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::plan_exact;
    use approx::assert_abs_diff_eq;

    #[test]
    fn single_obstacle_matches_the_exact_planner() {
        let c = [Circle::new(DVec2::ZERO, 10.0)];
        let (s, g) = (DVec2::new(-30.0, 1.0), DVec2::new(30.0, 0.0));
        let a = plan_paper(s, g, &c, &PaperConfig::default()).unwrap();
        let b = plan_exact(s, g, &c).unwrap();
        assert_ne!(a.outcome, PlanOutcome::ExactFallback);
        assert_abs_diff_eq!(a.path.length_m, b.path.length_m, epsilon = 1e-9);
    }

    /// Figure 10 right: the path-line crosses only C, but the tangent leg to C crosses A,
    /// which must be gone around first.
    #[test]
    fn dependent_meo_is_avoided() {
        let circle_c = Circle::new(DVec2::new(60.0, 0.0), 15.0);
        let circle_a = Circle::new(DVec2::new(30.0, 14.0), 8.0);
        let circle_b = Circle::new(DVec2::new(30.0, -14.0), 8.0);
        let circles = [circle_c, circle_a, circle_b];
        let (s, g) = (DVec2::ZERO, DVec2::new(120.0, 0.0));
        let plan = plan_paper(s, g, &circles, &PaperConfig::default()).unwrap();
        assert_ne!(plan.outcome, PlanOutcome::ExactFallback);
        for q in plan.path.sample(0.2) {
            for c in &circles {
                assert!(c.signed_distance(q) > -1e-6, "{q} inside {c:?}");
            }
        }
        let exact = plan_exact(s, g, &circles).unwrap();
        assert!(exact.path.length_m <= plan.path.length_m + 1e-9);
    }

    /// Figure 10 left: the path-line crosses A and B; A (entered first) is the MEO, then the
    /// line from A's departure point meets B: the path goes round A, then B, then to the goal.
    #[test]
    fn independent_meos_are_gone_around_in_order() {
        let circle_a = Circle::new(DVec2::new(40.0, 3.0), 12.0);
        let circle_b = Circle::new(DVec2::new(100.0, -3.0), 12.0);
        let (s, g) = (DVec2::ZERO, DVec2::new(140.0, 0.0));
        let plan = plan_paper(s, g, &[circle_b, circle_a], &PaperConfig::default()).unwrap();
        assert_ne!(plan.outcome, PlanOutcome::ExactFallback);
        let arcs: Vec<Circle> = plan
            .path
            .pieces
            .iter()
            .filter_map(|p| match p {
                PathPiece::Arc { circle, .. } => Some(*circle),
                PathPiece::Line { .. } => None,
            })
            .collect();
        assert_eq!(arcs, vec![circle_a, circle_b]);
        // Line, arc, line, arc, line: x1 -> x2 -> x3 -> y3 of Figure 10.
        assert_eq!(plan.path.pieces.len(), 5);
    }

    #[test]
    fn exhausted_budget_falls_back_to_exact() {
        let circles = [Circle::new(DVec2::new(50.0, 0.0), 10.0)];
        let cfg = PaperConfig {
            max_expansions: 0,
            ..PaperConfig::default()
        };
        let plan = plan_paper(DVec2::ZERO, DVec2::new(100.0, 0.0), &circles, &cfg).unwrap();
        assert_eq!(plan.outcome, PlanOutcome::ExactFallback);
        assert!(plan.path.length_m > 100.0);
    }
}
