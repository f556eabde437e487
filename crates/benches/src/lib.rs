//! Fixtures shared by the criterion benches of the `standoff` workspace.
//!
//! The benches themselves live in `benches/` (run them with
//! `cargo bench -p standoff-benches`; `docs/performance.md` lists the figures):
//!
//! | Bench | What it measures |
//! | --- | --- |
//! | `guidance` | one guidance-law evaluation ([`GuidanceLaw::command`] and [`GuidanceLaw::field`]) of LVFG, TVFG and T+LVFG; `tlvfg-plus` on the states of its own flights ([`plus_inputs`]) |
//! | `simulator` | one simulator step, the guidance-only simulator ([`fly_guidance_only`]) and a whole 600-step scenario through [`standoff_sim::run`] |
//! | `sweep` | a Monte Carlo sweep ([`standoff_sim::sweep`]) on 1 and 2 threads |
//! | `examples/sweep_scaling.rs` | the same sweep on N threads, for CPU-time checks with `/usr/bin/time` |
//! | `vectorised` | the Rust loop of the Python package's `guidance.command` over 10^6 states ([`vectorised`]); `examples/vectorised_loop.rs` runs it alone (wall time, callgrind) |
//!
//! This library holds what the benches share: the benchmark scenario ([`scenario_toml`]),
//! the guidance-only simulator loop ([`fly_guidance_only`]) and a spread of guidance inputs
//! ([`guidance_inputs`]), so the tests below can check that the benches measure what they
//! claim.
//!
//! # Example
//!
//! ```
//! use standoff_benches::{LAWS, fly_guidance_only, law, start_state, limits};
//! let lvfg = law(LAWS[0]);
//! let end = fly_guidance_only(&*lvfg, start_state(), &limits(), 600);
//! // After 600 s at 14 m/s the UAV orbits the 40 m circle about the origin.
//! assert!((end.pos.length() - 40.0).abs() < 10.0);
//! ```

use glam::DVec2;
use standoff_guidance::{
    GuidanceInput, GuidanceLaw, GuidanceMode, L1, Lvfg, Npfg, OrbitDirection, TangentLyapunov,
    TangentLyapunovPlus, Tvfg, UavLimits, UavState,
};

/// The Rust loop that `standoff.guidance.command` (the Python package, `crates/python`) is
/// measured against: one [`GuidanceLaw::command`] per state over [`vectorised::N`] states,
/// the commands stored, as the package's loop does (bench `vectorised`, example
/// `vectorised_loop`; `crates/python/bench/bench_command.py` times the same states from
/// Python).
pub mod vectorised {
    use glam::DVec2;
    use standoff_guidance::{
        GuidanceCommand, GuidanceInput, GuidanceLaw, L1, Lvfg, Npfg, OrbitDirection,
        TangentLyapunov, Tvfg, UavLimits, UavState,
    };

    /// Number of states.
    pub const N: usize = 1_000_000;

    /// The laws of the comparison, by key.
    pub const LAWS: [&str; 5] = ["lvfg", "tvfg", "tlvfg", "npfg", "l1"];

    /// The states: a 1000 x 1000 grid of positions within 300 m of the target, headings
    /// spread over the circle (`frac(0.618034 i)`), 14 m/s at 30 deg/s, wind 2 m/s toward
    /// -45 deg, the target at rest, 1 s step.
    pub fn states() -> Vec<GuidanceInput> {
        let limits = UavLimits::constant_speed(14.0, 30f64.to_radians());
        let wind = DVec2::new(2.0_f64.sqrt(), -(2.0_f64.sqrt()));
        (0..N)
            .map(|i| {
                let (gx, gy) = ((i % 1000) as f64, (i / 1000) as f64);
                let rel = DVec2::new(-300.0 + 600.0 * gx / 999.0, -300.0 + 600.0 * gy / 999.0);
                let heading =
                    (i as f64 * 0.618_034).fract() * std::f64::consts::TAU - std::f64::consts::PI;
                GuidanceInput {
                    rel_pos: rel,
                    target_vel: DVec2::ZERO,
                    wind_vel: wind,
                    uav: UavState::new(rel, heading, 14.0),
                    limits,
                    dt_s: 1.0,
                }
            })
            .collect()
    }

