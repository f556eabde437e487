//! `[conditions]` (issue 18): off by default (an empty section flies the same bytes), bad
//! keys refused, and a property test over random conditions and every law: no NaN, the
//! speed band and the turn limit kept at every sample, the same bytes twice.

use std::fmt::Write;
use std::path::Path;

use proptest::prelude::*;
use rand::{Rng, SeedableRng};
use rand_pcg::Pcg64;
use standoff_geometry::wrap_angle;

use crate::common::{BASE, errors};

fn run(text: &str) -> standoff_sim::RunResult {
    let s = standoff_sim::parse_scenario(text, Path::new("scenarios/c.toml"))
        .unwrap_or_else(|e| panic!("{e}\n{text}"));
    standoff_sim::run(&s)
}

#[test]
fn an_empty_section_changes_nothing() {
    for law in ["tlvfg", "tlvfg-plus", "npfg", "l1"] {
        let text = BASE.replace("law = \"tlvfg\"", &format!("law = \"{law}\""));
        let a = run(&text);
        let b = run(&format!("{text}\n[conditions]\n"));
        assert_eq!(
            standoff_sim::trajectory_csv(&a),
            standoff_sim::trajectory_csv(&b)
        );
        assert_eq!(
            standoff_sim::summary_json(&a),
            standoff_sim::summary_json(&b)
        );
    }
}

#[test]
fn bad_conditions_are_refused_naming_the_key() {
    let e = errors(&format!("{BASE}[conditions]\nbank_limit_deg = 30.0\n"));
    assert_eq!(
        e,
        [
            "scenarios/bad.toml: conditions.bank_limit_deg: applies only with roll_time_constant_s; add it or remove this key (line 19)"
        ]
    );
    let e = errors(&format!("{BASE}[conditions]\nturbulence = \"gale\"\n"));
    assert!(
        e[0].contains("conditions.turbulence: unknown turbulence level \"gale\""),
        "{e:?}"
    );
    let e = errors(&format!(
        "{BASE}[conditions]\nroll_time_constant_s = -1.0\n"
    ));
    assert!(
        e[0].contains("conditions.roll_time_constant_s: must be > 0, got -1"),
        "{e:?}"
    );
    let e = errors(&format!(
        "{BASE}[conditions]\ntarget_update_rate_hz = 0.5\ntarget_gap_s = 3.0\ntarget_gap_every_s = 2.0\n"
    ));
    assert!(
        e[0].contains("conditions.target_gap_every_s: must be > target_gap_s = 3, got 2"),
        "{e:?}"
    );
    let e = errors(&format!(
        "{BASE}[conditions]\nroll_time_constant_s = 0.5\n[[obstacles]]\nshape = \"circle\"\ncenter_m = [300.0, 300.0]\nradius_m = 5.0\n"
    ));
    assert!(
        e[0].contains("conditions: cannot be combined with [[obstacles]]"),
        "{e:?}"
    );
}

/// The bank follows its command with the first-order lag: flying a circle that needs a
/// 20 deg bank, one second after the start the UAV has turned less than with the ideal
/// (instant) turn, and the orbit is still held.
#[test]
fn roll_lag_slows_the_turn_in() {
    let text = BASE
        .replace("duration_s = 100.0", "duration_s = 300.0")
        .replace("dt_s = 1.0", "dt_s = 0.1");
    let ideal = run(&text);
    let lagged = run(&format!("{text}[conditions]\nroll_time_constant_s = 0.5\n"));
    let heading_at =
        |r: &standoff_sim::RunResult, k: usize| r.trajectory.uav(0).nth(k).unwrap().heading_rad;
    // Start heading 0 (east), the law turns left or right toward its course: after 1 s the
    // lagged UAV has turned less.
    let (a, b) = (heading_at(&ideal, 10).abs(), heading_at(&lagged, 10).abs());
    assert!(b < a, "lagged turned {b} rad, ideal {a} rad");
    let rms = lagged
        .summary
        .metrics
        .as_ref()
        .unwrap()
        .standoff_rms_m
        .unwrap();
    assert!(rms.is_finite() && rms < 10.0, "{rms}");
}

/// Every float of `v` is finite (TOML keeps NaN and infinity, JSON would hide them).
fn all_finite(v: &toml::Value) -> bool {
    match v {
        toml::Value::Float(x) => x.is_finite(),
        toml::Value::Array(items) => items.iter().all(all_finite),
        toml::Value::Table(t) => t.values().all(all_finite),
        _ => true,
    }
}

