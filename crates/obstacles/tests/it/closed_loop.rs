//! Closed loop: a turn-limited UAV flying the simulator's heading-then-move step along a plan
//! recomputed every sample (`ObstacleField::plan`, steering by `Path::course` over one step),
//! around obstacles inflated by `safety_margin_m`, never flies a segment into a real obstacle.
//!
//! The random-field properties use the exact planner (the default). The paper's planner is
//! flown in the fixed scenarios only: its path can jump between routes from one cycle to the
//! next (the MEO sequence changes as the UAV moves), and a jump to the far side of a close
//! obstacle is the case `safety_margin_m` does not cover.

use crate::common::{field, outside, point};
use glam::DVec2;
use proptest::prelude::*;
use standoff_geometry::Circle;
use standoff_obstacles::{
    Obstacle, ObstacleField, PaperConfig, Planner, safety_margin_m, wind_margin_m,
};
use std::f64::consts::PI;

const SPEED_M_S: f64 = 14.0;
const DT_S: f64 = 1.0;

/// Wraps to (-pi, pi].
fn wrap(a: f64) -> f64 {
    let w = a.rem_euclid(2.0 * PI);
    if w > PI { w - 2.0 * PI } else { w }
}

/// Flies from `start` (heading `heading`) to `goal`; returns the smallest signed clearance
/// of the flown segments from the field's real shapes, and whether the goal was reached.
fn fly(
    field: &ObstacleField,
    planner: Planner,
    turn_rate: f64,
    start: DVec2,
    heading: f64,
    goal: DVec2,
) -> (f64, bool) {
    fly_to(
        field,
        planner,
        turn_rate,
        start,
        heading,
        |_| goal,
        SPEED_M_S * DT_S,
    )
}

/// As [`fly`], to a goal that moves with time; stops within `reach_m` of it.
fn fly_to(
    field: &ObstacleField,
    planner: Planner,
    turn_rate: f64,
    start: DVec2,
    heading: f64,
    goal_at: impl Fn(f64) -> DVec2,
    reach_m: f64,
) -> (f64, bool) {
    fly_in_wind(
        field,
        planner,
        turn_rate,
        start,
        heading,
        goal_at,
        reach_m,
        DVec2::ZERO,
    )
}

/// As [`fly_to`] in a steady `wind_vel`: the heading is solved from the wind triangle so
/// that the ground track runs along the plan, and the margin includes `wind_margin_m`.
#[allow(clippy::too_many_arguments)]
fn fly_in_wind(
    field: &ObstacleField,
    planner: Planner,
    turn_rate: f64,
    start: DVec2,
    mut heading: f64,
    goal_at: impl Fn(f64) -> DVec2,
    reach_m: f64,
    wind_vel: DVec2,
) -> (f64, bool) {
    let margin =
        safety_margin_m(SPEED_M_S, turn_rate, DT_S) + wind_margin_m(wind_vel.length(), turn_rate);
    let mut pos = start;
    let mut worst = f64::INFINITY;
    for k in 0..400 {
        let t_s = k as f64 * DT_S;
        let goal = goal_at(t_s);
        if pos.distance(goal) <= reach_m {
            return (worst, true);
        }
        let plan = field.plan(&planner, pos, goal, t_s, margin).unwrap();
        let desired = plan.path.course(SPEED_M_S * DT_S).map_or(heading, |d| {
            // Air velocity V h with V h + wind along d: h = (d sqrt(V^2 - c^2) - perp(d) c) / V.
            let c = d.perp_dot(wind_vel);
            let h = d * (SPEED_M_S * SPEED_M_S - c * c).max(0.0).sqrt() - d.perp() * c;
            h.y.atan2(h.x)
        });
        let max_turn = turn_rate * DT_S;
        heading = wrap(heading + wrap(desired - heading).clamp(-max_turn, max_turn));
        let next = pos + (DVec2::from_angle(heading) * SPEED_M_S + wind_vel) * DT_S;
        worst = worst.min(field.segment_clearance_m(pos, next, t_s));
        pos = next;
    }
    (worst, false)
}

fn circle_field(circles: &[Circle]) -> ObstacleField {
    ObstacleField::new(
        circles
            .iter()
            .map(|c| Obstacle::circle(c.center, c.radius).unwrap())
            .collect(),
    )
}

