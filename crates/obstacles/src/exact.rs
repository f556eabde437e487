//! The exact planner: shortest path among circles by A* over the tangent graph.

use crate::error::PlanError;
use crate::path::PathPiece;
use crate::plan::{Plan, PlanOutcome};
use crate::problem::Problem;
use crate::tangents::{directed_tangent, fast_arc_angle};
use glam::DVec2;
use standoff_geometry::Circle;
use std::cmp::Ordering;
use std::collections::{BinaryHeap, HashMap};
use std::hash::{BuildHasherDefault, Hasher};

/// Per-tangent-point bookkeeping: best cost queued, settled, segment check cache.
#[derive(Clone, Copy)]
struct Entry {
    best: f64,
    settled: bool,
    /// 0 = not checked, 1 = clear, 2 = blocked.
    segment: u8,
}

const FRESH: Entry = Entry {
    best: f64::INFINITY,
    settled: false,
    segment: 0,
};

/// Multiplicative hasher for the packed `u64` keys (the default SipHash is needlessly slow
/// here, and a flat table of all `4 (n + 2)^2` keys costs more to clear than to search).
#[derive(Default)]
struct KeyHasher(u64);

impl Hasher for KeyHasher {
    fn finish(&self) -> u64 {
        self.0
    }
    fn write(&mut self, bytes: &[u8]) {
        for &b in bytes {
            self.0 = (self.0.rotate_left(8) ^ u64::from(b)).wrapping_mul(0x9e37_79b9_7f4a_7c15);
        }
    }
    fn write_u64(&mut self, k: u64) {
        self.0 = (k ^ (k >> 29)).wrapping_mul(0x9e37_79b9_7f4a_7c15);
    }
}

/// Tangent-point table, keyed by [`key`].
struct Table(HashMap<u64, Entry, BuildHasherDefault<KeyHasher>>);

impl Table {
    fn new() -> Self {
        Table(HashMap::with_capacity_and_hasher(
            1024,
            BuildHasherDefault::default(),
        ))
    }
    fn get(&self, k: u64) -> Entry {
        self.0.get(&k).copied().unwrap_or(FRESH)
    }
    fn get_mut(&mut self, k: u64) -> &mut Entry {
        self.0.entry(k).or_insert(FRESH)
    }
}

/// Shortest path from `start` to `goal` that stays out of the interiors of `circles`.
///
/// The shortest path among discs is made of tangent segments (start and goal to a circle,
/// and the outer and inner bitangents between circles) and arcs of the circles between
/// tangent points. This planner searches that *tangent graph* with A* (heuristic: straight
/// distance to the goal, which is consistent because every edge is at least as long as its
/// chord). Edges are generated lazily when a node is expanded: nodes are tangent points
/// `(circle, direction of travel, point)`; an edge is an arc along the node's circle from the
/// node's point to a departure point, then the tangent segment to the next circle (or the
/// goal). A candidate edge is queued with the chord instead of the arc (a lower bound, so A*
/// stays exact); when popped, its arc is priced and checked against overlapping circles and
/// it is queued again at its true cost; when popped again, its segment is checked against
/// all circles (once per tangent point). So only edges that A* would use are checked. The
/// result is exact for any set of circles, overlapping or not (around overlaps it is the
/// shortest path around their union).
///
/// Edge cases (see [`Plan`]): start inside a circle: leaves straight to the nearest free
/// point first (`start_inside`); goal inside: the goal is moved to the nearest free point
/// (`goal_inside`); start == goal: empty path; goal enclosed by overlapping circles: empty
/// path, [`PlanOutcome::Unreachable`]. Circles with radius `<= 1e-6` m are ignored; a leg may graze a
/// circle by at most `1e-6` m.
///
/// Cost: each expansion generates `4 n + 1` candidate edges (about 0.1-0.5 ms for 50
/// circles, see the crate's bench). It always terminates: each of the at most `4 n (n + 1)`
/// tangent points is expanded at most once.
///
/// Errors: a non-finite start, goal, circle centre or radius.
///
/// ```
/// use standoff_obstacles::plan_exact;
/// use standoff_geometry::Circle;
/// use glam::DVec2;
/// let circles = [Circle::new(DVec2::ZERO, 10.0)];
/// let plan = plan_exact(DVec2::new(-20.0, 0.0), DVec2::new(20.0, 0.0), &circles).unwrap();
/// // Two tangents of length sqrt(300) and an arc of 60 degrees on the radius-10 circle.
/// let expected = 2.0 * 300f64.sqrt() + 10.0 * std::f64::consts::PI / 3.0;
/// assert!((plan.path.length_m - expected).abs() < 1e-9);
/// assert_eq!(plan.path.pieces.len(), 3);
/// ```
pub fn plan_exact(start: DVec2, goal: DVec2, circles: &[Circle]) -> Result<Plan, PlanError> {
    let problem = Problem::new(start, goal, circles)?;
    Ok(match search(&problem) {
        Some(pieces) => problem.finish(pieces, PlanOutcome::Found),
        None => problem.finish(Vec::new(), PlanOutcome::Unreachable),
    })
}

