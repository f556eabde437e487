//! Shared helpers: run the `standoff` binary, locate the repository, read JSON.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

use serde_json::Value;

/// The repository root (two folders above this package's manifest, crates/cli).
pub fn repo() -> PathBuf {
    let cli = Path::new(env!("CARGO_MANIFEST_DIR"));
    cli.ancestors().nth(2).unwrap_or(cli).to_path_buf()
}

/// Runs the `standoff` binary with `args` from the repository root.
pub fn standoff(args: &[&str]) -> Output {
    standoff_env(args, &[])
}

/// Runs the `standoff` binary with `args` and extra environment variables.
pub fn standoff_env(args: &[&str], env: &[(&str, &str)]) -> Output {
    let mut cmd = Command::new(env!("CARGO_BIN_EXE_standoff"));
    cmd.args(args).current_dir(repo());
    for (k, v) in env {
        cmd.env(k, v);
    }
    cmd.output().expect("the standoff binary starts")
}

/// Runs the `standoff` binary with `args` from the folder `dir` (not the repository).
pub fn standoff_in(dir: &Path, args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_standoff"))
        .args(args)
        .current_dir(dir)
        .output()
        .expect("the standoff binary starts")
}

/// Exit code (None when killed by a signal).
pub fn code(out: &Output) -> Option<i32> {
    out.status.code()
}

/// stdout as text.
pub fn stdout(out: &Output) -> String {
    String::from_utf8_lossy(&out.stdout).into_owned()
}

/// stderr as text.
pub fn stderr(out: &Output) -> String {
    String::from_utf8_lossy(&out.stderr).into_owned()
}

/// `path` relative to the repository as a string argument.
pub fn arg(path: &Path) -> String {
    path.to_string_lossy().into_owned()
}

/// The scenario files under scenarios/, sorted.
pub fn scenario_files() -> Vec<PathBuf> {
    let mut files: Vec<PathBuf> = std::fs::read_dir(repo().join("scenarios"))
        .expect("scenarios/ exists")
        .map(|e| e.expect("dir entry").path())
        .filter(|p| p.extension().is_some_and(|e| e == "toml"))
        .collect();
    files.sort();
    files
}

/// `standoff run --json SCENARIO` parsed; panics with stderr when it fails.
pub fn run_json(scenario: &str) -> Value {
    let out = standoff(&["run", scenario, "--json"]);
    assert_eq!(
        code(&out),
        Some(0),
        "run {scenario} failed: {}",
        stderr(&out)
    );
    serde_json::from_slice(&out.stdout).expect("--json prints JSON")
}

/// The per-UAV summary objects of a summary: `uavs[..]` or the summary itself.
pub fn uav_blocks(summary: &Value) -> Vec<&Value> {
    match summary.get("uavs").and_then(Value::as_array) {
        Some(uavs) => uavs.iter().collect(),
        None => vec![summary],
    }
}

/// Metric `key` of UAV block `block` as f64 (None for null).
pub fn metric(block: &Value, key: &str) -> Option<f64> {
    block
        .get("metrics")
        .and_then(|m| m.get(key))
        .and_then(Value::as_f64)
}

/// Every number anywhere in a JSON value.
pub fn numbers(v: &Value, out: &mut Vec<f64>) {
    match v {
        Value::Number(n) => out.extend(n.as_f64()),
        Value::Array(a) => a.iter().for_each(|x| numbers(x, out)),
        Value::Object(m) => m.values().for_each(|x| numbers(x, out)),
        _ => {}
    }
}

/// `standoff figures --out DIR` (every figure), run once per test binary: the figure test
/// and the baselines table test read the same files. DIR is under the target's temporary
/// folder; returns it and the command's output.
pub fn all_figures() -> &'static (PathBuf, Output) {
    static FIGURES: std::sync::OnceLock<(PathBuf, Output)> = std::sync::OnceLock::new();
    FIGURES.get_or_init(|| {
        let dir = Path::new(env!("CARGO_TARGET_TMPDIR"))
            .join(format!("standoff-figures-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        let out = standoff(&["figures", "--out", &arg(&dir)]);
        (dir, out)
    })
}
