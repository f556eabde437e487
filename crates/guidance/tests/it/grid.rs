//! Issue 2's "Done when" grid: measured steady-state bias of LVFG and T+LVFG against
//! Prop. 3 for R in {30, 40, 60, 100} m and dt in {0.25, 0.5, 1, 2} s at V = 14 m/s,
//! turn limit 30 deg/s, stationary target, start well outside.

use glam::DVec2;
use standoff_guidance::{
    Lvfg, OrbitDirection, TangentAim, TangentLyapunov, UavState, asb_bound_tlvfg, asb_lvfg,
};

use crate::flight::still;

const RADII_M: [f64; 4] = [30.0, 40.0, 60.0, 100.0];
const DTS_S: [f64; 4] = [0.25, 0.5, 1.0, 2.0];
const SPEED: f64 = 14.0;
const DURATION_S: f64 = 2000.0;
/// Number of approach phases sampled per grid point.
const PHASES: usize = 16;

/// Starts on the tangent line of the orbit direction, `approach_m` before the tangent
/// point at angle `phi` and heading along it (so the approach phase is `approach_m mod L`).
fn on_tangent_line(radius_m: f64, dir: OrbitDirection, phi: f64, approach_m: f64) -> UavState {
    let t = radius_m * DVec2::from_angle(phi);
    let along = dir.sign() * DVec2::from_angle(phi).perp();
    UavState::new(t - approach_m * along, along.to_angle(), SPEED)
}

/// Starts spread uniformly over one step length of approach phase.
fn phase_starts(radius_m: f64, dt_s: f64, dir: OrbitDirection) -> Vec<UavState> {
    let l = SPEED * dt_s;
    (0..PHASES)
        .map(|k| {
            let approach = 300.0 + l * (k as f64 + 0.5) / PHASES as f64;
            on_tangent_line(radius_m, dir, 0.3 * k as f64, approach)
        })
        .collect()
}

/// A generic far start, not aligned with anything: 300 m out, heading away.
fn far_start() -> UavState {
    UavState::new(DVec2::new(250.0, -180.0), 0.4, SPEED)
}

#[test]
fn lvfg_bias_matches_prop3_ii_within_0_1_percent() {
    for dir in [OrbitDirection::Ccw, OrbitDirection::Cw] {
        for r in RADII_M {
            for dt in DTS_S {
                let law = Lvfg::new(r, dir);
                let measured = still(&law, dt).asb(far_start(), DURATION_S);
                let predicted = asb_lvfg(r, SPEED, dt);
                let rel = (measured - predicted).abs() / predicted;
                assert!(
                    rel < 1e-3,
                    "R {r} dt {dt} {dir:?}: measured {measured}, Prop. 3(ii) {predicted}"
                );
            }
        }
    }
}

#[test]
fn paper_example_r40_dt1_is_6_5_m() {
    let law = Lvfg::new(40.0, OrbitDirection::Ccw);
    let measured = still(&law, 1.0).asb(far_start(), DURATION_S);
    assert!((measured - 6.5).abs() < 0.05, "{measured}");
}

/// The paper's T+LVFG (tangent-point aim): its sampled steady state is a two-cycle of
/// tangent distances d, L - d, so its ASB lies between Prop. 3(i)'s value (symmetric
/// phase) and (sqrt(R^2 + L^2) - R) / 2 (d -> 0), and stays below a third of LVFG's.
#[test]
fn paper_tplus_bias_between_prop3_i_and_two_cycle_limit_and_below_third_of_lvfg() {
    for r in RADII_M {
        for dt in DTS_S {
            let l = SPEED * dt;
            let law = TangentLyapunov::new(r, OrbitDirection::Ccw);
            let lower = asb_bound_tlvfg(r, SPEED, dt);
            let upper = ((r * r + l * l).sqrt() - r) / 2.0;
            let third = asb_lvfg(r, SPEED, dt) / 3.0;
            let mut starts = phase_starts(r, dt, OrbitDirection::Ccw);
            starts.push(far_start());
            for start in starts {
                let measured = still(&law, dt).asb(start, DURATION_S);
                assert!(
                    measured >= lower * (1.0 - 1e-3),
                    "R {r} dt {dt}: {measured} < {lower}"
                );
                assert!(measured <= upper, "R {r} dt {dt}: {measured} > {upper}");
                assert!(
                    measured < third,
                    "R {r} dt {dt}: {measured} >= LVFG/3 = {third}"
                );
            }
        }
    }
}

/// The "at most 0.7 m at R = 40 m, dt = 1 s" (paper: 0.65 m) holds for the paper's
/// T+LVFG on average over approach phases, not for every phase.
#[test]
fn paper_tplus_r40_dt1_mean_over_phases_at_most_0_7_m() {
    let law = TangentLyapunov::new(40.0, OrbitDirection::Ccw);
    let biases: Vec<f64> = phase_starts(40.0, 1.0, OrbitDirection::Ccw)
        .into_iter()
        .map(|s| still(&law, 1.0).asb(s, DURATION_S))
        .collect();
    let mean = biases.iter().sum::<f64>() / biases.len() as f64;
    assert!(mean <= 0.7, "mean {mean}, phases {biases:?}");
}

/// With the sample-aware chord-midpoint aim, T+LVFG reaches Prop. 3(i) exactly from any
/// start, in both directions: at most 0.7 m at R = 40 m, dt = 1 s.
#[test]
fn chord_midpoint_tplus_bias_equals_prop3_i_from_every_start() {
    for dir in [OrbitDirection::Ccw, OrbitDirection::Cw] {
        for r in RADII_M {
            for dt in DTS_S {
                let law = TangentLyapunov::new(r, dir).with_aim(TangentAim::ChordMidpoint);
                let bound = asb_bound_tlvfg(r, SPEED, dt);
                let mut starts = phase_starts(r, dt, dir);
                starts.push(far_start());
                for start in starts {
                    let measured = still(&law, dt).asb(start, DURATION_S);
                    let rel = (measured - bound).abs() / bound;
                    assert!(rel < 1e-3, "R {r} dt {dt} {dir:?}: {measured} vs {bound}");
                    assert!(measured < asb_lvfg(r, SPEED, dt) / 3.0);
                    if r == 40.0 && dt == 1.0 {
                        assert!(measured <= 0.7);
                    }
                }
            }
        }
    }
}