    /// One law's command for one state.
    pub type Command = Box<dyn Fn(&GuidanceInput) -> GuidanceCommand>;

    /// The command of law `key` (one of [`LAWS`]) about a 30 m counter-clockwise circle, as
    /// the package evaluates it: L1 forgets its previous `eta` before each state.
    pub fn law(key: &str) -> Option<Command> {
        let (r, dir) = (30.0, OrbitDirection::Ccw);
        let boxed = |l: Box<dyn GuidanceLaw>| -> Command { Box::new(move |i| l.command(i)) };
        Some(match key {
            "lvfg" => boxed(Box::new(Lvfg::new(r, dir))),
            "tvfg" => boxed(Box::new(Tvfg::new(r, dir))),
            "tlvfg" => boxed(Box::new(TangentLyapunov::new(r, dir))),
            "npfg" => boxed(Box::new(Npfg::new(r, dir, 14.0))),
            "l1" => {
                let l1 = L1::new(r, dir);
                Box::new(move |i| {
                    l1.reset();
                    l1.command(i)
                })
            }
            _ => return None,
        })
    }

    /// The outputs of one pass: headings, speeds, feasibility and modes.
    pub type Outputs = (Vec<f64>, Vec<f64>, Vec<u8>, Vec<u8>);

    /// Outputs for `n` states.
    pub fn outputs(n: usize) -> Outputs {
        (vec![0.0; n], vec![0.0; n], vec![0u8; n], vec![0u8; n])
    }

    /// The commands of `law` for every state, into `out`.
    pub fn fill(
        law: &dyn Fn(&GuidanceInput) -> GuidanceCommand,
        inputs: &[GuidanceInput],
        out: &mut Outputs,
    ) {
        for (i, input) in inputs.iter().enumerate() {
            let c = law(input);
            out.0[i] = c.heading_rad;
            out.1[i] = c.speed_m_s;
            out.2[i] = u8::from(c.feasible);
            out.3[i] = u8::from(c.mode != standoff_guidance::GuidanceMode::Nominal);
        }
    }
}

/// Standoff radius of every bench (m), the paper's 40 m.
pub const RADIUS_M: f64 = 40.0;
/// Airspeed of every bench (m/s), the paper's 14 m/s.
pub const SPEED_M_S: f64 = 14.0;
/// Sample period of every bench (s).
pub const DT_S: f64 = 1.0;
/// The laws benched, by scenario-file key: the paper's three and the autopilot baselines
/// (`tlvfg-plus` has its own `plus/` cases).
pub const LAWS: [&str; 5] = ["lvfg", "tvfg", "tlvfg", "npfg", "l1"];

/// The law for a scenario-file key of [`LAWS`] (counter-clockwise, [`RADIUS_M`]; NPFG's
/// airspeed reference [`SPEED_M_S`]); an unknown key gives T+LVFG.
pub fn law(key: &str) -> Box<dyn GuidanceLaw> {
    match key {
        "lvfg" => Box::new(Lvfg::new(RADIUS_M, OrbitDirection::Ccw)),
        "tvfg" => Box::new(Tvfg::new(RADIUS_M, OrbitDirection::Ccw)),
        "npfg" => Box::new(Npfg::new(RADIUS_M, OrbitDirection::Ccw, SPEED_M_S)),
        "l1" => Box::new(L1::new(RADIUS_M, OrbitDirection::Ccw)),
        _ => Box::new(TangentLyapunov::new(RADIUS_M, OrbitDirection::Ccw)),
    }
}

/// The paper's UAV limits: constant 14 m/s, 30 deg/s turn rate.
pub fn limits() -> UavLimits {
    UavLimits::constant_speed(SPEED_M_S, 30f64.to_radians())
}

/// The start of every bench flight: (300 m, 200 m) heading east at [`SPEED_M_S`].
pub fn start_state() -> UavState {
    UavState::new(DVec2::new(300.0, 200.0), 0.0, SPEED_M_S)
}

