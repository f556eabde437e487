//! Waypoint-following targets: a polyline driven on a schedule.
//!
//! Both models share one piecewise-linear schedule: the target is at waypoint `i` at time
//! `t_i`, moves at constant velocity in between and stops at the last waypoint.
//! [`TimedWaypoints`] takes the times directly; [`SpeedWaypoints`] derives them from one
//! speed per segment. Positions are computed from the elapsed time, never accumulated, so
//! waypoint `i` is reached at `t_i` to rounding (the elapsed time itself is a compensated sum
//! of the steps).

mod schedule;
mod speed;
mod timed;

pub use speed::SpeedWaypoints;
pub use timed::TimedWaypoints;
