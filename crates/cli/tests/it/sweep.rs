//! `standoff sweep` and `standoff sweep-merge` end to end: outputs, thread-count
//! independence, shards (explicit and from the job-array environment) merged byte for byte,
//! and the bad-input paths (exit 2, nothing written).

use std::fs;
use std::path::Path;

use crate::helpers::{arg, code, standoff_env, stderr, stdout};

const SWEEP: &str = r#"name = "cli-sweep"
[sim]
dt_s = 1.0
duration_s = 60.0

[[uavs]]
law = "tlvfg"
position_m = [120.0, 80.0]
heading_deg = 0.0
speed_m_s = 14.0
turn_rate_max_deg_s = 30.0
standoff_radius_m = 40.0

[target]
model = "ncv"
position_m = [0.0, 0.0]
speed_m_s = 3.0
heading_deg = 30.0
speed_max_m_s = 6.0
accel_noise_m_s_per_sqrt_s = 0.5

[sweep]
seeds = 3
"uavs[0].law" = ["lvfg", "tlvfg"]
"wind.speed_m_s" = [0.0, 4.0]
"#;

const FILES: [&str; 3] = ["runs.csv", "stats.csv", "sweep.json"];

fn write(dir: &Path, name: &str, text: &str) -> String {
    let p = dir.join(name);
    fs::write(&p, text).unwrap();
    arg(&p)
}

fn sweep(args: &[&str], env: &[(&str, &str)]) -> std::process::Output {
    let mut all = vec!["sweep"];
    all.extend_from_slice(args);
    standoff_env(&all, env)
}

fn read(dir: &Path, f: &str) -> Vec<u8> {
    fs::read(dir.join(f)).unwrap_or_else(|e| panic!("{}/{f}: {e}", dir.display()))
}

#[test]
fn sweep_writes_runs_and_stats_in_a_fixed_order_whatever_the_threads() {
    let dir = tempfile::tempdir().unwrap();
    let scenario = write(dir.path(), "s.toml", SWEEP);
    let (one, two) = (dir.path().join("one"), dir.path().join("two"));
    let r1 = sweep(
        &[&scenario, "--out", &arg(&one)],
        &[("RAYON_NUM_THREADS", "1")],
    );
    let r2 = sweep(
        &[&scenario, "--out", &arg(&two)],
        &[("RAYON_NUM_THREADS", "2")],
    );
    assert_eq!(code(&r1), Some(0), "{}", stderr(&r1));
    assert_eq!(code(&r2), Some(0), "{}", stderr(&r2));
    assert!(
        stdout(&r1).contains("12 of 12 runs (4 grid points x 3 seeds)"),
        "{}",
        stdout(&r1)
    );
    for f in FILES {
        assert!(
            read(&one, f) == read(&two, f),
            "{f} differs between 1 and 2 threads"
        );
    }
    let runs = String::from_utf8(read(&one, "runs.csv")).unwrap();
    let lines: Vec<&str> = runs.lines().collect();
    assert_eq!(lines.len(), 13);
    assert!(lines[0].starts_with(
        "run,point,uavs[0].law,wind.speed_m_s,seed,standoff_radius_below_turn_radius,\
         wind_at_or_above_airspeed,orbit_infeasible,obstacle_unavoidable,asb_m,"
    ));
    assert!(lines[1].starts_with("0,0,lvfg,0.0,0,"), "{}", lines[1]);
    assert!(lines[12].starts_with("11,3,tlvfg,4.0,2,"), "{}", lines[12]);
    let stats = String::from_utf8(read(&one, "stats.csv")).unwrap();
    assert!(stats.contains("\n3,tlvfg,4.0,standoff_rms_m,3,"), "{stats}");
}

