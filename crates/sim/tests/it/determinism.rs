//! Same scenario and seed: byte-identical outputs; another seed: another run.

use std::path::Path;

fn outputs(s: &standoff_sim::Scenario) -> (String, String) {
    let r = standoff_sim::run(s);
    (
        standoff_sim::summary_json(&r),
        standoff_sim::trajectory_csv(&r),
    )
}

#[test]
fn two_runs_are_byte_identical_and_the_seed_matters() {
    // The NCV target draws random accelerations every step.
    let s = standoff_sim::load_scenario(Path::new("../../scenarios/fig11-kinematic.toml")).unwrap();
    let (json_a, csv_a) = outputs(&s);
    let (json_b, csv_b) = outputs(&s);
    assert_eq!(json_a, json_b);
    assert_eq!(csv_a, csv_b);
    let (json_c, csv_c) = outputs(&s.clone().with_seed(s.sim().seed + 1));
    assert_ne!(csv_a, csv_c);
    assert_ne!(json_a, json_c);
}

#[test]
fn written_files_are_byte_identical() {
    let s = standoff_sim::load_scenario(Path::new("../../scenarios/fig12-wind13.toml")).unwrap();
    let base = std::env::temp_dir().join(format!("standoff-sim-det-{}", std::process::id()));
    let mut contents = Vec::new();
    for run in ["a", "b"] {
        let (json, csv) = outputs(&s);
        let dir = base.join(run);
        standoff_sim::write_outputs_atomic(
            &dir,
            &[
                ("summary.json", json.as_bytes()),
                ("trajectory.csv", csv.as_bytes()),
            ],
        )
        .unwrap();
        contents.push((
            std::fs::read(dir.join("summary.json")).unwrap(),
            std::fs::read(dir.join("trajectory.csv")).unwrap(),
        ));
    }
    assert!(contents[0] == contents[1]);
    std::fs::remove_dir_all(&base).unwrap();
}
