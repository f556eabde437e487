//! Lens area: symmetric, within [0, smaller disc], non-increasing in the centre distance,
//! continuous at the tangency limits, and equal to a numerical integral.

use glam::DVec2;
use proptest::prelude::*;
use standoff_geometry::{Circle, lens_area};
use std::f64::consts::PI;

fn pair(ra: f64, rb: f64, d: f64, angle: f64) -> (Circle, Circle) {
    let a = Circle::new(DVec2::new(120.0, -35.0), ra);
    let b = Circle::new(a.center + DVec2::from_angle(angle) * d, rb);
    (a, b)
}

/// Midpoint-rule integral of the overlap over horizontal strips (centres on the x axis).
fn lens_by_strips(ra: f64, rb: f64, d: f64, n: usize) -> f64 {
    let h = ra.min(rb);
    let dy = 2.0 * h / n as f64;
    (0..n)
        .map(|i| {
            let y = -h + (i as f64 + 0.5) * dy;
            let wa = (ra * ra - y * y).max(0.0).sqrt();
            let wb = (rb * rb - y * y).max(0.0).sqrt();
            ((wa.min(d + wb)) - (-wa).max(d - wb)).max(0.0) * dy
        })
        .sum()
}

proptest! {
    #![proptest_config(crate::strategies::config(512))]

    #[test]
    fn lens_is_symmetric_and_bounded(
        ra in 0.0..500.0f64, rb in 0.0..500.0f64, d in 0.0..1200.0f64, angle in -PI..PI,
    ) {
        let (a, b) = pair(ra, rb, d, angle);
        let area = lens_area(&a, &b);
        prop_assert_eq!(area, lens_area(&b, &a));
        prop_assert!(area >= 0.0);
        // The documented exact bound, the smaller disc's area.
        prop_assert!(area <= Circle::new(DVec2::ZERO, ra.min(rb)).area());
    }

    #[test]
    fn lens_is_non_increasing_in_distance(
        ra in 1.0..500.0f64, rb in 1.0..500.0f64, d1 in 0.0..1000.0f64, d2 in 0.0..1000.0f64,
    ) {
        let (near, far) = if d1 <= d2 { (d1, d2) } else { (d2, d1) };
        let (a, b_near) = pair(ra, rb, near, 0.3);
        let (_, b_far) = pair(ra, rb, far, 0.3);
        let tol = 1e-12 * (ra.max(rb)).powi(2);
        prop_assert!(lens_area(&a, &b_near) + tol >= lens_area(&a, &b_far));
    }

    #[test]
    fn lens_is_continuous_at_tangency_limits(
        ra in 1.0..500.0f64, rb in 1.0..500.0f64, rel in 1e-12..1e-6f64,
    ) {
        let full = PI * ra.min(rb).powi(2);
        let outer = ra + rb;
        let inner = (ra - rb).abs();
        let delta = rel * outer;
        // Just inside external tangency: area tends to 0 like delta^1.5.
        let (a, b) = pair(ra, rb, outer - delta, 1.0);
        let bound = 4.0 * (ra.min(rb) * delta.powi(3)).sqrt() + 1e-12 * full;
        prop_assert!(lens_area(&a, &b) <= bound, "area {} bound {bound}", lens_area(&a, &b));
        // Just outside internal tangency: area tends to the smaller disc. The part of the
        // smaller disc outside is a crescent of width delta and half length
        // h ~ sqrt(2 delta r_a r_b / |r_a - r_b|) (at most the smaller radius).
        if inner > 0.0 {
            let (a, b) = pair(ra, rb, inner + delta, 1.0);
            let deficit = full - lens_area(&a, &b);
            let h = (2.0 * delta * ra * rb / inner).sqrt().min(ra.min(rb));
            prop_assert!(deficit >= -1e-12 * full);
            prop_assert!(deficit <= 4.0 * delta * h + 1e-9 * full, "deficit {deficit}");
        }
    }

    #[test]
    fn lens_matches_numerical_integral(
        ra in 1.0..100.0f64, rb in 1.0..100.0f64, frac in 0.0..1.0f64,
    ) {
        let d = (ra - rb).abs() + frac * (ra + rb - (ra - rb).abs());
        let (a, b) = pair(ra, rb, d, 0.0);
        let exact = lens_area(&a, &b);
        let numeric = lens_by_strips(ra, rb, d, 20_000);
        prop_assert!((exact - numeric).abs() <= 1e-5 * PI * ra.min(rb).powi(2),
            "exact {exact} numeric {numeric}");
    }
}