/// A settled tangent point.
struct Node {
    circle: usize,
    dir: f64,
    point: DVec2,
    g: f64,
    parent: usize,
    /// Departure point on the parent's circle.
    depart: DVec2,
}

/// A candidate edge waiting in the queue.
struct Cand {
    f: f64,
    /// Whether `g` includes the exact arc (else the chord, a lower bound).
    refined: bool,
    g: f64,
    parent: usize,
    to: usize,
    to_dir: f64,
    depart: DVec2,
    arrive: DVec2,
    key: u64,
}

impl PartialEq for Cand {
    fn eq(&self, other: &Self) -> bool {
        self.f.total_cmp(&other.f) == Ordering::Equal
    }
}
impl Eq for Cand {}
impl PartialOrd for Cand {
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}
impl Ord for Cand {
    fn cmp(&self, other: &Self) -> Ordering {
        // Min-heap on f.
        other.f.total_cmp(&self.f)
    }
}

const DIRS: [f64; 2] = [1.0, -1.0];

fn dir_bit(d: f64) -> u64 {
    u64::from(d < 0.0)
}

/// Key of the tangent point reached by leaving `from` (direction `from_dir`) for `to`
/// (direction `to_dir`): the point depends on these four only.
fn key(m: usize, from: usize, from_dir: f64, to: usize, to_dir: f64) -> u64 {
    (((from as u64 * 2 + dir_bit(from_dir)) * m as u64 + to as u64) * 2) + dir_bit(to_dir)
}

fn search(p: &Problem) -> Option<Vec<PathPiece>> {
    let goal = p.goal();
    let (s, gi, m) = (p.start_index(), p.goal_index(), p.n + 2);
    if p.start().distance(goal) == 0.0 {
        return Some(Vec::new());
    }
    let mut nodes = vec![Node {
        circle: s,
        dir: 1.0,
        point: p.start(),
        g: 0.0,
        parent: usize::MAX,
        depart: p.start(),
    }];
    let mut table = Table::new();
    let mut heap = BinaryHeap::new();
    expand(p, &nodes, 0, m, goal, &mut table, &mut heap);
    while let Some(mut c) = heap.pop() {
        let entry = table.get_mut(c.key);
        if entry.settled {
            continue;
        }
        if !c.refined {
            // Queued with the chord as a lower bound of the arc: now price the arc exactly
            // and check it, and queue the candidate again at its true cost.
            let parent = &nodes[c.parent];
            let from = &p.all[parent.circle];
            let angle = fast_arc_angle(from.center, parent.point, c.depart, parent.dir);
            let g = parent.g + from.radius * angle + c.depart.distance(c.arrive);
            if entry.best <= g || !p.arc_clear(parent.circle, parent.point, angle, parent.dir) {
                continue;
            }
            entry.best = g;
            c.f += g - c.g;
            c.g = g;
            c.refined = true;
            heap.push(c);
            continue;
        }
        if c.g > entry.best {
            continue; // a cheaper copy of this candidate was queued since
        }
        if entry.segment == 0 {
            let parent_circle = nodes[c.parent].circle;
            let clear = p.segment_clear(c.depart, c.arrive, parent_circle, c.to);
            entry.segment = if clear { 1 } else { 2 };
        }
        if entry.segment == 2 {
            continue;
        }
        entry.settled = true;
        nodes.push(Node {
            circle: c.to,
            dir: c.to_dir,
            point: c.arrive,
            g: c.g,
            parent: c.parent,
            depart: c.depart,
        });
        let idx = nodes.len() - 1;
        if c.to == gi {
            return Some(reconstruct(p, &nodes, idx));
        }
        expand(p, &nodes, idx, m, goal, &mut table, &mut heap);
    }
    None
}

