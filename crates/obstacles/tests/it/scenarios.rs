//! The paper's Figure 15 obstacle layout and the edge cases of issue 6.

use crate::common::path_clearance;
use glam::DVec2;
use standoff_geometry::Circle;
use standoff_obstacles::{
    Obstacle, ObstacleField, PaperConfig, PlanError, PlanOutcome, Planner, merge_overlapping,
    plan_exact, plan_paper, safety_margin_m,
};

fn fig15() -> ObstacleField {
    ObstacleField::new(vec![
        Obstacle::circle(DVec2::new(10.0, 40.0), 45.0).unwrap(),
        Obstacle::circle(DVec2::new(110.0, 30.0), 50.0).unwrap(),
        Obstacle::circle(DVec2::new(68.0, 140.0), 50.0).unwrap(),
    ])
}

/// Figure 15's obstacles do not overlap, but do once inflated by the paper UAV's margin;
/// both planners then go round the union, and the real obstacles keep the margin.
#[test]
fn fig15_layout_is_planned_around_as_a_union() {
    let field = fig15();
    let raw = field.known_at(0.0);
    assert_eq!(
        merge_overlapping(&raw).len(),
        3,
        "the paper's obstacles do not overlap"
    );
    let margin = safety_margin_m(14.0, 30f64.to_radians(), 1.0);
    let circles = field.planning_circles(0.0, margin);
    assert_eq!(
        merge_overlapping(&circles).len(),
        1,
        "inflated, they all overlap"
    );
    // Panel (a): UAV at (-160, -140); a goal on the far side of the group.
    let (start, goal) = (DVec2::new(-160.0, -140.0), DVec2::new(200.0, 260.0));
    let exact = plan_exact(start, goal, &circles).unwrap();
    let paper = plan_paper(start, goal, &circles, &PaperConfig::default()).unwrap();
    for plan in [&exact, &paper] {
        assert!(plan.reachable() && !plan.has_warnings());
        assert!(path_clearance(&plan.path, &circles) > -1e-6);
        for w in plan.path.sample(0.5).windows(2) {
            assert!(field.segment_clearance_m(w[0], w[1], 0.0) >= margin - 1e-3);
        }
    }
    assert!(exact.path.length_m <= paper.path.length_m + 1e-9);
    assert!(exact.path.length_m > start.distance(goal));
}

/// The paper's planner handles the overlapping inflated circles of Figure 15 itself (an arc
/// blocked by an overlapping circle makes that circle the next MEO) for goals all round the
/// group, from both of the paper's UAV start points: no fallback to the exact planner.
#[test]
fn fig15_paper_planner_needs_no_fallback() {
    let field = fig15();
    let margin = safety_margin_m(14.0, 30f64.to_radians(), 1.0);
    for start in [DVec2::new(-160.0, -140.0), DVec2::new(500.0, 200.0)] {
        for k in 0..24 {
            let goal = DVec2::new(60.0, 70.0)
                + DVec2::from_angle(k as f64 * std::f64::consts::TAU / 24.0) * 260.0;
            let paper = field
                .plan(
                    &Planner::Paper(PaperConfig::default()),
                    start,
                    goal,
                    0.0,
                    margin,
                )
                .unwrap();
            let exact = field
                .plan(&Planner::Exact, start, goal, 0.0, margin)
                .unwrap();
            assert_ne!(
                paper.outcome,
                PlanOutcome::ExactFallback,
                "{start} -> {goal}"
            );
            assert!(exact.path.length_m <= paper.path.length_m + 1e-9);
        }
    }
}

/// A goal inside an obstacle (the target drove in) is moved to the boundary and flagged; a
/// UAV inside one leaves it radially first.
#[test]
fn start_or_goal_inside_is_flagged_and_handled() {
    let circles = [Circle::new(DVec2::ZERO, 50.0)];
    let plan = plan_exact(DVec2::new(-200.0, 0.0), DVec2::new(10.0, 0.0), &circles).unwrap();
    assert!(plan.goal_inside && !plan.start_inside && plan.reachable());
    assert!((plan.goal - DVec2::new(50.0, 0.0)).length() < 1e-9);
    let plan = plan_exact(DVec2::new(0.0, 20.0), DVec2::new(0.0, 300.0), &circles).unwrap();
    assert!(plan.start_inside);
    let d = plan.path.direction_at_start().unwrap();
    assert!((d - DVec2::Y).length() < 1e-12);
    assert!((plan.path.length_m - 280.0).abs() < 1e-9);
    assert_eq!(plan.path.first_waypoint(), Some(DVec2::new(0.0, 50.0)));
}

#[test]
fn bad_input_is_an_error_naming_the_value() {
    let err = plan_exact(DVec2::new(f64::NAN, 1.0), DVec2::ZERO, &[]).unwrap_err();
    assert_eq!(err.to_string(), "start must be finite, got (NaN, 1)");
    let err = Planner::default()
        .plan(
            DVec2::ZERO,
            DVec2::X,
            &[Circle {
                center: DVec2::ZERO,
                radius: f64::NAN,
            }],
        )
        .unwrap_err();
    assert!(matches!(err, PlanError::NonFiniteCircle { index: 0, .. }));
}
