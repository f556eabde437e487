//! No-fly-zone avoidance for UAV standoff tracking: obstacle fields, the paper's
//! most-effective-obstacle planner and the exact shortest path around circles.
//!
//! Section 4 of the paper: obstacles are circles (other shapes are treated conservatively
//! through their bounding circle), known from the start or appearing during flight; each
//! planning cycle the UAV plans a path around the ones it knows and flies its first leg.
//!
//! # Catalogue
//!
//! Obstacles and fields:
//! - [`Obstacle`]: a parry2d-f64 shape with a pose ([`Obstacle::circle`],
//!   [`Obstacle::convex_polygon`], [`Obstacle::rectangle`], [`Obstacle::capsule`],
//!   [`Obstacle::from_shape`]), its [`Obstacle::bounding_circle`], its appearance time
//!   ([`Obstacle::appearing_at`]) and signed distances to points and flown segments
//!   ([`Obstacle::signed_distance_to_segment`], parry's distance and contact queries on the
//!   real shape).
//! - [`ObstacleField`]: [`ObstacleField::known_at`] (circles known at a time),
//!   [`ObstacleField::planning_circles`] (inflated), [`ObstacleField::planning_circles_from`]
//!   (inflated as seen from the UAV: the margin is a buffer), [`ObstacleField::plan`] (one
//!   planning cycle), [`ObstacleField::segment_clearance_m`]
//!   (signed clearance of a flown segment, negative inside; the simulator's
//!   `min_obstacle_clearance_m`). Overlapping circles are planned around as their union; see
//!   [`ObstacleField`] for why, and [`merge_overlapping`] / [`enclosing_circle`] for the
//!   paper's non-overlapping precondition.
//! - [`safety_margin_m`]: the inflation that keeps the flown segments of a turn-limited,
//!   sampled UAV out of the real obstacle (derivation in its doc); [`wind_margin_m`], the
//!   extra for a steady wind.
//!
//! Planning:
//! - [`plan_exact`] (default): A* over the tangent graph, the exact shortest path.
//! - [`plan_paper`] with [`PaperConfig`]: the paper's MEO forward search (eq. 20, Figure 10).
//! - [`Planner`]: either, by value; [`Plan`]: the path, the goal planned to, whether the start
//!   or goal was inside an obstacle, and the [`PlanOutcome`] (found, the paper planner's
//!   fallback to the exact one, unreachable).
//! - [`orbit_blockage`] / [`OrbitBlockage`]: where the standoff orbit runs through obstacles
//!   and the point beyond them to rejoin it.
//! - [`Path`] / [`PathPiece`]: lines and arcs with length; for guidance [`Path::course`]
//!   (the course for one sampled step), [`Path::direction_at_start`] and
//!   [`Path::first_waypoint`]; [`Path::sample`] and [`Path::point_at`] for plots and checks.
//!
//! In the loop, each planning cycle: `field.plan(&planner, uav_pos, goal, t_s, margin)`, then
//! steer along `plan.path.course(V * dt)` (turn-limited), unless `plan.is_direct()`, when
//! the guidance law can fly as without obstacles.
//!
//! # Example
//!
//! ```
//! use standoff_obstacles::{safety_margin_m, Obstacle, ObstacleField, Planner};
//! use glam::DVec2;
//!
//! // The obstacles of the paper's Figure 15, and its UAV (14 m/s, 30 deg/s, 1 s samples).
//! let field = ObstacleField::new(vec![
//!     Obstacle::circle(DVec2::new(10.0, 40.0), 45.0).unwrap(),
//!     Obstacle::circle(DVec2::new(110.0, 30.0), 50.0).unwrap(),
//!     Obstacle::circle(DVec2::new(68.0, 140.0), 50.0).unwrap(),
//! ]);
//! let margin = safety_margin_m(14.0, 30f64.to_radians(), 1.0);
//! let circles = field.planning_circles(0.0, margin);
//! let (uav_pos, goal) = (DVec2::new(-160.0, -140.0), DVec2::new(250.0, 250.0));
//! let plan = Planner::default().plan(uav_pos, goal, &circles).unwrap();
//! assert!(plan.reachable() && !plan.has_warnings());
//! assert!(plan.path.length_m >= uav_pos.distance(goal));
//! // Every flown piece keeps clear of the real obstacles.
//! for w in plan.path.sample(1.0).windows(2) {
//!     assert!(field.segment_clearance_m(w[0], w[1], 0.0) > 0.0);
//! }
//! let course = plan.path.course(14.0).unwrap(); // steer along the plan for one step
//! assert!((course.length() - 1.0).abs() < 1e-12);
//! ```

// Doctests fail on warnings too (an unused import in an example is a review finding).
#![doc(test(attr(deny(warnings))))]

mod error;
mod exact;
mod field;
mod margin;
mod merge;
mod obstacle;
mod orbit;
mod paper;
mod path;
mod plan;
mod planner;
mod problem;
mod tangents;

pub use error::{ObstacleError, PlanError};
pub use exact::plan_exact;
pub use field::ObstacleField;
pub use margin::{safety_margin_m, wind_margin_m};
pub use merge::{enclosing_circle, merge_overlapping};
pub use obstacle::Obstacle;
pub use orbit::{OrbitBlockage, orbit_blockage};
pub use paper::{PaperConfig, plan_paper};
pub use path::{Path, PathPiece};
pub use plan::{Plan, PlanOutcome};
pub use planner::Planner;

/// Re-export of parry2d-f64, so callers can build shapes for [`Obstacle::from_shape`].
pub use parry2d_f64;

/// The README's example, run as a doctest.
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
struct ReadmeDoctests;