proptest! {
    #![proptest_config(crate::common::config(60))]

    #[test]
    fn flown_segments_never_enter_an_obstacle(
        circles in field(10),
        start in point(),
        goal in point(),
        heading in -PI..PI,
        turn_deg_s in 15.0..60.0f64,
    ) {
        let turn_rate = turn_deg_s.to_radians();
        let margin = safety_margin_m(SPEED_M_S, turn_rate, DT_S);
        let inflated: Vec<_> = circles.iter().map(|c| c.inflated(margin)).collect();
        // Start at least one margin outside the inflated discs, with any heading (room for
        // the first turn, see `safety_margin_m`); goal anywhere outside them.
        prop_assume!(outside(start, &inflated, margin) && outside(goal, &inflated, 0.0));
        let (clearance, _) = fly(&circle_field(&circles), Planner::Exact, turn_rate, start, heading, goal);
        prop_assert!(clearance >= 0.0, "clearance {clearance}");
    }
}

proptest! {
    #![proptest_config(crate::common::config(40))]

    /// In a steady wind of up to 5 m/s (a third of the airspeed) with the wind allowance
    /// added, the flown segments keep out of the obstacles too.
    #[test]
    fn flown_segments_keep_clear_in_wind(
        circles in field(8),
        start in point(),
        goal in point(),
        heading in -PI..PI,
        wind_speed in 0.0..5.0f64,
        wind_dir in -PI..PI,
    ) {
        let turn_rate = 30f64.to_radians();
        let wind_vel = DVec2::from_angle(wind_dir) * wind_speed;
        let margin = safety_margin_m(SPEED_M_S, turn_rate, DT_S) + wind_margin_m(wind_speed, turn_rate);
        let inflated: Vec<_> = circles.iter().map(|c| c.inflated(margin)).collect();
        prop_assume!(outside(start, &inflated, margin) && outside(goal, &inflated, 0.0));
        let (clearance, _) = fly_in_wind(
            &circle_field(&circles), Planner::Exact, turn_rate, start, heading, |_| goal, SPEED_M_S * DT_S, wind_vel,
        );
        prop_assert!(clearance >= 0.0, "clearance {clearance}");
    }
}

/// An obstacle that appears mid-flight, ahead of the UAV, beyond the margin: avoided.
#[test]
fn obstacle_appearing_ahead_is_avoided() {
    let turn_rate = 30f64.to_radians();
    let margin = safety_margin_m(SPEED_M_S, turn_rate, DT_S);
    // The UAV flies east along y = 0; at t = 10 s (x = 140 m) a 40 m zone appears at x = 400.
    let zone = Obstacle::circle(DVec2::new(400.0, 0.0), 40.0)
        .unwrap()
        .appearing_at(10.0)
        .unwrap();
    let field = ObstacleField::new(vec![zone]);
    assert!(400.0 - 40.0 - margin - 140.0 > margin);
    let (clearance, reached) = fly(
        &field,
        Planner::Exact,
        turn_rate,
        DVec2::ZERO,
        0.0,
        DVec2::new(800.0, 0.0),
    );
    assert!(reached);
    assert!(clearance >= 0.0, "clearance {clearance}");
    assert!(
        clearance < margin + SPEED_M_S,
        "it did go round it, not far away: {clearance}"
    );
}

/// A rectangular no-fly zone is planned around through its bounding circle, and its real
/// outline is never entered.
#[test]
fn polygon_zone_is_avoided() {
    let turn_rate = 30f64.to_radians();
    let zone = Obstacle::rectangle(DVec2::new(300.0, 10.0), DVec2::new(60.0, 20.0), 0.4).unwrap();
    let field = ObstacleField::new(vec![zone]);
    let (clearance, reached) = fly(
        &field,
        Planner::Exact,
        turn_rate,
        DVec2::ZERO,
        0.5,
        DVec2::new(600.0, 0.0),
    );
    assert!(reached);
    assert!(clearance >= 0.0, "clearance {clearance}");
}

/// Figure 15 (b)'s layout: the UAV at (500, 200) heading north chases a target leaving
/// (-200, 100) at 5 m/s heading -45 deg, past the three obstacles; the goal moves every
/// sample, and the flown segments still keep out of the obstacles.
#[test]
fn fig15b_chase_past_the_obstacles_keeps_clear() {
    let field = ObstacleField::new(vec![
        Obstacle::circle(DVec2::new(10.0, 40.0), 45.0).unwrap(),
        Obstacle::circle(DVec2::new(110.0, 30.0), 50.0).unwrap(),
        Obstacle::circle(DVec2::new(68.0, 140.0), 50.0).unwrap(),
    ]);
    let target = |t_s: f64| DVec2::new(-200.0, 100.0) + DVec2::from_angle(-PI / 4.0) * 5.0 * t_s;
    for planner in [Planner::Exact, Planner::Paper(PaperConfig::default())] {
        let (clearance, reached) = fly_to(
            &field,
            planner,
            30f64.to_radians(),
            DVec2::new(500.0, 200.0),
            PI / 2.0,
            target,
            30.0,
        );
        assert!(reached, "{planner:?}");
        assert!(clearance >= 0.0, "{planner:?}: clearance {clearance}");
    }
}
