//! (P16) `tlvfg-plus` is never worse than the paper's T+LVFG (issue 18): over random
//! configurations flown through the sim's sampled loop, its `standoff_rms_m` (the RMS of
//! `r - R` over the second half, the sim's default window) is within 2 % or 0.02 m of
//! T+LVFG's, and its share of samples in view from the orbit on is not lower.

use glam::DVec2;
use proptest::prelude::*;
use standoff_guidance::{
    GuidanceLaw, OrbitDirection, TangentLyapunov, TangentLyapunovPlus, UavLimits, UavState,
};

use crate::flight::Flight;

/// The sim's default orbit tolerance (m): the orbit is reached at the first sample this
/// close to the circle.
const ORBIT_TOLERANCE_M: f64 = 2.0;

/// `(standoff_rms_m, fov_fraction_after_orbit)` of a 300 s flight at dt 1 s, as the sim
/// measures them (samples 0..=300; the fov share NaN when the orbit is never reached).
fn metrics(flight: &Flight<'_>, start: UavState, fov_radius_m: f64) -> (f64, f64) {
    let mut ranges = Vec::with_capacity(301);
    flight.fly(start, 301, |input, _| ranges.push(input.rel_pos.length()));
    let r0 = flight.law.radius_m();
    let window = &ranges[ranges.len() / 2..];
    let rms = (window.iter().map(|r| (r - r0).powi(2)).sum::<f64>() / window.len() as f64).sqrt();
    let fov = match ranges
        .iter()
        .position(|r| (r - r0).abs() <= ORBIT_TOLERANCE_M)
    {
        Some(k) => {
            let after = &ranges[k..];
            after.iter().filter(|r| **r <= fov_radius_m).count() as f64 / after.len() as f64
        }
        None => f64::NAN,
    };
    (rms, fov)
}

proptest! {
    #![proptest_config(crate::seeded::config(64))]

    /// Issue 18's draws: R 20-80 m, the target at rest or at 2-12 m/s, wind 0-15 m/s
    /// from any direction, turn limit 15-60 deg/s, the 10-20 m/s band with T+LVFG's
    /// airspeed (the cruise speed tlvfg-plus is told) anywhere in it, a field of view
    /// 20 m beyond the circle, a start 100-300 m out with any heading, either direction.
    #[test]
    fn tlvfg_plus_is_never_worse_than_tlvfg(
        radius in 20.0..80.0f64,
        moving in any::<bool>(), target_speed in 2.0..12.0f64, target_dir in -3.2..3.2f64,
        wind_speed in 0.0..15.0f64, wind_dir in -3.2..3.2f64,
        turn_deg_s in 15.0..60.0f64, cruise in 10.0..20.0f64,
        start_range in 100.0..300.0f64, start_bearing in -3.2..3.2f64, heading in -3.2..3.2f64,
        ccw in any::<bool>(),
    ) {
        let dir = if ccw { OrbitDirection::Ccw } else { OrbitDirection::Cw };
        let limits = UavLimits {
            speed_min_m_s: 10.0,
            speed_max_m_s: 20.0,
            turn_rate_max_rad_s: turn_deg_s.to_radians(),
            min_turn_radius_m: None,
        };
        let target_vel = if moving {
            target_speed * DVec2::from_angle(target_dir)
        } else {
            DVec2::ZERO
        };
        let wind_vel = wind_speed * DVec2::from_angle(wind_dir);
        let start = UavState::new(start_range * DVec2::from_angle(start_bearing), heading, cruise);
        let fov_radius_m = radius + 20.0;
        let plus = TangentLyapunovPlus::new(radius, dir).with_cruise_speed(cruise);
        let paper = TangentLyapunov::new(radius, dir);
        let flight = |law| Flight { law, limits, wind_vel, target_vel, dt_s: 1.0 };
        let (rms, fov) = metrics(&flight(&plus as &dyn GuidanceLaw), start, fov_radius_m);
        let (paper_rms, paper_fov) = metrics(&flight(&paper), start, fov_radius_m);
        prop_assert!(
            rms <= (1.02 * paper_rms).max(paper_rms + 0.02),
            "rms {rms} m against T+LVFG's {paper_rms} m"
        );
        // T+LVFG never reaching the orbit (NaN) leaves nothing to compare.
        prop_assert!(paper_fov.is_nan() || fov >= paper_fov, "fov {fov} against {paper_fov}");
    }
}
