//! Line/segment-circle hits (eq. 20), circle-circle points (eq. 13) and segment distance:
//! results lie on both shapes, are sorted, and exist when the geometry says so.

use crate::strategies::{circle, point, scale};
use proptest::prelude::*;
use standoff_geometry::{
    circle_circle_intersections, line_circle_intersections, segment_circle_clearance,
    segment_circle_intersections, segment_intersects_disc, segment_point_distance,
};

proptest! {
    #![proptest_config(crate::strategies::config(512))]

    #[test]
    fn line_hits_lie_on_line_and_circle(a in point(), b in point(), c in circle()) {
        let s = scale(&[a.x, a.y, b.x, b.y, c.center.x, c.center.y, c.radius]);
        let hits = line_circle_intersections(a, b, &c);
        prop_assert!(hits.len() <= 2);
        prop_assert!(hits.windows(2).all(|w| w[0] <= w[1]));
        for &t in &hits {
            let p = a + (b - a) * t;
            prop_assert!(c.signed_distance(p).abs() <= 1e-9 * s, "t {t}");
        }
        // Existence: the line meets the circle iff the centre is within r of the line.
        if a != b {
            let u = (b - a).normalize();
            let m = u.perp_dot(c.center - a).abs();
            if m < c.radius * (1.0 - 1e-9) {
                prop_assert_eq!(hits.len(), 2);
            }
            if m > c.radius * (1.0 + 1e-9) + 1e-12 * s {
                prop_assert!(hits.is_empty());
            }
        }
    }

    #[test]
    fn segment_hits_are_the_line_hits_in_unit_interval(a in point(), b in point(), c in circle()) {
        let line = line_circle_intersections(a, b, &c);
        let seg = segment_circle_intersections(a, b, &c);
        let expected: Vec<f64> = line.into_iter().filter(|t| (0.0..=1.0).contains(t)).collect();
        prop_assert_eq!(seg.as_slice(), expected.as_slice());
        // A crossing implies the segment touches the disc.
        if !seg.is_empty() {
            prop_assert!(segment_intersects_disc(a, b, &c.inflated(1e-9 * c.radius.max(1.0))));
        }
    }

    #[test]
    fn circle_circle_points_lie_on_both(a in circle(), b in circle()) {
        let s = scale(&[a.center.x, a.center.y, a.radius, b.center.x, b.center.y, b.radius]);
        let d = a.center.distance(b.center);
        match circle_circle_intersections(&a, &b) {
            Some((l, r)) => {
                for p in [l, r] {
                    prop_assert!(a.signed_distance(p).abs() <= 1e-9 * s);
                    prop_assert!(b.signed_distance(p).abs() <= 1e-9 * s);
                }
                let axis = b.center - a.center;
                prop_assert!(axis.perp_dot(l - a.center) >= axis.perp_dot(r - a.center));
            }
            None => {
                let tol = 1e-12 * s;
                let meets = d < a.radius + b.radius - tol && d > (a.radius - b.radius).abs() + tol;
                prop_assert!(!meets, "circles meet but no points: d {d}");
            }
        }
    }

    #[test]
    fn segment_distance_is_a_minimum(a in point(), b in point(), p in point(), k in 0.0..=1.0f64) {
        let s = scale(&[a.x, a.y, b.x, b.y, p.x, p.y]);
        let dist = segment_point_distance(a, b, p);
        // Never more than the distance to any point of the segment ...
        prop_assert!(dist <= p.distance(a + (b - a) * k) + 1e-10 * s);
        // ... and attained (up to rounding) near the projection.
        let u = b - a;
        let t = if u.length_squared() > 0.0 {
            ((p - a).dot(u) / u.length_squared()).clamp(0.0, 1.0)
        } else {
            0.0
        };
        prop_assert!((dist - p.distance(a + u * t)).abs() <= 1e-9 * s);
    }

    #[test]
    fn clearance_sign_matches_disc_test(a in point(), b in point(), c in circle()) {
        let clearance = segment_circle_clearance(a, b, &c);
        prop_assert_eq!(clearance <= 0.0, segment_intersects_disc(a, b, &c));
        if c.contains(a) || c.contains(b) {
            prop_assert!(clearance <= 0.0);
        }
    }
}
