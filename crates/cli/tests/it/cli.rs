//! The CLI contract: exit codes, `--json`, `--out` files, determinism, help text.

use std::fs;
use std::path::Path;

use serde_json::Value;

use crate::helpers::{arg, code, metric, standoff, standoff_env, stderr, stdout, uav_blocks};

/// A small valid scenario: T+LVFG around a stationary target.
pub const GOOD: &str = r#"name = "cli-test"
[sim]
dt_s = 1.0
duration_s = 120.0
planning_cycle_s = 1.0
seed = 3

[[uavs]]
law = "tlvfg"
position_m = [100.0, 100.0]
heading_deg = 0.0
speed_m_s = 14.0
turn_rate_max_deg_s = 30.0
standoff_radius_m = 30.0
direction = "ccw"
fov_radius_m = 60.0

[target]
model = "stationary"
position_m = [0.0, 0.0]
"#;

/// Writes GOOD (or `text`) into `dir/name` and returns the path as an argument.
fn write_scenario(dir: &Path, name: &str, text: &str) -> String {
    let p = dir.join(name);
    fs::write(&p, text).unwrap();
    arg(&p)
}

const CONTRACT_METRICS: [&str; 8] = [
    "asb_m",
    "standoff_rms_m",
    "time_to_orbit_s",
    "distance_to_orbit_m",
    "efficiency",
    "fov_fraction",
    "min_obstacle_clearance_m",
    "distance_flown_m",
];

/// Asserts the JSON summary contract (`docs/scenario-format.md`) on a summary value.
pub fn assert_contract(v: &Value) {
    assert!(v.is_object(), "summary is an object: {v}");
    assert!(v.get("name").and_then(Value::as_str).is_some(), "name: {v}");
    assert!(
        v.get("steps").and_then(Value::as_u64).is_some(),
        "steps: {v}"
    );
    assert!(
        v.get("duration_s").and_then(Value::as_f64).is_some(),
        "duration_s: {v}"
    );
    for block in uav_blocks(v) {
        let m = block
            .get("metrics")
            .and_then(Value::as_object)
            .expect("metrics object");
        for key in CONTRACT_METRICS {
            let val = m
                .get(key)
                .unwrap_or_else(|| panic!("metrics.{key} missing in {v}"));
            assert!(
                val.is_null() || val.as_f64().is_some_and(f64::is_finite),
                "metrics.{key} = {val}"
            );
        }
    }
}

#[test]
fn usage_errors_exit_2_and_help_exits_0() {
    for args in [
        &[][..],
        &["fly"][..],
        &["run"][..],
        &["run", "a.toml", "--bogus"][..],
    ] {
        let out = standoff(args);
        assert_eq!(code(&out), Some(2), "{args:?}: {}", stderr(&out));
        assert!(stderr(&out).contains("Usage"), "{args:?}: {}", stderr(&out));
        assert!(!stderr(&out).contains("panicked"));
    }
    let out = standoff(&["--help"]);
    assert_eq!(code(&out), Some(0));
    let help = stdout(&out);
    for word in ["run", "validate", "figures", "speed_m_s", "Exit status"] {
        assert!(help.contains(word), "--help lacks {word}: {help}");
    }
    let run_help = stdout(&standoff(&["run", "--help"]));
    for word in ["--out", "--json", "trajectory.csv", "(m)"] {
        assert!(
            run_help.contains(word),
            "run --help lacks {word}: {run_help}"
        );
    }
}

#[test]
fn missing_scenario_file_is_bad_input() {
    let out = standoff(&["run", "no/such/file.toml", "--json"]);
    assert_eq!(code(&out), Some(2));
    assert!(stdout(&out).is_empty());
    let err = stderr(&out);
    assert!(err.contains("no/such/file.toml"), "{err}");
    assert_eq!(err.lines().count(), 1, "one message: {err}");
    assert_eq!(code(&standoff(&["validate", "no/such/file.toml"])), Some(2));
}

#[test]
fn json_is_one_object_with_the_contract_keys() {
    let dir = tempfile::tempdir().unwrap();
    let path = write_scenario(dir.path(), "good.toml", GOOD);
    let out = standoff(&["run", &path, "--json"]);
    assert_eq!(code(&out), Some(0), "{}", stderr(&out));
    // Parsing the whole of stdout as one value proves nothing else is printed there.
    let v: Value = serde_json::from_slice(&out.stdout).expect("stdout is exactly one JSON value");
    assert_contract(&v);
    assert_eq!(v["name"], "cli-test");
    assert_eq!(v["steps"], 120);
    let block = uav_blocks(&v)[0];
    assert!(metric(block, "distance_flown_m").is_some_and(|d| (d - 14.0 * 120.0).abs() < 1e-6));
}

#[test]
fn human_summary_without_flags() {
    let dir = tempfile::tempdir().unwrap();
    let path = write_scenario(dir.path(), "good.toml", GOOD);
    let out = standoff(&["run", &path]);
    assert_eq!(code(&out), Some(0), "{}", stderr(&out));
    let text = stdout(&out);
    assert!(text.starts_with("scenario cli-test: 120 steps"), "{text}");
    for key in ["standoff_rms_m", "asb_m", "fov_fraction", "time_to_orbit_s"] {
        assert!(text.contains(key), "{text}");
    }
}

