//! Arcs: CCW and CW sweeps are complementary, lengths are bounded by the circumference.

use crate::strategies::{circle, point};
use proptest::prelude::*;
use standoff_geometry::{TurnDirection, arc_length, sweep_angle};
use std::f64::consts::TAU;

proptest! {
    #![proptest_config(crate::strategies::config(512))]

    #[test]
    fn sweeps_are_complementary(c in circle(), p in point(), q in point()) {
        let ccw = sweep_angle(c.center, p, q, TurnDirection::Ccw);
        let cw = sweep_angle(c.center, p, q, TurnDirection::Cw);
        prop_assert!((0.0..TAU).contains(&ccw) && (0.0..TAU).contains(&cw));
        if ccw != 0.0 && cw != 0.0 {
            prop_assert!((ccw + cw - TAU).abs() <= 1e-12);
        }
        let len = arc_length(&c, p, q, TurnDirection::Ccw);
        prop_assert!(len >= 0.0 && len <= TAU * c.radius);
        prop_assert!((len - c.radius * ccw).abs() <= 1e-12 * (1.0 + c.radius));
    }

    #[test]
    fn sweeps_add_along_the_way(c in circle(), a in -3.0..3.0f64, s1 in 0.0..3.0f64, s2 in 0.0..3.0f64) {
        // Going a -> a+s1 -> a+s1+s2 counter-clockwise sweeps s1 + s2 (< 2 pi).
        let at = |t: f64| c.center + DVec2::from_angle(t) * 100.0;
        let total = sweep_angle(c.center, at(a), at(a + s1 + s2), TurnDirection::Ccw);
        let parts = sweep_angle(c.center, at(a), at(a + s1), TurnDirection::Ccw)
            + sweep_angle(c.center, at(a + s1), at(a + s1 + s2), TurnDirection::Ccw);
        if total > 1e-9 && total < TAU - 1e-9 {
            prop_assert!((total - parts).abs() <= 1e-9);
        }
    }
}

use glam::DVec2;
