//! Totality over the whole finite range: no public function of the crate panics or returns
//! NaN for any finite input, tiny, huge (near `f64::MAX`) and ordinary values mixed
//! (obstacle constructors and clearances, outlines, enclosing and merging, both planners
//! directly and through the field, margins, orbit blockage, path queries). A result may be
//! `±inf` where the true value exceeds `f64::MAX`. Fixed seed (see `common::config`).

use glam::DVec2;
use proptest::prelude::*;
use standoff_geometry::Circle;
use standoff_obstacles::{
    Obstacle, ObstacleField, OrbitBlockage, PaperConfig, Plan, Planner, enclosing_circle,
    merge_overlapping, orbit_blockage, plan_exact, plan_paper, safety_margin_m, wind_margin_m,
};

/// Any finite f64 (normal, subnormal or zero, either sign, `±f64::MAX` included), mixed with
/// ordinary values so that shapes also overlap and block paths.
fn any_finite() -> impl Strategy<Value = f64> {
    use proptest::num::f64::{NEGATIVE, NORMAL, POSITIVE, SUBNORMAL, ZERO};
    prop_oneof![
        (POSITIVE | NEGATIVE | NORMAL | SUBNORMAL | ZERO),
        -1.0e3..1.0e3f64,
        Just(0.0),
        Just(f64::MAX),
        Just(-f64::MAX),
    ]
}

fn any_point() -> impl Strategy<Value = DVec2> {
    (any_finite(), any_finite()).prop_map(|(x, y)| DVec2::new(x, y))
}

/// A circle with any finite centre and radius, negative radii included (struct literal, so
/// the raw radius is what the functions see).
fn any_circle() -> impl Strategy<Value = Circle> {
    (any_point(), any_finite()).prop_map(|(center, radius)| Circle { center, radius })
}

/// Whether `outer` encloses `inner` (radii read as [`Circle::effective_radius`]), up to a
/// relative rounding tolerance; the distance is computed at half scale so it cannot overflow.
fn covers(outer: &Circle, inner: &Circle) -> bool {
    let (ro, ri) = (outer.effective_radius(), inner.effective_radius());
    if ro == f64::INFINITY {
        return true;
    }
    let d = outer.center * 0.5 - inner.center * 0.5;
    let half_reach = d.x.hypot(d.y) + ri * 0.5;
    let scale = outer
        .center
        .abs()
        .max_element()
        .max(inner.center.abs().max_element())
        .max(ro);
    half_reach <= ro * 0.5 + 1e-12 * scale + f64::MIN_POSITIVE
}

/// Every obstacle constructor with the same finite numbers; the ones that accept them.
fn obstacles(c: DVec2, p: DVec2, q: DVec2, r: f64, angle: f64) -> Vec<Obstacle> {
    let built = [
        Obstacle::circle(c, r),
        Obstacle::rectangle(c, p, angle),
        Obstacle::capsule(p, q, r),
        Obstacle::convex_polygon(&[c, p, q]),
        Obstacle::convex_polygon(&[c, p, q, c + DVec2::new(r, angle)]),
    ];
    built
        .into_iter()
        .filter_map(Result::ok)
        .map(|o| o.appearing_at(angle).unwrap())
        .collect()
}

/// No NaN in the plan, nor in what guidance and plotting ask of its path (`s` any finite
/// arc length or step).
fn check_plan(plan: &Plan, s: f64) -> Result<(), TestCaseError> {
    let path = &plan.path;
    prop_assert!(!path.length_m.is_nan());
    prop_assert!(!plan.goal.is_nan());
    for piece in &path.pieces {
        prop_assert!(!piece.start().is_nan() && !piece.end().is_nan());
        prop_assert!(!piece.length_m().is_nan());
        prop_assert!(!piece.point_at(s).is_nan(), "{piece:?} at {s}");
        prop_assert!(!piece.direction_at_start().is_some_and(|d| d.is_nan()));
    }
    prop_assert!(!path.point_at(s).is_some_and(|p| p.is_nan()));
    prop_assert!(!path.course(s).is_some_and(|d| d.is_nan()));
    prop_assert!(!path.direction_at_start().is_some_and(|d| d.is_nan()));
    prop_assert!(!path.first_waypoint().is_some_and(|p| p.is_nan()));
    // A coarse step keeps the sample small (the point count is capped anyway).
    let step = if s.abs() > 0.0 {
        s.abs().max(path.length_m / 64.0)
    } else {
        s
    };
    prop_assert!(path.sample(step).iter().all(|p| !p.is_nan()));
    Ok(())
}

