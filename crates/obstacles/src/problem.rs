//! The set-up both planners share: input checks, a start or goal inside an obstacle, the
//! circle list, leg and arc checks against it, and the [`Plan`] of a found path.

use crate::error::PlanError;
use crate::path::{Path, PathPiece};
use crate::plan::{Plan, PlanOutcome};
use crate::tangents::{TOL_M, arc_blocked_by, arc_entry_angle, segment_blocked_by};
use glam::DVec2;
use standoff_geometry::{Circle, circle_circle_intersections};

/// A checked planning problem: start and goal outside every circle, circles kept.
pub(crate) struct Problem {
    /// Obstacle circles (radius > tolerance, none nested in another), then the start and the
    /// goal as zero-radius circles at indices `n` and `n + 1`.
    pub all: Vec<Circle>,
    /// Number of obstacle circles.
    pub n: usize,
    /// For each obstacle circle, the other circles that overlap it (for arc checks).
    pub overlapping: Vec<Vec<usize>>,
    /// The exit leg when the start was inside.
    pub prefix: Option<PathPiece>,
    pub start_inside: bool,
    pub goal_inside: bool,
}

impl Problem {
    pub(crate) fn start_index(&self) -> usize {
        self.n
    }
    pub(crate) fn goal_index(&self) -> usize {
        self.n + 1
    }
    pub(crate) fn goal(&self) -> DVec2 {
        self.all[self.n + 1].center
    }
    pub(crate) fn start(&self) -> DVec2 {
        self.all[self.n].center
    }

    /// Checks the input, drops zero-size and nested circles, moves a start or goal that is
    /// inside a circle to the nearest free point.
    pub(crate) fn new(start: DVec2, goal: DVec2, circles: &[Circle]) -> Result<Self, PlanError> {
        for (what, p) in [("start", start), ("goal", goal)] {
            if !p.is_finite() {
                return Err(PlanError::NonFinitePoint {
                    what,
                    x: p.x,
                    y: p.y,
                });
            }
        }
        for (index, c) in circles.iter().enumerate() {
            if !(c.center.is_finite() && c.radius.is_finite()) {
                return Err(PlanError::NonFiniteCircle {
                    index,
                    x: c.center.x,
                    y: c.center.y,
                    radius: c.radius,
                });
            }
        }
        let big: Vec<Circle> = circles
            .iter()
            .copied()
            .filter(|c| c.radius > TOL_M)
            .collect();
        let mut kept: Vec<Circle> = Vec::with_capacity(big.len());
        for (i, c) in big.iter().enumerate() {
            let nested = big.iter().enumerate().any(|(j, o)| {
                let d = c.center.distance(o.center);
                j != i && d + c.radius <= o.radius && (d + c.radius < o.radius || j < i)
            });
            if !nested {
                kept.push(*c);
            }
        }
        let n = kept.len();
        let overlapping = (0..n)
            .map(|i| {
                (0..n)
                    .filter(|&j| {
                        j != i
                            && kept[i].center.distance(kept[j].center)
                                < kept[i].radius + kept[j].radius
                    })
                    .collect()
            })
            .collect();
        let (free_start, start_inside) = nearest_free_point(start, &kept);
        let (free_goal, goal_inside) = nearest_free_point(goal, &kept);
        let prefix = start_inside.then_some(PathPiece::Line {
            from: start,
            to: free_start,
        });
        let mut all = kept;
        all.push(Circle::new(free_start, 0.0));
        all.push(Circle::new(free_goal, 0.0));
        Ok(Self {
            all,
            n,
            overlapping,
            prefix,
            start_inside,
            goal_inside,
        })
    }

    /// Whether the leg `a -> b` crosses any obstacle circle other than `skip_a` and `skip_b`
    /// (the circles it is tangent to); returns the blocking circle that the leg enters first.
    pub(crate) fn first_blocker(
        &self,
        a: DVec2,
        b: DVec2,
        skip_a: usize,
        skip_b: usize,
    ) -> Option<usize> {
        let mut best: Option<(f64, usize)> = None;
        for (j, c) in self.all[..self.n].iter().enumerate() {
            if j == skip_a || j == skip_b {
                continue;
            }
            if segment_blocked_by(a, b, c).is_some() {
                let t = crate::tangents::entry_parameter(a, b, c);
                if best.is_none_or(|(bt, _)| t < bt) {
                    best = Some((t, j));
                }
            }
        }
        best.map(|(_, j)| j)
    }

    /// Whether the leg `a -> b` is clear of every obstacle circle except `skip_a`, `skip_b`.
    pub(crate) fn segment_clear(&self, a: DVec2, b: DVec2, skip_a: usize, skip_b: usize) -> bool {
        self.all[..self.n]
            .iter()
            .enumerate()
            .all(|(j, c)| j == skip_a || j == skip_b || segment_blocked_by(a, b, c).is_none())
    }

