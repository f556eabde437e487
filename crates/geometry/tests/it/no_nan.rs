//! No NaN and no panic for any input: finite extremes, NaN and infinities.

use crate::strategies::{any_circle, any_f64, any_finite_circle, any_finite_point, any_point};
use proptest::prelude::*;
use standoff_geometry::*;

fn finite_pair(p: Option<(glam::DVec2, glam::DVec2)>) -> bool {
    p.is_none_or(|(a, b)| a.is_finite() && b.is_finite())
}

fn check_all(
    p: glam::DVec2,
    q: glam::DVec2,
    a: &Circle,
    b: &Circle,
    x: f64,
) -> Result<(), TestCaseError> {
    prop_assert!(!a.signed_distance(p).is_nan());
    prop_assert!(!a.effective_radius().is_nan() && a.effective_radius() >= 0.0);
    prop_assert!(finite_pair(tangent_points(p, a)));
    for ta in [TurnDirection::Ccw, TurnDirection::Cw] {
        for tb in [TurnDirection::Ccw, TurnDirection::Cw] {
            prop_assert!(finite_pair(bitangent(a, ta, b, tb)));
        }
        prop_assert!(!sweep_angle(a.center, p, q, ta).is_nan());
        prop_assert!(!arc_length(a, p, q, ta).is_nan());
    }
    prop_assert!(outer_tangents(a, b).is_none_or(|t| t.iter().all(|s| finite_pair(Some(*s)))));
    prop_assert!(inner_tangents(a, b).is_none_or(|t| t.iter().all(|s| finite_pair(Some(*s)))));
    prop_assert!(
        line_circle_intersections(p, q, a)
            .iter()
            .all(|t| t.is_finite())
    );
    prop_assert!(
        segment_circle_intersections(p, q, a)
            .iter()
            .all(|t| (0.0..=1.0).contains(t))
    );
    prop_assert!(finite_pair(circle_circle_intersections(a, b)));
    prop_assert!(!segment_point_distance(p, q, a.center).is_nan());
    prop_assert!((0.0..=1.0).contains(&segment_closest_param(p, q, a.center)));
    prop_assert!(!segment_circle_clearance(p, q, a).is_nan());
    let _ = segment_intersects_disc(p, q, a);
    let lens = lens_area(a, b);
    prop_assert!(!lens.is_nan() && lens >= 0.0);
    prop_assert!(!circular_segment_area(a.radius, x).is_nan());
    let w = wrap_angle(x);
    prop_assert!(w > -std::f64::consts::PI && w <= std::f64::consts::PI);
    prop_assert!((0.0..std::f64::consts::TAU).contains(&wrap_angle_positive(x)));
    prop_assert!(!angle_diff(x, a.radius).is_nan());
    prop_assert!(heading_vec(x).is_finite());
    let ang = angle_of(p);
    prop_assert!(ang > -std::f64::consts::PI && ang <= std::f64::consts::PI);
    prop_assert!(!a.inflated(x).radius.is_nan());
    prop_assert!(!a.area().is_nan());
    Ok(())
}

proptest! {
    #![proptest_config(crate::strategies::config(4000))]

    #[test]
    fn no_nan_for_any_finite_input(
        p in any_finite_point(), q in any_finite_point(),
        a in any_finite_circle(), b in any_finite_circle(),
        x in crate::strategies::any_finite(),
    ) {
        check_all(p, q, &a, &b, x)?;
    }

    #[test]
    fn no_nan_or_panic_for_any_input(
        p in any_point(), q in any_point(), a in any_circle(), b in any_circle(), x in any_f64(),
    ) {
        check_all(p, q, &a, &b, x)?;
    }

    #[test]
    fn no_nan_for_shared_and_nearby_coordinates(
        p in any_finite_point(), r in any_finite(), eps in any_finite(),
    ) {
        // Coincident and nearly coincident centres, points on circles: the degenerate cases.
        let a = Circle::new(p, r);
        let b = Circle::new(p + glam::DVec2::new(eps, 0.0), r);
        let on = a.point_at(eps);
        check_all(on, p, &a, &b, eps)?;
        check_all(p, on, &b, &a, r)?;
    }
}

use crate::strategies::any_finite;