/// The guidance-only simulator: `steps` heading-then-move steps of one UAV about a
/// stationary target at the origin, in no wind, each one `law.command` and
/// [`UavState::step`] and nothing else (no sensor, metrics or recording). Returns the end
/// state. With `steps = 0` it returns `start`.
pub fn fly_guidance_only(
    law: &dyn GuidanceLaw,
    start: UavState,
    limits: &UavLimits,
    steps: u64,
) -> UavState {
    let mut uav = start;
    for _ in 0..steps {
        let input = GuidanceInput {
            rel_pos: uav.pos,
            target_vel: DVec2::ZERO,
            wind_vel: DVec2::ZERO,
            uav,
            limits: *limits,
            dt_s: DT_S,
        };
        let cmd = law.command(&input);
        uav.step(&cmd, limits, DVec2::ZERO, DT_S);
    }
    uav
}

/// `n` guidance inputs spread over a 600 m square about the target (a deterministic
/// low-discrepancy pattern, some inside the standoff circle), with a 3 m/s target and a
/// 4 m/s wind, so a bench over them sees every branch of the laws.
pub fn guidance_inputs(n: usize) -> Vec<GuidanceInput> {
    let limits = limits();
    (0..n)
        .map(|i| {
            // Additive recurrence with the plastic number: well spread for any n.
            let u = (i as f64 * 0.754_877_666_246_692_7).fract();
            let v = (i as f64 * 0.569_840_290_998_053_2).fract();
            let rel_pos = DVec2::new(600.0 * u - 300.0, 600.0 * v - 300.0);
            GuidanceInput {
                rel_pos,
                target_vel: DVec2::new(3.0, 0.0),
                wind_vel: DVec2::new(0.0, -4.0),
                uav: UavState::new(rel_pos, (i as f64) * 0.1, SPEED_M_S),
                limits,
                dt_s: DT_S,
            }
        })
        .collect()
}

/// The fixed input of the one-command benches: the first of [`guidance_inputs`] more than
/// 150 m from the target (outside the standoff circle, so T+LVFG runs its TVFG branch).
pub fn fixed_guidance_input() -> GuidanceInput {
    let inputs = guidance_inputs(1024);
    inputs
        .iter()
        .copied()
        .find(|i| i.rel_pos.length() > 150.0)
        .unwrap_or(inputs[0])
}

/// The inputs `tlvfg-plus` (R = 30 m, counter-clockwise, 10-20 m/s, 30 deg/s, `dt = 1 s`)
/// sees over the second half of a 300 s flight from (100, 100) m against a target at
/// `target_vel` in `wind_vel`: the states of its steady pattern, for the `plus/*` benches.
/// Each input is paired with the mode the law reported.
pub fn plus_inputs(target_vel: DVec2, wind_vel: DVec2) -> Vec<(GuidanceInput, GuidanceMode)> {
    let law = TangentLyapunovPlus::new(30.0, OrbitDirection::Ccw);
    let limits = UavLimits {
        speed_min_m_s: 10.0,
        speed_max_m_s: 20.0,
        turn_rate_max_rad_s: 30f64.to_radians(),
        min_turn_radius_m: None,
    };
    let mut uav = UavState::new(DVec2::new(100.0, 100.0), 45f64.to_radians(), 14.0);
    let mut target = DVec2::ZERO;
    let mut out = Vec::new();
    for k in 0..300 {
        let input = GuidanceInput {
            rel_pos: uav.pos - target,
            target_vel,
            wind_vel,
            uav,
            limits,
            dt_s: DT_S,
        };
        let cmd = law.command(&input);
        if k >= 150 {
            out.push((input, cmd.mode));
        }
        uav.step(&cmd, &limits, wind_vel, DT_S);
        target += DT_S * target_vel;
    }
    out
}