fn expand(
    p: &Problem,
    nodes: &[Node],
    idx: usize,
    m: usize,
    goal: DVec2,
    table: &mut Table,
    heap: &mut BinaryHeap<Cand>,
) {
    let node = &nodes[idx];
    let from = &p.all[node.circle];
    let mut push = |to: usize, to_dir: f64| {
        let Some((q, t)) = directed_tangent(from, node.dir, &p.all[to], to_dir) else {
            return;
        };
        // Without an arc (leaving a point, or a zero turn) the cost is exact at once;
        // otherwise the chord is a lower bound, refined when the candidate is popped.
        let chord = node.point.distance(q);
        let refined = from.radius <= 0.0 || chord == 0.0;
        let g = node.g + chord + q.distance(t);
        let k = key(m, node.circle, node.dir, to, to_dir);
        let entry = table.get(k);
        if entry.settled || entry.best <= g || entry.segment == 2 {
            return;
        }
        if refined {
            table.get_mut(k).best = g;
        }
        heap.push(Cand {
            f: g + t.distance(goal),
            refined,
            g,
            parent: idx,
            to,
            to_dir,
            depart: q,
            arrive: t,
            key: k,
        });
    };
    for j in 0..p.n {
        if j == node.circle {
            continue;
        }
        for d in DIRS {
            push(j, d);
        }
    }
    push(p.goal_index(), 1.0);
}

fn reconstruct(p: &Problem, nodes: &[Node], mut idx: usize) -> Vec<PathPiece> {
    let mut rev = Vec::new();
    while nodes[idx].parent != usize::MAX {
        let node = &nodes[idx];
        let parent = &nodes[node.parent];
        rev.push(PathPiece::Line {
            from: node.depart,
            to: node.point,
        });
        let circle = p.all[parent.circle];
        if circle.radius > 0.0 && parent.point != node.depart {
            rev.push(PathPiece::Arc {
                circle,
                from: parent.point,
                to: node.depart,
                ccw: parent.dir > 0.0,
            });
        }
        idx = node.parent;
    }
    rev.reverse();
    rev
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_abs_diff_eq;

    #[test]
    fn no_obstacle_is_a_straight_line() {
        let plan = plan_exact(DVec2::ZERO, DVec2::new(3.0, 4.0), &[]).unwrap();
        assert_eq!(plan.path.length_m, 5.0);
        assert!(!plan.has_warnings());
        let same = plan_exact(DVec2::ONE, DVec2::ONE, &[]).unwrap();
        assert!(same.path.is_empty() && same.reachable());
    }

    #[test]
    fn goes_through_a_wide_gap_but_around_a_narrow_one() {
        let a = Circle::new(DVec2::new(0.0, 12.0), 10.0);
        let b = Circle::new(DVec2::new(0.0, -12.0), 10.0);
        let plan = plan_exact(DVec2::new(-50.0, 0.0), DVec2::new(50.0, 0.0), &[a, b]).unwrap();
        assert_abs_diff_eq!(plan.path.length_m, 100.0, epsilon = 1e-9);
        // Inflate so they overlap: the union must be circumnavigated.
        let (a2, b2) = (a.inflated(3.0), b.inflated(3.0));
        let plan = plan_exact(DVec2::new(-50.0, 0.0), DVec2::new(50.0, 0.0), &[a2, b2]).unwrap();
        assert!(plan.path.length_m > 110.0);
        for q in plan.path.sample(0.25) {
            assert!(a2.signed_distance(q) > -1e-6 && b2.signed_distance(q) > -1e-6);
        }
    }

    #[test]
    fn enclosed_goal_is_unreachable_not_a_panic() {
        let ring: Vec<Circle> = (0..12)
            .map(|i| {
                let a = std::f64::consts::TAU * i as f64 / 12.0;
                Circle::new(DVec2::from_angle(a) * 50.0, 16.0)
            })
            .collect();
        let plan = plan_exact(DVec2::new(200.0, 0.0), DVec2::ZERO, &ring).unwrap();
        assert!(!plan.reachable());
        assert!(plan.path.is_empty());
    }

    #[test]
    fn start_and_goal_inside_get_exit_leg_and_projected_goal() {
        let c = Circle::new(DVec2::ZERO, 10.0);
        let plan = plan_exact(DVec2::new(-5.0, 0.0), DVec2::new(5.0, 0.0), &[c]).unwrap();
        assert!(plan.start_inside && plan.goal_inside);
        assert_abs_diff_eq!(plan.goal.x, 10.0, epsilon = 1e-9);
        assert_eq!(plan.path.start(), Some(DVec2::new(-5.0, 0.0)));
        let d = plan.path.direction_at_start().unwrap();
        assert_abs_diff_eq!(d.x, -1.0, epsilon = 1e-12); // radially out
        // Exit 5 m, then half the circle.
        assert_abs_diff_eq!(
            plan.path.length_m,
            5.0 + 10.0 * std::f64::consts::PI,
            epsilon = 1e-6
        );
    }
}
