//! The planner choice ([`Planner`]): the exact planner or the paper's, by value, on top of
//! both.

use crate::error::PlanError;
use crate::plan::Plan;
use crate::{exact, paper};
use glam::DVec2;
use standoff_geometry::Circle;

/// Which planner to use.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub enum Planner {
    /// The exact shortest path among the circles ([`crate::plan_exact`]); the default.
    #[default]
    Exact,
    /// The paper's most-effective-obstacle forward search ([`crate::plan_paper`]).
    Paper(paper::PaperConfig),
}

impl Planner {
    /// Plans from `start` to `goal` around `circles` with this planner: [`crate::plan_exact`]
    /// or [`crate::plan_paper`] (edge cases as theirs: start or goal inside a circle, start ==
    /// goal, an enclosed goal all give a defined [`Plan`], see its fields).
    ///
    /// # Errors
    ///
    /// - [`PlanError::NonFinitePoint`] when `start` or `goal` has a NaN or infinite
    ///   coordinate.
    /// - [`PlanError::NonFiniteCircle`] when a circle has a NaN or infinite centre coordinate
    ///   or radius (a negative radius is a point, as [`Circle::effective_radius`] reads it).
    ///
    /// ```
    /// use standoff_obstacles::{PlanError, Planner};
    /// use standoff_geometry::Circle;
    /// use glam::DVec2;
    /// let circles = [Circle::new(DVec2::new(50.0, 0.0), 10.0)];
    /// let plan = Planner::default().plan(DVec2::ZERO, DVec2::new(100.0, 0.0), &circles).unwrap();
    /// assert!(plan.path.length_m > 100.0);
    /// assert!(matches!(
    ///     Planner::default().plan(DVec2::NAN, DVec2::ZERO, &circles),
    ///     Err(PlanError::NonFinitePoint { what: "start", .. })
    /// ));
    /// ```
    pub fn plan(&self, start: DVec2, goal: DVec2, circles: &[Circle]) -> Result<Plan, PlanError> {
        match self {
            Planner::Exact => exact::plan_exact(start, goal, circles),
            Planner::Paper(cfg) => paper::plan_paper(start, goal, circles, cfg),
        }
    }
}