#[test]
fn three_shards_merged_equal_one_run_byte_for_byte() {
    let dir = tempfile::tempdir().unwrap();
    let scenario = write(dir.path(), "s.toml", SWEEP);
    let whole = dir.path().join("whole");
    let r = sweep(&[&scenario, "--out", &arg(&whole)], &[]);
    assert_eq!(code(&r), Some(0), "{}", stderr(&r));
    // Shard 0 explicitly, shard 1 as a Slurm array task (1-based array), shard 2 as a
    // Kubernetes indexed-job pod.
    let shards: Vec<_> = (0..3)
        .map(|k| dir.path().join(format!("shard{k}")))
        .collect();
    let runs = [
        sweep(
            &[&scenario, "--out", &arg(&shards[0]), "--shard", "0/3"],
            &[],
        ),
        sweep(
            &[&scenario, "--out", &arg(&shards[1]), "--shard", "3"],
            &[("SLURM_ARRAY_TASK_ID", "2"), ("SLURM_ARRAY_TASK_MIN", "1")],
        ),
        sweep(
            &[&scenario, "--out", &arg(&shards[2]), "--shard", "3"],
            &[("JOB_COMPLETION_INDEX", "2")],
        ),
    ];
    for r in &runs {
        assert_eq!(code(r), Some(0), "{}", stderr(r));
    }
    assert!(
        stdout(&runs[1]).starts_with("shard 1/3: 4 of 12 runs"),
        "{}",
        stdout(&runs[1])
    );
    assert!(
        !shards[0].join("stats.csv").exists(),
        "a shard has no stats.csv"
    );
    let merged = dir.path().join("merged");
    let m = standoff_env(
        &[
            "sweep-merge",
            &arg(&shards[2]),
            &arg(&shards[0]),
            &arg(&shards[1]),
            "--out",
            &arg(&merged),
        ],
        &[],
    );
    assert_eq!(code(&m), Some(0), "{}", stderr(&m));
    for f in FILES {
        assert!(
            read(&merged, f) == read(&whole, f),
            "merged {f} differs from one run"
        );
    }
}

#[test]
fn bad_input_exits_2_with_one_message_and_writes_nothing() {
    let dir = tempfile::tempdir().unwrap();
    let scenario = write(dir.path(), "s.toml", SWEEP);
    let out = dir.path().join("out");
    let no_sweep = write(
        dir.path(),
        "plain.toml",
        SWEEP.split("[sweep]").next().unwrap(),
    );
    let bad_value = write(
        dir.path(),
        "bad.toml",
        &SWEEP.replace("[0.0, 4.0]", "[0.0, -4.0]"),
    );
    let huge = write(
        dir.path(),
        "huge.toml",
        &SWEEP.replace("seeds = 3", "seeds = 20000000"),
    );
    let cases: Vec<(Vec<&str>, &str)> = vec![
        (
            vec![&scenario, "--out", out.to_str().unwrap(), "--shard", "3/3"],
            "needs N >= 1 and 0 <= K < N",
        ),
        (
            vec![&scenario, "--out", out.to_str().unwrap(), "--shard", "x/3"],
            "K must be a whole number",
        ),
        (
            vec![&scenario, "--out", out.to_str().unwrap(), "--shard", "3"],
            "no shard index",
        ),
        (
            vec![&no_sweep, "--out", out.to_str().unwrap()],
            "the scenario has no [sweep] table",
        ),
        (
            vec![&bad_value, "--out", out.to_str().unwrap()],
            "wind.speed_m_s",
        ),
        (
            vec![&huge, "--out", out.to_str().unwrap()],
            "more than the limit of 10000000",
        ),
        (
            vec!["missing.toml", "--out", out.to_str().unwrap()],
            "missing.toml: cannot read",
        ),
    ];
    for (args, expected) in cases {
        let r = sweep(&args, &[]);
        assert_eq!(code(&r), Some(2), "{args:?}: {}", stderr(&r));
        let err = stderr(&r);
        assert!(
            err.starts_with("error: ") && err.contains(expected),
            "{args:?}: {err}"
        );
        assert!(!err.contains("panicked"), "{err}");
        assert!(!out.exists(), "{args:?} wrote {}", out.display());
    }
    // Merge: a folder that is no shard, and an incomplete set of shards.
    let s0 = dir.path().join("s0");
    let r = sweep(&[&scenario, "--out", &arg(&s0), "--shard", "0/2"], &[]);
    assert_eq!(code(&r), Some(0), "{}", stderr(&r));
    for (dirs, expected) in [
        (vec![arg(dir.path())], "sweep.json: cannot read"),
        (vec![arg(&s0)], "run 1 is missing"),
    ] {
        let mut args = vec!["sweep-merge"];
        args.extend(dirs.iter().map(String::as_str));
        args.extend(["--out", out.to_str().unwrap()]);
        let r = standoff_env(&args, &[]);
        assert_eq!(code(&r), Some(2), "{}", stderr(&r));
        assert!(stderr(&r).contains(expected), "{}", stderr(&r));
        assert!(!out.exists());
    }
}
