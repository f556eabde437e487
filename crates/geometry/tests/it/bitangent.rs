//! Bitangents: endpoints on their circles, segment perpendicular to both radii, correct sides,
//! existence exactly when the geometry allows it.

use crate::strategies::{circle, scale};
use proptest::prelude::*;
use standoff_geometry::{TurnDirection, bitangent, inner_tangents, outer_tangents};

proptest! {
    #![proptest_config(crate::strategies::config(512))]

    #[test]
    fn bitangent_endpoints_on_circles_and_perpendicular(
        a in circle(),
        b in circle(),
        ccw_a in any::<bool>(),
        ccw_b in any::<bool>(),
    ) {
        let dir = |ccw: bool| if ccw { TurnDirection::Ccw } else { TurnDirection::Cw };
        let (ta, tb) = (dir(ccw_a), dir(ccw_b));
        let s = scale(&[a.center.x, a.center.y, a.radius, b.center.x, b.center.y, b.radius]);
        let d = a.center.distance(b.center);
        let rho = b.radius * tb.sign() - a.radius * ta.sign();
        match bitangent(&a, ta, &b, tb) {
            None => prop_assert!(d == 0.0 || rho.abs() > d * (1.0 + 0.5e-12)),
            Some((p, q)) => {
                prop_assert!(d > 0.0 && rho.abs() <= d * (1.0 + 2e-12));
                prop_assert!(a.signed_distance(p).abs() <= 1e-12 * s);
                prop_assert!(b.signed_distance(q).abs() <= 1e-12 * s);
                let u = q - p;
                prop_assert!(u.dot(p - a.center).abs() <= 1e-11 * s * s);
                prop_assert!(u.dot(q - b.center).abs() <= 1e-11 * s * s);
                // Sides: a CCW circle is on the left of the travel direction.
                let len = u.length();
                if len > 1e-6 * s {
                    if a.radius > 1e-6 * s {
                        prop_assert_eq!(u.perp_dot(a.center - p).signum(), ta.sign());
                    }
                    if b.radius > 1e-6 * s {
                        prop_assert_eq!(u.perp_dot(b.center - q).signum(), tb.sign());
                    }
                }
            }
        }
    }

    #[test]
    fn outer_and_inner_tangents_exist_as_geometry_says(a in circle(), b in circle()) {
        let d = a.center.distance(b.center);
        let tol = 2e-12 * d;
        let outer = outer_tangents(&a, &b);
        let inner = inner_tangents(&a, &b);
        if d > (a.radius - b.radius).abs() + tol {
            prop_assert!(outer.is_some());
        }
        if d + tol < (a.radius - b.radius).abs() || d == 0.0 {
            prop_assert!(outer.is_none());
        }
        if d > a.radius + b.radius + tol {
            prop_assert!(inner.is_some());
        }
        if d + tol < a.radius + b.radius || d == 0.0 {
            prop_assert!(inner.is_none());
        }
    }
}
