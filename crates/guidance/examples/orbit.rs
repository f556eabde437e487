//! Flies LVFG and T+LVFG around a stationary target (R = 40 m, dt = 1 s, V = 14 m/s,
//! turn limit 30 deg/s) and prints the measured steady-state bias next to Prop. 3.
//!
//! `cargo run -p standoff-guidance --example orbit` (add `-- --grid` for the whole
//! R x dt grid of issue 2).

use glam::DVec2;
use standoff_guidance::{
    GuidanceInput, GuidanceLaw, Lvfg, OrbitDirection, TangentAim, TangentLyapunov, UavLimits,
    UavState, asb_bound_tlvfg, asb_lvfg,
};

const SPEED_M_S: f64 = 14.0;

/// Mean |r - R| over the second half of a 2000 s flight from 300 m out.
fn measured_bias(law: &dyn GuidanceLaw, dt_s: f64, start: UavState) -> f64 {
    let limits = UavLimits::constant_speed(SPEED_M_S, 30f64.to_radians());
    let mut uav = start;
    let steps = (2000.0 / dt_s).round() as usize;
    let (mut sum, mut n) = (0.0, 0);
    for k in 0..steps {
        let input = GuidanceInput {
            rel_pos: uav.pos,
            target_vel: DVec2::ZERO,
            wind_vel: DVec2::ZERO,
            uav,
            limits,
            dt_s,
        };
        let cmd = law.command(&input);
        uav.step(&cmd, &limits, DVec2::ZERO, dt_s);
        if k >= steps / 2 {
            sum += (uav.pos.length() - law.radius_m()).abs();
            n += 1;
        }
    }
    sum / n as f64
}

/// Starts `approach_m` before the CCW tangent point at angle `phi`, on its tangent line.
fn on_tangent_line(radius_m: f64, phi: f64, approach_m: f64) -> UavState {
    let along = DVec2::from_angle(phi).perp();
    let pos = radius_m * DVec2::from_angle(phi) - approach_m * along;
    UavState::new(pos, along.to_angle(), SPEED_M_S)
}

fn row(radius_m: f64, dt_s: f64) {
    let start = UavState::new(DVec2::new(250.0, -180.0), 0.4, SPEED_M_S);
    let lvfg = measured_bias(&Lvfg::new(radius_m, OrbitDirection::Ccw), dt_s, start);
    let predicted = asb_lvfg(radius_m, SPEED_M_S, dt_s);
    let paper = TangentLyapunov::new(radius_m, OrbitDirection::Ccw);
    // The paper's T+LVFG settles into a two-cycle whose phase depends on the approach:
    // sample 16 approach phases over one step length.
    let step = SPEED_M_S * dt_s;
    let phases: Vec<f64> = (0..16)
        .map(|k| {
            let s = on_tangent_line(
                radius_m,
                0.3 * k as f64,
                300.0 + step * (k as f64 + 0.5) / 16.0,
            );
            measured_bias(&paper, dt_s, s)
        })
        .collect();
    let lo = phases.iter().copied().fold(f64::INFINITY, f64::min);
    let hi = phases.iter().copied().fold(0.0, f64::max);
    let mean = phases.iter().sum::<f64>() / phases.len() as f64;
    let chord = measured_bias(&paper.with_aim(TangentAim::ChordMidpoint), dt_s, start);
    println!(
        "{radius_m:>5} {dt_s:>5} | {lvfg:>8.4} {predicted:>8.4} {:>8.1e} | {lo:>7.4} {mean:>7.4} {hi:>7.4} | {chord:>7.4} {:>7.4}",
        (lvfg - predicted) / predicted,
        asb_bound_tlvfg(radius_m, SPEED_M_S, dt_s),
    );
}

fn main() {
    let grid = std::env::args().any(|a| a == "--grid");
    println!("V = 14 m/s, turn limit 30 deg/s, stationary target; ASB in metres");
    println!(
        "{:>5} {:>5} | {:>8} {:>8} {:>8} | {:>23} | {:>7} {:>7}",
        "R_m", "dt_s", "LVFG", "Prop3ii", "rel_err", "T+LVFG paper min/mean/max", "chord", "Prop3i"
    );
    if grid {
        for r in [30.0, 40.0, 60.0, 100.0] {
            for dt in [0.25, 0.5, 1.0, 2.0] {
                row(r, dt);
            }
        }
    } else {
        row(40.0, 1.0);
    }
}