/// A random scenario with random conditions.
fn scenario_text(seed: u64) -> String {
    let mut rng = Pcg64::seed_from_u64(seed);
    let law = ["lvfg", "tvfg", "tlvfg", "tlvfg-plus", "npfg", "l1"][rng.random_range(0..6)];
    let dt = [0.1, 0.5, 1.0][rng.random_range(0..3)];
    let v_min = rng.random_range(8.0..14.0);
    let v = v_min + rng.random_range(0.0..3.0);
    let v_max = v + rng.random_range(0.0..6.0);
    let mut s = format!(
        "[sim]\ndt_s = {dt}\nduration_s = 120.0\nseed = {}\n[wind]\nspeed_m_s = {:.2}\ntoward_deg = {:.1}\n\
         [[uavs]]\nlaw = \"{law}\"\nposition_m = [{:.1}, {:.1}]\nheading_deg = {:.1}\nspeed_m_s = {v:.2}\n\
         speed_min_m_s = {v_min:.2}\nspeed_max_m_s = {v_max:.2}\nturn_rate_max_deg_s = {:.1}\nstandoff_radius_m = {:.1}\n",
        rng.random::<u32>(),
        rng.random_range(0.0..2.0 * v),
        rng.random_range(-180.0..180.0),
        rng.random_range(-400.0..400.0),
        rng.random_range(-400.0..400.0),
        rng.random_range(-180.0..180.0),
        rng.random_range(10.0..60.0),
        rng.random_range(10.0..100.0),
    );
    if rng.random_bool(0.5) {
        let _ = writeln!(
            s,
            "[target]\nmodel = \"stationary\"\nposition_m = [0.0, 0.0]"
        );
    } else {
        let _ = writeln!(
            s,
            "[target]\nmodel = \"constant-velocity\"\nposition_m = [0.0, 0.0]\nspeed_m_s = {:.1}\nheading_deg = {:.0}",
            rng.random_range(0.0..12.0),
            rng.random_range(-180.0..180.0)
        );
    }
    s.push_str("[conditions]\n");
    if rng.random_bool(0.5) {
        let _ = writeln!(
            s,
            "roll_time_constant_s = {:.2}\nbank_limit_deg = {:.0}\nroll_substeps = {}",
            rng.random_range(0.1..2.0),
            rng.random_range(15.0..60.0),
            rng.random_range(1..20)
        );
    }
    if rng.random_bool(0.5) {
        let _ = writeln!(
            s,
            "wind_estimate_bias_m_s = [{:.1}, {:.1}]\nwind_estimate_noise_std_m_s = {:.1}",
            rng.random_range(-4.0..4.0),
            rng.random_range(-4.0..4.0),
            rng.random_range(0.0..2.0)
        );
    }
    if rng.random_bool(0.5) {
        let level = ["light", "moderate", "severe"][rng.random_range(0..3)];
        let _ = writeln!(
            s,
            "turbulence = \"{level}\"\nturbulence_altitude_m = {:.0}",
            rng.random_range(10.0..300.0)
        );
    }
    if rng.random_bool(0.5) {
        let _ = writeln!(
            s,
            "target_update_rate_hz = {:.2}\ntarget_latency_s = {:.1}\ntarget_noise_std_m = {:.1}\n\
             target_gap_s = 3.0\ntarget_gap_every_s = {:.0}",
            rng.random_range(0.2..5.0),
            rng.random_range(0.0..2.0),
            rng.random_range(0.0..5.0),
            rng.random_range(5.0..30.0)
        );
    }
    s
}

proptest! {
    #![proptest_config(crate::common::proptest_config(96, 0x00c0_d171))]

    #[test]
    fn every_law_in_every_condition_stays_finite_and_within_its_limits(seed in any::<u64>()) {
        let text = scenario_text(seed);
        let scenario = standoff_sim::parse_scenario(&text, Path::new("scenarios/c.toml"))
            .unwrap_or_else(|e| panic!("{e}\n{text}"));
        let result = standoff_sim::run(&scenario);
        let csv = standoff_sim::trajectory_csv(&result);
        for line in csv.lines().skip(1) {
            for field in line.split(',') {
                prop_assert!(!field.is_empty() && !field.contains("NaN") && !field.contains("inf"), "{line}\n{text}");
            }
        }
        let summary = toml::Value::try_from(&result.summary).expect("the summary serialises");
        prop_assert!(all_finite(&summary), "{summary}\n{text}");
        let lim = &scenario.uavs()[0].limits;
        let dt = scenario.sim().dt_s;
        let samples: Vec<_> = result.trajectory.uav(0).collect();
        for pair in samples.windows(2) {
            let (a, b) = (pair[0], pair[1]);
            prop_assert!(b.speed_m_s >= lim.speed_min_m_s - 1e-9 && b.speed_m_s <= lim.speed_max_m_s + 1e-9);
            let turn = wrap_angle(b.heading_rad - a.heading_rad).abs();
            let max = lim.turn_rate_limit_rad_s(b.speed_m_s) * dt;
            prop_assert!(turn <= max * (1.0 + 1e-9) + 1e-12, "turned {turn}, limit {max}\n{text}");
        }
        prop_assert_eq!(standoff_sim::trajectory_csv(&standoff_sim::run(&scenario)), csv);
    }
}
