//! Fuzz target `scenario`: arbitrary bytes parsed and validated as a scenario; a valid one is
//! run for at most `MAX_STEPS` steps and its outputs checked for NaN and infinity, and a UAV
//! that flew into an obstacle without the `obstacle_unavoidable` flag is a finding (the
//! no-fly-zone promise of docs/obstacles.md). The seed corpus (scenarios/*.toml) holds
//! obstacle scenarios with and without wind.
//!
//! Run: `cargo +nightly fuzz run scenario` from the repository root (see docs/testing.md).
#![no_main]

use std::path::Path;

use libfuzzer_sys::fuzz_target;

/// Steps run at most per input (a longer scenario is cut to this many steps).
const MAX_STEPS: u64 = 2_000;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    // As if it were a file in scenarios/: run from the repository root, the shipped maps
    // (scenarios/maps/) resolve, so the seed corpus (scenarios/*.toml) is valid.
    let path = Path::new("scenarios/fuzz.toml");
    let Ok(scenario) = standoff_sim::parse_scenario(text, path) else {
        return;
    };
    let scenario = if scenario.sim().steps > MAX_STEPS {
        match cut_duration(text, scenario.sim().dt_s) {
            Some(cut) => match standoff_sim::parse_scenario(&cut, path) {
                Ok(s) => s,
                Err(e) => panic!("cutting the duration made a valid scenario invalid: {e}"),
            },
            None => return,
        }
    } else {
        scenario
    };
    assert!(
        scenario.sim().steps <= MAX_STEPS,
        "steps = {}",
        scenario.sim().steps
    );
    let result = standoff_sim::run(&scenario);
    let json = standoff_sim::summary_json(&result);
    // serde_json cannot hold NaN or infinity: a summary that parses back holds none.
    if let Err(e) = serde_json::from_str::<serde_json::Value>(&json) {
        panic!("summary is not valid JSON ({e}):\n{json}");
    }
    // Entering a no-fly zone is only allowed with the flag that says it could not be helped.
    for uav in &result.summary.uavs {
        if let Some(c) = uav.metrics.min_obstacle_clearance_m {
            assert!(
                c >= 0.0 || uav.flags.contains(&standoff_sim::Flag::ObstacleUnavoidable),
                "{} entered an obstacle by {} m without the obstacle_unavoidable flag",
                uav.name,
                -c
            );
        }
    }
    let csv = standoff_sim::trajectory_csv(&result);
    for field in csv.lines().skip(1).flat_map(|l| l.split(',')) {
        if let Ok(x) = field.parse::<f64>() {
            assert!(x.is_finite(), "trajectory has {field}");
        }
    }
});

/// The scenario text with `sim.duration_s` set to `MAX_STEPS * dt_s` (`None` if the text
/// has no `[sim]` table, which a valid scenario always has).
fn cut_duration(text: &str, dt_s: f64) -> Option<String> {
    let mut table: toml::Table = toml::from_str(text).ok()?;
    let sim = table.get_mut("sim")?.as_table_mut()?;
    sim.insert(
        "duration_s".into(),
        toml::Value::Float(MAX_STEPS as f64 * dt_s),
    );
    toml::to_string(&table).ok()
}
