//! The obstacle field: every no-fly zone of a scenario, what is known at a time, and the
//! signed clearance of flown segments.

use crate::error::PlanError;
use crate::obstacle::Obstacle;
use crate::plan::Plan;
use crate::planner::Planner;
use glam::DVec2;
use standoff_geometry::Circle;

/// All obstacles of a scenario, each with its appearance time.
///
/// # Overlapping obstacles
///
/// The paper assumes non-overlapping circles. This crate neither rejects nor merges
/// overlapping circles: both planners plan around the *union* of the discs exactly (a leg
/// crossing any disc and an arc running inside another disc are excluded), which matters
/// because inflating by the safety margin makes close obstacles overlap (the three
/// obstacles of the paper's Figure 15 all overlap once inflated by the margin of the paper's
/// UAV). A gap narrower than twice the margin is thus closed, as it should be. For the
/// paper's literal precondition, [`crate::merge_overlapping`] replaces overlapping circles by
/// enclosing circles.
#[derive(Debug, Clone, Default)]
pub struct ObstacleField {
    obstacles: Vec<Obstacle>,
}

impl ObstacleField {
    /// A field of these obstacles (each already validated by its constructor).
    pub fn new(obstacles: Vec<Obstacle>) -> Self {
        Self { obstacles }
    }

    /// All obstacles, known or not yet.
    pub fn obstacles(&self) -> &[Obstacle] {
        &self.obstacles
    }

    /// Number of obstacles.
    pub fn len(&self) -> usize {
        self.obstacles.len()
    }

    /// Whether the field has no obstacle.
    pub fn is_empty(&self) -> bool {
        self.obstacles.is_empty()
    }

    /// Bounding circles of the obstacles known at `t_s` (appeared at or before it), in input
    /// order: what the UAV plans with at that time (before inflation).
    ///
    /// Edge cases: a NaN `t_s` is no time, so no obstacle is known then (empty, see
    /// [`Obstacle::is_known_at`]); `+inf` gives every obstacle, `-inf` those known from the
    /// start. An empty field gives no circle.
    ///
    /// ```
    /// use standoff_obstacles::{Obstacle, ObstacleField};
    /// use glam::DVec2;
    /// let field = ObstacleField::new(vec![
    ///     Obstacle::circle(DVec2::ZERO, 5.0).unwrap(),
    ///     Obstacle::circle(DVec2::new(50.0, 0.0), 5.0).unwrap().appearing_at(10.0).unwrap(),
    /// ]);
    /// assert_eq!(field.known_at(0.0).len(), 1);
    /// assert_eq!(field.known_at(10.0).len(), 2);
    /// assert!(field.known_at(f64::NAN).is_empty());
    /// assert_eq!(field.known_at(f64::INFINITY).len(), 2);
    /// ```
    pub fn known_at(&self, t_s: f64) -> Vec<Circle> {
        self.obstacles
            .iter()
            .filter(|o| o.is_known_at(t_s))
            .map(Obstacle::bounding_circle)
            .collect()
    }

    /// The circles to plan with at `t_s`: [`ObstacleField::known_at`] inflated by
    /// `margin_m` (see [`crate::safety_margin_m`]). A NaN margin inflates by nothing; an
    /// infinite one gives infinite circles, which the planners reject.
    pub fn planning_circles(&self, t_s: f64, margin_m: f64) -> Vec<Circle> {
        let m = if margin_m.is_nan() {
            0.0
        } else {
            margin_m.max(0.0)
        };
        self.known_at(t_s)
            .into_iter()
            .map(|c| Circle::new(c.center, c.radius + m))
            .collect()
    }

    /// [`ObstacleField::planning_circles`] as seen from a UAV at `uav_pos`: a circle whose
    /// inflated disc contains the UAV is shrunk to pass through it (never below the obstacle's
    /// bounding circle). The margin is a buffer to be used, not a wall: a UAV that a turn or a
    /// chord has carried into it keeps planning tangentially around the obstacle, instead of
    /// being treated as inside it (which would send it radially out and reverse its turn).
    ///
    /// ```
    /// use standoff_obstacles::{Obstacle, ObstacleField};
    /// use glam::DVec2;
    /// let field = ObstacleField::new(vec![Obstacle::circle(DVec2::ZERO, 10.0).unwrap()]);
    /// assert_eq!(field.planning_circles_from(DVec2::new(14.0, 0.0), 0.0, 5.0)[0].radius, 14.0);
    /// assert_eq!(field.planning_circles_from(DVec2::new(30.0, 0.0), 0.0, 5.0)[0].radius, 15.0);
    /// assert_eq!(field.planning_circles_from(DVec2::new(3.0, 0.0), 0.0, 5.0)[0].radius, 10.0);
    /// ```
    pub fn planning_circles_from(&self, uav_pos: DVec2, t_s: f64, margin_m: f64) -> Vec<Circle> {
        let m = if margin_m.is_nan() {
            0.0
        } else {
            margin_m.max(0.0)
        };
        self.known_at(t_s)
            .into_iter()
            .map(|c| {
                let d = uav_pos.distance(c.center);
                let r = if d.is_finite() {
                    (c.radius + m).min(d.max(c.radius))
                } else {
                    c.radius + m
                };
                Circle::new(c.center, r)
            })
            .collect()
    }

