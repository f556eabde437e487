//! What a planner returns: the path, the goal planned to, and how planning ended ([`Plan`],
//! [`PlanOutcome`]). Both planners and the [`crate::Planner`] dispatcher use these types.

use crate::path::{Path, PathPiece};
use glam::DVec2;

/// A planned path and the warnings that came with it.
#[derive(Debug, Clone, PartialEq)]
pub struct Plan {
    /// The path from the start to [`Plan::goal`]; empty when the start already is the goal
    /// or when the goal is unreachable (see [`Plan::reachable`]).
    pub path: Path,
    /// The goal actually planned to: the requested goal, or the nearest point outside every
    /// circle when the requested goal lies inside one.
    pub goal: DVec2,
    /// The start was inside a circle: the path first leaves by the shortest straight line
    /// (radially, for a single circle) to the nearest point outside every circle.
    pub start_inside: bool,
    /// The goal was inside a circle and was moved to the nearest point outside every circle
    /// (the UAV then orbits outside the obstacle's boundary).
    pub goal_inside: bool,
    /// Whether a path was found, and by which planner.
    pub outcome: PlanOutcome,
}

/// How a planning cycle ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PlanOutcome {
    /// The planner found a path to the goal (empty when the start is the goal).
    Found,
    /// The paper's planner found no complete path within its [`crate::PaperConfig`]
    /// bounds; the path is the exact planner's. Never from the exact planner.
    ExactFallback,
    /// No path to the goal exists (it is enclosed by a ring of overlapping circles): the
    /// path is empty, or only the exit leg when the start was inside. Either planner.
    Unreachable,
}

impl Plan {
    /// Whether a path to the goal exists (false only when the goal is enclosed by a ring of
    /// overlapping circles, [`PlanOutcome::Unreachable`]).
    pub fn reachable(&self) -> bool {
        self.outcome != PlanOutcome::Unreachable
    }

    /// Whether the path is a single straight leg to the goal (no obstacle in the way, start
    /// and goal outside): guidance can fly its own law; otherwise it should follow the plan.
    pub fn is_direct(&self) -> bool {
        !self.start_inside && matches!(self.path.pieces.as_slice(), [PathPiece::Line { .. }])
    }

    /// Whether anything unusual happened (start or goal inside, unreachable, fallback).
    pub fn has_warnings(&self) -> bool {
        self.start_inside || self.goal_inside || self.outcome != PlanOutcome::Found
    }
}
