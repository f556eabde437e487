//! Shared helpers: a valid base scenario and error collection.

use std::path::Path;

/// A valid single-UAV scenario; tests edit it with `str::replace`.
pub const BASE: &str = r#"name = "base"

[sim]
dt_s = 1.0
duration_s = 100.0

[[uavs]]
law = "tlvfg"
position_m = [100.0, 100.0]
heading_deg = 0.0
speed_m_s = 14.0
turn_rate_max_deg_s = 30.0
standoff_radius_m = 30.0

[target]
model = "stationary"
position_m = [0.0, 0.0]
"#;

/// The error lines of `text` (panics if it validates).
pub fn errors(text: &str) -> Vec<String> {
    match standoff_sim::parse_scenario(text, Path::new("scenarios/bad.toml")) {
        Ok(_) => panic!("scenario validated:\n{text}"),
        Err(e) => {
            assert!(e.is_bad_input());
            e.to_string().lines().map(str::to_owned).collect()
        }
    }
}

/// The repository's root.
pub fn root() -> std::path::PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

/// Rewrites (with STANDOFF_UPDATE_RESULTS=1) or checks block `key` of docs/results.md.
pub fn check_block(key: &str, table: &str) {
    let path = root().join("docs/results.md");
    let mut doc = std::fs::read_to_string(&path).unwrap();
    let (begin, end) = (
        format!("<!-- measured:{key} -->\n"),
        format!("<!-- /measured:{key} -->"),
    );
    let (b, e) = (
        doc.find(&begin).unwrap() + begin.len(),
        doc.find(&end).unwrap(),
    );
    if doc[b..e] != *table {
        assert!(
            std::env::var_os("STANDOFF_UPDATE_RESULTS").is_some(),
            "docs/results.md block {key} differs from the measured values:\n{table}"
        );
        doc.replace_range(b..e, table);
        std::fs::write(&path, doc).unwrap();
    }
}

/// The proptest configuration of these tests: `cases` cases (or `PROPTEST_CASES`) from the
/// fixed `seed` (or `PROPTEST_RNG_SEED`), so that CI tests the same inputs on every run,
/// and no regression files written into the source tree.
pub fn proptest_config(cases: u32, seed: u64) -> proptest::test_runner::Config {
    use proptest::test_runner::{Config, RngSeed};
    let default = Config::default();
    let from_env = std::env::var_os("PROPTEST_CASES").is_some();
    Config {
        cases: if from_env { default.cases } else { cases },
        rng_seed: match default.rng_seed {
            RngSeed::Random => RngSeed::Fixed(seed),
            fixed => fixed,
        },
        failure_persistence: None,
        ..default
    }
}