#[test]
fn out_writes_three_files_matching_json() {
    let dir = tempfile::tempdir().unwrap();
    let path = write_scenario(dir.path(), "good.toml", GOOD);
    let out_dir = dir.path().join("out");
    let out = standoff(&["run", &path, "--out", &arg(&out_dir)]);
    assert_eq!(code(&out), Some(0), "{}", stderr(&out));
    let mut names: Vec<String> = fs::read_dir(&out_dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    assert_eq!(names, ["summary.json", "trajectory.csv", "trajectory.svg"]);
    let summary: Value =
        serde_json::from_slice(&fs::read(out_dir.join("summary.json")).unwrap()).unwrap();
    let json: Value = serde_json::from_slice(&standoff(&["run", &path, "--json"]).stdout).unwrap();
    assert_eq!(summary, json);
    let csv = fs::read_to_string(out_dir.join("trajectory.csv")).unwrap();
    assert!(csv.starts_with("t_s,"), "{}", &csv[..80.min(csv.len())]);
    assert_eq!(csv.lines().count(), 1 + 121, "header + one row per sample");
    let svg = fs::read_to_string(out_dir.join("trajectory.svg")).unwrap();
    assert!(svg.starts_with("<svg") && svg.trim_end().ends_with("</svg>"));
    for text in [
        "east x (m)",
        "north y (m)",
        "target",
        "standoff circle",
        "T+LVFG",
        "cli-test",
    ] {
        assert!(svg.contains(text), "svg lacks {text}");
    }
}

#[test]
fn two_runs_are_byte_identical_whatever_the_thread_count() {
    let dir = tempfile::tempdir().unwrap();
    let noisy = GOOD.replace(
        "model = \"stationary\"\nposition_m = [0.0, 0.0]",
        "model = \"ncv\"\nposition_m = [0.0, 0.0]\nspeed_m_s = 5.0\nheading_deg = -45.0\nspeed_max_m_s = 12.0\naccel_noise_m_s_per_sqrt_s = 0.1",
    );
    assert_ne!(noisy, GOOD);
    let path = write_scenario(dir.path(), "noisy.toml", &noisy);
    let a = dir.path().join("a");
    let b = dir.path().join("b");
    let ra = standoff_env(
        &["run", &path, "--out", &arg(&a)],
        &[("RAYON_NUM_THREADS", "1")],
    );
    let rb = standoff_env(
        &["run", &path, "--out", &arg(&b)],
        &[("RAYON_NUM_THREADS", "2")],
    );
    assert_eq!(code(&ra), Some(0), "{}", stderr(&ra));
    assert_eq!(code(&rb), Some(0), "{}", stderr(&rb));
    for f in ["trajectory.csv", "summary.json", "trajectory.svg"] {
        assert!(
            fs::read(a.join(f)).unwrap() == fs::read(b.join(f)).unwrap(),
            "{f} differs"
        );
    }
}

#[test]
fn unwritable_out_is_a_failure_not_bad_input() {
    let dir = tempfile::tempdir().unwrap();
    let path = write_scenario(dir.path(), "good.toml", GOOD);
    let blocker = dir.path().join("file");
    fs::write(&blocker, "x").unwrap();
    let out = standoff(&["run", &path, "--out", &arg(&blocker.join("sub"))]);
    assert_eq!(code(&out), Some(1), "{}", stderr(&out));
    assert!(stderr(&out).starts_with("error: "), "{}", stderr(&out));
    assert!(!stderr(&out).contains("panicked"));
}

#[test]
fn validate_accepts_good_input() {
    let dir = tempfile::tempdir().unwrap();
    let path = write_scenario(dir.path(), "good.toml", GOOD);
    let out = standoff(&["validate", &path]);
    assert_eq!(code(&out), Some(0), "{}", stderr(&out));
    assert!(stdout(&out).contains("ok (cli-test)"));
}

#[test]
fn doubtful_input_warns_on_stderr_and_still_runs() {
    let dir = tempfile::tempdir().unwrap();
    let windy = format!("{GOOD}\n[wind]\nspeed_m_s = 14.0\ntoward_deg = -45.0\n");
    let path = write_scenario(dir.path(), "windy.toml", &windy);
    let out = standoff(&["run", &path, "--json"]);
    assert_eq!(code(&out), Some(0), "{}", stderr(&out));
    assert!(stderr(&out).contains("warning:"), "{}", stderr(&out));
    let v: Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_contract(&v);
    assert!(v.to_string().contains("wind_at_or_above_airspeed"), "{v}");
}

#[test]
fn figures_only_unknown_id_is_bad_input() {
    let out = standoff(&[
        "figures",
        "--only",
        "fig99",
        "--out",
        "/nonexistent-never-written",
    ]);
    assert_eq!(code(&out), Some(2));
    assert!(
        stderr(&out).contains("fig99") && stderr(&out).contains("fig07"),
        "{}",
        stderr(&out)
    );
}
