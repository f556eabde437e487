//! Standoff radii below the turn-limit radius V / w_max: detectable through the API, and
//! indeed not held by any of the laws.

use glam::DVec2;
use standoff_guidance::{
    GuidanceLaw, Lvfg, OrbitDirection, TangentAim, TangentLyapunov, Tvfg, UavState,
    min_orbit_radius_m, orbit_feasible,
};

use crate::flight::{paper_limits, still};

#[test]
fn radius_below_turn_limit_radius_is_flagged_and_not_held() {
    let limits = paper_limits();
    let r_min = min_orbit_radius_m(14.0, &limits);
    assert!((r_min - 14.0 / 30f64.to_radians()).abs() < 1e-12);
    assert!(!orbit_feasible(20.0, 14.0, &limits));
    assert!(orbit_feasible(30.0, 14.0, &limits));
    let laws: [Box<dyn GuidanceLaw>; 4] = [
        Box::new(Lvfg::new(20.0, OrbitDirection::Ccw)),
        Box::new(Tvfg::new(20.0, OrbitDirection::Ccw)),
        Box::new(TangentLyapunov::new(20.0, OrbitDirection::Ccw)),
        Box::new(
            TangentLyapunov::new(20.0, OrbitDirection::Cw).with_aim(TangentAim::ChordMidpoint),
        ),
    ];
    for law in &laws {
        for dt in [0.1, 0.5, 1.0] {
            let start = UavState::new(DVec2::new(200.0, 50.0), 2.0, 14.0);
            let ranges = still(law.as_ref(), dt).ranges(start, 1000.0);
            let half = &ranges[ranges.len() / 2..];
            let mean = half.iter().sum::<f64>() / half.len() as f64;
            // A turn-limited path cannot circle the target tighter than its turn radius
            // on average (the sampled polygon's circumradius is even larger).
            assert!(
                mean >= r_min,
                "dt {dt}: mean range {mean} < turn radius {r_min}"
            );
        }
    }
}
