//! Point-to-circle tangents (eq. 5): on the circle, perpendicular to the radius, CCW/CW order.

use crate::strategies::{circle, point, scale};
use proptest::prelude::*;
use standoff_geometry::tangent_points;

proptest! {
    #![proptest_config(crate::strategies::config(512))]

    #[test]
    fn tangent_points_lie_on_circle_and_are_perpendicular(c in circle(), from in point()) {
        let s = scale(&[c.center.x, c.center.y, c.radius, from.x, from.y]);
        match tangent_points(from, &c) {
            None => prop_assert!(c.contains(from)),
            Some((ccw, cw)) => {
                prop_assert!(!c.contains(from));
                for t in [ccw, cw] {
                    prop_assert!(c.signed_distance(t).abs() <= 1e-12 * s);
                    // Radius to the tangent point is perpendicular to the tangent line.
                    let dot = (t - c.center).dot(t - from);
                    prop_assert!(dot.abs() <= 1e-11 * s * s, "dot {dot}");
                }
                if c.radius > 0.0 && c.signed_distance(from) > 1e-6 * s {
                    // The (ccw, cw) contract: the centre is left of the CCW flight line.
                    prop_assert!((ccw - c.center).perp_dot(ccw - from) > 0.0);
                    prop_assert!((cw - c.center).perp_dot(cw - from) < 0.0);
                }
            }
        }
    }

    #[test]
    fn tangent_points_are_mirror_images_about_the_centre_line(c in circle(), from in point()) {
        if let Some((ccw, cw)) = tangent_points(from, &c) {
            let s = scale(&[c.center.x, c.center.y, c.radius, from.x, from.y]);
            // Both are equidistant from `from` (equal tangent lengths).
            prop_assert!(((ccw - from).length() - (cw - from).length()).abs() <= 1e-11 * s);
        }
    }
}