    /// One planning cycle: plans with `planner` from `uav_pos` to `goal` around the
    /// obstacles known at `t_s`, inflated by `margin_m` as seen from the UAV
    /// ([`ObstacleField::planning_circles_from`]).
    /// The UAV then steers along [`crate::Path::direction_at_start`] until the next cycle.
    ///
    /// Errors: a non-finite `uav_pos`, `goal` or margin.
    ///
    /// ```
    /// use standoff_obstacles::{Obstacle, ObstacleField, Planner};
    /// use glam::DVec2;
    /// let field = ObstacleField::new(vec![Obstacle::circle(DVec2::new(50.0, 0.0), 10.0).unwrap()]);
    /// let plan = field.plan(&Planner::Exact, DVec2::ZERO, DVec2::new(100.0, 0.0), 0.0, 5.0).unwrap();
    /// assert!(!plan.is_direct());
    /// let later = field.plan(&Planner::Exact, DVec2::ZERO, DVec2::new(0.0, 100.0), 0.0, 5.0).unwrap();
    /// assert!(later.is_direct());
    /// ```
    pub fn plan(
        &self,
        planner: &Planner,
        uav_pos: DVec2,
        goal: DVec2,
        t_s: f64,
        margin_m: f64,
    ) -> Result<Plan, PlanError> {
        planner.plan(
            uav_pos,
            goal,
            &self.planning_circles_from(uav_pos, t_s, margin_m),
        )
    }

    /// Signed clearance (m) of the flown segment `a`-`b` from the real shapes of the
    /// obstacles known at `t_s`: the smallest [`Obstacle::signed_distance_to_segment`],
    /// negative when the segment enters an obstacle. `+inf` when no obstacle is known.
    ///
    /// ```
    /// use standoff_obstacles::{Obstacle, ObstacleField};
    /// use glam::DVec2;
    /// let field = ObstacleField::new(vec![Obstacle::circle(DVec2::ZERO, 5.0).unwrap()]);
    /// let c = field.segment_clearance_m(DVec2::new(-10.0, 8.0), DVec2::new(10.0, 8.0), 0.0);
    /// assert!((c - 3.0).abs() < 1e-9);
    /// assert_eq!(ObstacleField::default().segment_clearance_m(DVec2::ZERO, DVec2::X, 0.0), f64::INFINITY);
    /// ```
    pub fn segment_clearance_m(&self, a: DVec2, b: DVec2, t_s: f64) -> f64 {
        self.obstacles
            .iter()
            .filter(|o| o.is_known_at(t_s))
            .map(|o| o.signed_distance_to_segment(a, b))
            .fold(f64::INFINITY, f64::min)
    }

    /// Signed clearance (m) of the point `p` from the real shapes known at `t_s`
    /// (negative inside); `+inf` when none is known.
    pub fn point_clearance_m(&self, p: DVec2, t_s: f64) -> f64 {
        self.obstacles
            .iter()
            .filter(|o| o.is_known_at(t_s))
            .map(|o| o.signed_distance_to_point(p))
            .fold(f64::INFINITY, f64::min)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_abs_diff_eq;

    #[test]
    fn clearance_ignores_obstacles_not_yet_known_and_sees_polygons() {
        let square = [
            DVec2::new(20.0, -1.0),
            DVec2::new(22.0, -1.0),
            DVec2::new(22.0, 1.0),
            DVec2::new(20.0, 1.0),
        ];
        let field = ObstacleField::new(vec![
            Obstacle::circle(DVec2::ZERO, 1.0)
                .unwrap()
                .appearing_at(5.0)
                .unwrap(),
            Obstacle::convex_polygon(&square).unwrap(),
        ]);
        let (a, b) = (DVec2::new(-5.0, 0.0), DVec2::new(10.0, 0.0));
        assert_abs_diff_eq!(field.segment_clearance_m(a, b, 0.0), 10.0, epsilon = 1e-9);
        assert!(field.segment_clearance_m(a, b, 5.0) < 0.0);
        assert_abs_diff_eq!(
            field.point_clearance_m(DVec2::new(21.0, 0.0), 0.0),
            -1.0,
            epsilon = 1e-9
        );
    }

    #[test]
    fn field_and_plans_can_be_shared_across_threads() {
        fn send_sync<T: Send + Sync + Clone + std::fmt::Debug>() {}
        send_sync::<ObstacleField>();
        send_sync::<Obstacle>();
        send_sync::<Plan>();
        send_sync::<Planner>();
    }

    #[test]
    fn planning_circles_are_inflated() {
        let field = ObstacleField::new(vec![Obstacle::circle(DVec2::ZERO, 1.0).unwrap()]);
        assert_eq!(field.planning_circles(0.0, 2.5)[0].radius, 3.5);
        assert_eq!(field.planning_circles(0.0, f64::NAN)[0].radius, 1.0);
        assert_eq!(field.planning_circles(0.0, -4.0)[0].radius, 1.0);
    }
}
