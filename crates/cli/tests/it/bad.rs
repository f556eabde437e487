//! Bad scenario files (crates/cli/tests/bad/*.toml): each exits 2 with its expected message, writes no
//! file and never panics; every file of the folder has an expectation here.

use std::path::Path;

use crate::helpers::{arg, code, repo, standoff, stderr, stdout};

/// The bad files' folder, relative to the repository root (the tests' working folder).
const BAD: &str = "crates/cli/tests/bad";

/// (file, texts the error message must contain). Line numbers are those of the files.
const EXPECTED: &[(&str, &[&str])] = &[
    (
        "bad_direction.toml",
        &[
            "uavs[0].direction: unknown direction \"sideways\", expected \"ccw\" or \"cw\" (line 14)",
        ],
    ),
    (
        "decreasing_times.toml",
        &["target.times_s[2]: times must increase, got 10 after 20 (line 20)"],
    ),
    (
        "empty_file.toml",
        &[
            "sim: missing required section [sim]",
            "target: missing required section [target]",
            "uavs: missing required section [[uavs]]",
        ],
    ),
    (
        "empty_waypoints.toml",
        &["target.points_m: must list at least 2 waypoints, got 0 (line 19)"],
    ),
    (
        "infinite_duration.toml",
        &["sim.duration_s: must be a finite number, got inf (line 3)"],
    ),
    (
        "malformed_toml.toml",
        &["unclosed table, expected `]` (line 1)"],
    ),
    (
        "missing_map_file.toml",
        &[
            "target.map: cannot read map \"maps/does-not-exist.geojson\"",
            "(line 19)",
        ],
    ),
    (
        "missing_target_section.toml",
        &["target: missing required section [target]"],
    ),
    (
        "missing_uavs.toml",
        &["uavs: missing required section [[uavs]]"],
    ),
    (
        "nan_radius.toml",
        &["uavs[0].standoff_radius_m: must be a finite number, got NaN (line 13)"],
    ),
    (
        "negative_speed.toml",
        &["tests/bad/negative_speed.toml: uavs[0].speed_m_s: must be > 0, got -3 (line 11)"],
    ),
    (
        "not_utf8.toml",
        &["cannot read the scenario file: the file is not UTF-8 text"],
    ),
    (
        "several_problems.toml",
        &[
            "uavs[0].speed_m_s: must be > 0, got -3 (line 11)",
            "uavs[0].standoff_radius_m: must be > 0, got -30 (line 13)",
            "uavs[0].fov_radius_m: must be a finite number, got NaN (line 15)",
        ],
    ),
    (
        "too_many_steps.toml",
        &[
            "sim.duration_s:",
            "more than the limit of 10000000 (line 3)",
        ],
    ),
    (
        "unknown_key.toml",
        &[
            "uavs[0].speeed_m_s: unknown field `speeed_m_s`",
            "(line 11)",
        ],
    ),
    (
        "unknown_law.toml",
        &["uavs[0].law: unknown law \"pid\"", "(line 8)"],
    ),
    (
        "wrong_type.toml",
        &["sim.dt_s: invalid type: string \"one second\", expected f64 (line 2)"],
    ),
    ("zero_dt.toml", &["sim.dt_s: must be > 0, got 0 (line 2)"]),
];

#[test]
fn every_bad_file_has_an_expectation() {
    let mut files: Vec<String> = std::fs::read_dir(repo().join(BAD))
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|n| n.ends_with(".toml"))
        .collect();
    files.sort();
    let listed: Vec<&str> = EXPECTED.iter().map(|(f, _)| *f).collect();
    assert_eq!(files, listed);
}

#[test]
fn bad_files_exit_2_with_their_message_and_write_nothing() {
    for (file, texts) in EXPECTED {
        let rel = format!("{BAD}/{file}");
        let out_dir = tempfile::tempdir().unwrap();
        let out_path = out_dir.path().join("out");
        for args in [
            vec![
                "run".to_owned(),
                rel.clone(),
                "--out".into(),
                arg(&out_path),
                "--json".into(),
            ],
            vec!["validate".to_owned(), rel.clone()],
        ] {
            let argv: Vec<&str> = args.iter().map(String::as_str).collect();
            let out = standoff(&argv);
            let err = stderr(&out);
            assert_eq!(code(&out), Some(2), "{file} {argv:?}: {err}");
            assert!(
                err.starts_with(&format!("error: {BAD}/{file}: ")),
                "{file}: {err}"
            );
            for t in *texts {
                assert!(err.contains(t), "{file}: expected {t:?} in\n{err}");
            }
            assert!(!err.contains("panicked"), "{file}: {err}");
            assert!(stdout(&out).is_empty(), "{file}: stdout {}", stdout(&out));
        }
        assert!(
            !Path::new(&out_path).exists(),
            "{file}: wrote {}",
            out_path.display()
        );
    }
}