proptest! {
    #![proptest_config(crate::common::config(500))]

    #[test]
    fn obstacles_and_clearances_are_never_nan(
        c in any_point(), p in any_point(), q in any_point(),
        r in any_finite(), angle in any_finite(),
        a in any_point(), b in any_point(), t in any_finite(),
    ) {
        let obs = obstacles(c, p, q, r, angle);
        for o in &obs {
            let bc = o.bounding_circle();
            prop_assert!(bc.center.is_finite() && bc.radius.is_finite() && bc.radius > 0.0);
            prop_assert!(!o.signed_distance_to_point(a).is_nan(), "{o:?} at {a}");
            prop_assert!(!o.signed_distance_to_segment(a, b).is_nan(), "{o:?} {a} {b}");
            prop_assert!(o.outline(16).iter().all(|v| !v.is_nan()), "{o:?}");
        }
        let field = ObstacleField::new(obs);
        prop_assert!(!field.segment_clearance_m(a, b, t).is_nan());
        prop_assert!(!field.point_clearance_m(a, t).is_nan());
        for k in field.planning_circles_from(a, t, r) {
            prop_assert!(!k.center.is_nan() && !k.radius.is_nan());
        }
    }

    #[test]
    fn enclosing_and_merging_are_never_nan(
        circles in prop::collection::vec(any_circle(), 0..8),
    ) {
        for w in circles.windows(2) {
            let e = enclosing_circle(&w[0], &w[1]);
            prop_assert!(e.is_some(), "finite centres give a circle");
            let e = e.unwrap();
            prop_assert!(e.center.is_finite() && !e.radius.is_nan() && e.radius >= 0.0, "{w:?} -> {e:?}");
            for c in w {
                prop_assert!(covers(&e, c), "{e:?} does not enclose {c:?}");
            }
        }
        let merged = merge_overlapping(&circles);
        prop_assert!(merged.len() <= circles.len());
        prop_assert!(!circles.is_empty() || merged.is_empty());
        for m in &merged {
            prop_assert!(m.center.is_finite() && !m.radius.is_nan() && m.radius >= 0.0, "{m:?}");
        }
        for c in &circles {
            prop_assert!(merged.iter().any(|m| covers(m, c)), "{c:?} is not covered by {merged:?}");
        }
    }

    #[test]
    fn planners_are_never_nan(
        circles in prop::collection::vec(any_circle(), 0..6),
        start in any_point(), goal in any_point(),
    ) {
        let cfg = PaperConfig { max_expansions: 2_000, ..PaperConfig::default() };
        let exact = plan_exact(start, goal, &circles);
        let paper = plan_paper(start, goal, &circles, &cfg);
        prop_assert!(exact.is_ok() && paper.is_ok(), "finite input is accepted");
        check_plan(&exact.unwrap(), start.x)?;
        check_plan(&paper.unwrap(), goal.y)?;
    }

    #[test]
    fn margins_orbits_and_field_plans_are_never_nan(
        circles in prop::collection::vec(any_circle(), 0..6),
        orbit in any_circle(), ccw in any::<bool>(),
        uav in any_point(), goal in any_point(),
        v in any_finite(), w in any_finite(), dt in any_finite(), t in any_finite(),
    ) {
        prop_assert!(!safety_margin_m(v, w, dt).is_nan());
        prop_assert!(!wind_margin_m(v, w).is_nan());
        match orbit_blockage(&orbit, ccw, uav, &circles) {
            OrbitBlockage::Blocked { enter, rejoin, ahead_m, blocked_arc_m } => {
                prop_assert!(!enter.is_nan() && !rejoin.is_nan());
                prop_assert!(!ahead_m.is_nan() && !blocked_arc_m.is_nan());
            }
            OrbitBlockage::Clear | OrbitBlockage::FullyBlocked => {}
        }
        let field = ObstacleField::new(
            circles
                .iter()
                .filter_map(|c| Obstacle::circle(c.center, c.radius).ok())
                .collect(),
        );
        let cfg = PaperConfig { max_expansions: 2_000, ..PaperConfig::default() };
        for planner in [Planner::Exact, Planner::Paper(cfg)] {
            // Finite input; only an infinitely inflated circle may be refused.
            if let Ok(plan) = field.plan(&planner, uav, goal, t, dt) {
                check_plan(&plan, v)?;
            }
        }
    }
}