    /// Whether the arc of circle `i` from `from`, turning `angle` in direction `dir`, stays
    /// out of every other circle. Always true for the start and the goal.
    pub(crate) fn arc_clear(&self, i: usize, from: DVec2, angle: f64, dir: f64) -> bool {
        if i >= self.n || angle <= 0.0 {
            return true;
        }
        self.overlapping[i]
            .iter()
            .all(|&j| !arc_blocked_by(&self.all[i], from, angle, dir, &self.all[j]))
    }

    /// The overlapping circle that the arc of circle `i` (as in [`Problem::arc_clear`]) runs
    /// into first, if any.
    pub(crate) fn arc_blocker(&self, i: usize, from: DVec2, angle: f64, dir: f64) -> Option<usize> {
        if i >= self.n || angle <= 0.0 {
            return None;
        }
        self.overlapping[i]
            .iter()
            .filter_map(|&j| {
                arc_entry_angle(&self.all[i], from, angle, dir, &self.all[j]).map(|a| (a, j))
            })
            .min_by(|x, y| x.0.total_cmp(&y.0))
            .map(|(_, j)| j)
    }

    /// The plan for `pieces` from the (free) start to the (free) goal, ended as `outcome`.
    pub(crate) fn finish(&self, pieces: Vec<PathPiece>, outcome: PlanOutcome) -> Plan {
        let mut all = Vec::with_capacity(pieces.len() + 1);
        all.extend(self.prefix);
        all.extend(pieces);
        Plan {
            path: Path::from_pieces(all),
            goal: self.goal(),
            start_inside: self.start_inside,
            goal_inside: self.goal_inside,
            outcome,
        }
    }
}

/// `p` itself if it is outside every circle (by the tolerance), else the nearest point outside
/// all of them, and whether `p` was inside.
///
/// The nearest point of the complement of a union of discs lies on the union's boundary:
/// either the radial projection of `p` onto one circle or an intersection point of two
/// circles; the nearest candidate outside every disc is taken. A `p` at a circle's centre
/// leaves eastwards. The straight line from `p` to that point runs inside the union only.
pub(crate) fn nearest_free_point(p: DVec2, circles: &[Circle]) -> (DVec2, bool) {
    let inside = |q: DVec2| {
        circles
            .iter()
            .any(|c| q.distance(c.center) < c.radius - TOL_M)
    };
    if !inside(p) {
        return (p, false);
    }
    let mut candidates: Vec<DVec2> = circles
        .iter()
        .map(|c| c.center + (p - c.center).try_normalize().unwrap_or(DVec2::X) * c.radius)
        .collect();
    for (i, a) in circles.iter().enumerate() {
        for b in &circles[i + 1..] {
            if let Some((l, r)) = circle_circle_intersections(a, b) {
                candidates.extend([l, r]);
            }
        }
    }
    let best = candidates
        .into_iter()
        .filter(|&q| !inside(q))
        .min_by(|a, b| a.distance_squared(p).total_cmp(&b.distance_squared(p)));
    let fallback = || {
        // Unreachable in exact arithmetic; beyond every circle to the east.
        let east = circles
            .iter()
            .map(|c| c.center.x + c.radius)
            .fold(p.x, f64::max);
        DVec2::new(east + 1.0, p.y)
    };
    (best.unwrap_or_else(fallback), true)
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_abs_diff_eq;

    #[test]
    fn free_point_is_radial_for_one_circle_and_a_notch_for_two() {
        let c = Circle::new(DVec2::ZERO, 10.0);
        let (q, inside) = nearest_free_point(DVec2::new(3.0, 4.0), &[c]);
        assert!(inside);
        assert_abs_diff_eq!(q.x, 6.0, epsilon = 1e-9);
        assert_abs_diff_eq!(q.y, 8.0, epsilon = 1e-9);
        let (q, inside) = nearest_free_point(DVec2::new(30.0, 0.0), &[c]);
        assert!(!inside);
        assert_eq!(q, DVec2::new(30.0, 0.0));
        // Two overlapping circles: from the middle of the lens the nearest way out is a notch.
        let b = Circle::new(DVec2::new(16.0, 0.0), 10.0);
        let (q, _) = nearest_free_point(DVec2::new(8.0, 0.0), &[c, b]);
        assert_abs_diff_eq!(q.x, 8.0, epsilon = 1e-9);
        assert_abs_diff_eq!(q.y.abs(), 6.0, epsilon = 1e-9);
    }

    #[test]
    fn nested_circles_are_dropped_and_bad_input_rejected() {
        let p = Problem::new(
            DVec2::new(-50.0, 0.0),
            DVec2::new(50.0, 0.0),
            &[
                Circle::new(DVec2::ZERO, 10.0),
                Circle::new(DVec2::X, 2.0),
                Circle::new(DVec2::ZERO, 10.0),
            ],
        )
        .unwrap();
        assert_eq!(p.n, 1);
        assert!(Problem::new(DVec2::NAN, DVec2::ZERO, &[]).is_err());
        let err = Problem::new(
            DVec2::ZERO,
            DVec2::X,
            &[Circle::new(DVec2::ZERO, f64::INFINITY)],
        );
        assert!(matches!(
            err,
            Err(PlanError::NonFiniteCircle { index: 0, .. })
        ));
    }
}