/// The whole-scenario bench: one UAV flying `law` for `steps` steps of 1 s against a
/// target moving at 5 m/s, 2 m/s wind; `[sweep]` adds `seeds` seeds and, when
/// `with_grid`, a grid over two laws and two speeds.
pub fn scenario_toml(law: &str, steps: u64, seeds: u64, with_grid: bool) -> String {
    let grid = if with_grid {
        "\"uavs[0].law\" = [\"lvfg\", \"tlvfg\"]\n\"uavs[0].speed_m_s\" = [12.0, 14.0]\n"
    } else {
        ""
    };
    format!(
        r#"name = "bench"
[sim]
dt_s = 1.0
duration_s = {steps}.0
seed = 7

[wind]
speed_m_s = 2.0
toward_deg = -45.0

[[uavs]]
name = "uav"
law = "{law}"
position_m = [300.0, 200.0]
heading_deg = 0.0
speed_m_s = 14.0
turn_rate_max_deg_s = 30.0
standoff_radius_m = 40.0
fov_radius_m = 60.0

[target]
model = "constant-velocity"
position_m = [0.0, 0.0]
speed_m_s = 5.0
heading_deg = 18.0

[sweep]
seeds = {seeds}
{grid}"#
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::path::Path;

    #[test]
    fn vectorised_loop_stores_each_states_command() {
        use vectorised::{LAWS, N, fill, law, outputs, states};
        let inputs = states();
        assert_eq!(inputs.len(), N);
        assert!(
            inputs
                .iter()
                .all(|i| i.rel_pos.abs().max_element() <= 300.0 + 1e-9)
        );
        let mut out = outputs(N);
        for key in LAWS {
            let command = law(key).unwrap();
            fill(&*command, &inputs, &mut out);
            for i in [0, 1, 4_999, 500_500, N - 1] {
                let c = law(key).unwrap()(&inputs[i]);
                assert_eq!(
                    (out.0[i], out.1[i]),
                    (c.heading_rad, c.speed_m_s),
                    "{key} {i}"
                );
            }
        }
        assert!(law("pid").is_none());
    }

    #[test]
    fn plus_inputs_are_in_the_mode_they_bench() {
        let orbit = plus_inputs(5.0 * DVec2::from_angle(0.314), DVec2::ZERO);
        assert_eq!(orbit.len(), 150);
        assert!(
            orbit
                .iter()
                .all(|(_, m)| matches!(m, GuidanceMode::TurnLimited { .. }))
        );
        let hold = plus_inputs(DVec2::ZERO, DVec2::new(0.0, 13.0));
        assert!(hold.iter().all(|(_, m)| *m == GuidanceMode::StationKeeping));
    }

    #[test]
    fn guidance_only_loop_flies_the_simulator_trajectory() {
        // The same flight through standoff_sim::run, stationary target and no wind: the
        // guidance-only loop must end where the simulator's UAV ends.
        for key in LAWS {
            let text = format!(
                "[sim]\ndt_s = 1.0\nduration_s = 600.0\n[[uavs]]\nlaw = \"{key}\"\n\
                 position_m = [300.0, 200.0]\nheading_deg = 0.0\nspeed_m_s = 14.0\n\
                 turn_rate_max_deg_s = 30.0\nstandoff_radius_m = 40.0\n\
                 [target]\nmodel = \"stationary\"\nposition_m = [0.0, 0.0]\n"
            );
            let scenario = standoff_sim::parse_scenario(&text, Path::new("t.toml")).unwrap();
            let result = standoff_sim::run(&scenario);
            let sim_end = result.trajectory.last().unwrap().uavs[0].pos;
            let end = fly_guidance_only(&*law(key), start_state(), &limits(), 600);
            approx::assert_abs_diff_eq!(end.pos.x, sim_end.x, epsilon = 1e-9);
            approx::assert_abs_diff_eq!(end.pos.y, sim_end.y, epsilon = 1e-9);
        }
    }

    #[test]
    fn zero_steps_return_the_start() {
        let start = start_state();
        assert_eq!(
            fly_guidance_only(&*law("tlvfg"), start, &limits(), 0),
            start
        );
    }

    #[test]
    fn inputs_cover_inside_and_outside_the_circle() {
        let inputs = guidance_inputs(256);
        assert_eq!(inputs.len(), 256);
        let inside = inputs
            .iter()
            .filter(|i| i.rel_pos.length() < RADIUS_M)
            .count();
        assert!(inside > 0 && inside < 256, "inside = {inside}");
    }

    #[test]
    fn bench_scenarios_are_valid() {
        for key in LAWS {
            let text = scenario_toml(key, 600, 4, true);
            let scenario = standoff_sim::parse_scenario(&text, Path::new("b.toml")).unwrap();
            assert_eq!(scenario.sim().steps, 600);
        }
    }
}
