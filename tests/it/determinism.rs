//! Determinism: every shipped scenario gives byte-identical trajectory.csv and summary.json
//! with RAYON_NUM_THREADS=1 and =2, and across two runs.

use std::fs;

use crate::helpers::{arg, code, scenario_files, standoff_env, stderr};

#[test]
fn every_scenario_is_byte_identical_on_one_and_two_threads() {
    let dir = tempfile::tempdir().unwrap();
    let files = scenario_files();
    assert!(files.len() >= 10, "only {} scenarios", files.len());
    for scenario in files {
        let stem = scenario.file_stem().unwrap().to_string_lossy().into_owned();
        let mut outputs = Vec::new();
        for (run, threads) in ["1", "2", "2"].into_iter().enumerate() {
            let out = dir.path().join(format!("{stem}-{run}"));
            let r = standoff_env(
                &["run", &arg(&scenario), "--out", &arg(&out)],
                &[("RAYON_NUM_THREADS", threads)],
            );
            assert_eq!(code(&r), Some(0), "{stem}: {}", stderr(&r));
            outputs.push(
                ["trajectory.csv", "summary.json"]
                    .map(|f| fs::read(out.join(f)).unwrap_or_else(|e| panic!("{stem}/{f}: {e}"))),
            );
        }
        for f in 0..2 {
            assert!(!outputs[0][f].is_empty(), "{stem}: empty output");
            assert!(
                outputs[0][f] == outputs[1][f],
                "{stem}: file {f} differs, 1 vs 2 threads"
            );
            assert!(
                outputs[1][f] == outputs[2][f],
                "{stem}: file {f} differs between runs"
            );
        }
    }
}
