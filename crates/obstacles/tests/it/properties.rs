//! Property tests over random non-overlapping fields: the paths avoid every obstacle, are
//! never shorter than the straight line, and the exact one is never longer than the paper's.

use crate::common::{field, outside, path_clearance, point};
use proptest::prelude::*;
use standoff_obstacles::{PaperConfig, plan_exact, plan_paper};

proptest! {
    #![proptest_config(crate::common::config(300))]

    #[test]
    fn planned_paths_avoid_obstacles_and_exact_is_shortest(
        circles in field(15),
        start in point(),
        goal in point(),
    ) {
        prop_assume!(outside(start, &circles, 0.0) && outside(goal, &circles, 0.0));
        let exact = plan_exact(start, goal, &circles).unwrap();
        let paper = plan_paper(start, goal, &circles, &PaperConfig::default()).unwrap();
        for plan in [&exact, &paper] {
            prop_assert!(plan.reachable());
            prop_assert!(!plan.start_inside && !plan.goal_inside);
            prop_assert!(path_clearance(&plan.path, &circles) > -1e-6);
            prop_assert!(plan.path.length_m >= start.distance(goal) - 1e-9);
            if start != goal {
                prop_assert!(plan.path.start().unwrap().distance(start) < 1e-9);
                prop_assert!(plan.path.end().unwrap().distance(goal) < 1e-9);
            }
            let summed: f64 = plan.path.pieces.iter().map(|p| p.length_m()).sum();
            prop_assert!((summed - plan.path.length_m).abs() < 1e-9);
        }
        prop_assert!(
            exact.path.length_m <= paper.path.length_m + 1e-6,
            "exact {} > paper {}", exact.path.length_m, paper.path.length_m
        );
    }

    /// Inflated fields overlap: both planners still keep out of the union.
    #[test]
    fn overlapping_inflated_fields_are_avoided(
        circles in field(12),
        margin in 0.0..30.0f64,
        start in point(),
        goal in point(),
    ) {
        let inflated: Vec<_> = circles.iter().map(|c| c.inflated(margin)).collect();
        prop_assume!(outside(start, &inflated, 0.0) && outside(goal, &inflated, 0.0));
        let exact = plan_exact(start, goal, &inflated).unwrap();
        let paper = plan_paper(start, goal, &inflated, &PaperConfig::default()).unwrap();
        prop_assert_eq!(exact.reachable(), paper.reachable());
        if exact.reachable() {
            prop_assert!(path_clearance(&exact.path, &inflated) > -1e-6);
            prop_assert!(path_clearance(&paper.path, &inflated) > -1e-6);
            prop_assert!(exact.path.length_m <= paper.path.length_m + 1e-6);
        }
    }

    /// Start and goal anywhere (inside obstacles too): never a panic, the path begins at the
    /// start, ends at the reported goal, and leaves the obstacles after the exit leg.
    #[test]
    fn any_start_and_goal_give_a_defined_plan(
        circles in field(10),
        start in point(),
        goal in point(),
    ) {
        let plan = plan_exact(start, goal, &circles).unwrap();
        prop_assert!(outside(plan.goal, &circles, -1e-6));
        prop_assert_eq!(plan.goal_inside, !outside(goal, &circles, -1e-6));
        if let (Some(s), Some(e)) = (plan.path.start(), plan.path.end()) {
            prop_assert!(s.distance(start) < 1e-9);
            prop_assert!(e.distance(plan.goal) < 1e-9);
        }
        let mut rest = plan.path.clone();
        if plan.start_inside {
            rest.pieces.remove(0);
        }
        prop_assert!(path_clearance(&rest, &circles) > -1e-6);
    }
}

/// Any finite input, overlapping circles included and up to continental scale: no panic, no
/// NaN, and the plan ends where it says.
fn wild_circle() -> impl Strategy<Value = standoff_geometry::Circle> {
    (-1e7..1e7f64, -1e7..1e7f64, 0.0..1e6f64)
        .prop_map(|(x, y, r)| standoff_geometry::Circle::new(glam::DVec2::new(x, y), r))
}

proptest! {
    #![proptest_config(crate::common::config(200))]

    #[test]
    fn no_panic_and_no_nan_for_wild_input(
        circles in prop::collection::vec(wild_circle(), 0..12),
        sx in -1e7..1e7f64, sy in -1e7..1e7f64, gx in -1e7..1e7f64, gy in -1e7..1e7f64,
    ) {
        let (start, goal) = (glam::DVec2::new(sx, sy), glam::DVec2::new(gx, gy));
        let cfg = PaperConfig { max_expansions: 2_000, ..PaperConfig::default() };
        for plan in [plan_exact(start, goal, &circles).unwrap(), plan_paper(start, goal, &circles, &cfg).unwrap()] {
            prop_assert!(plan.path.length_m.is_finite());
            prop_assert!(plan.goal.is_finite());
            for piece in &plan.path.pieces {
                prop_assert!(piece.start().is_finite() && piece.end().is_finite());
            }
            if plan.reachable() && !plan.path.is_empty() {
                prop_assert!(plan.path.end().unwrap().distance(plan.goal) <= 1e-6 * (1.0 + plan.goal.length()));
            }
        }
    }
}
