//! The opt-in recording for replays (`standoff_sim::record`): it changes nothing of the run,
//! keeps what the replay draws, and decimates by its documented rule.

use std::path::Path;

use proptest::prelude::*;
use standoff_sim::record::{RecordOptions, Recording, run_recorded};

fn load(name: &str) -> standoff_sim::Scenario {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../scenarios")
        .join(name);
    standoff_sim::load_scenario(&path).unwrap_or_else(|e| panic!("{name}: {e}"))
}

fn recorded(s: &standoff_sim::Scenario, o: &RecordOptions) -> (standoff_sim::RunResult, Recording) {
    run_recorded(s, o, &mut |_| {})
}

#[test]
fn recording_changes_nothing_of_the_run() {
    for name in [
        "fig14-kouvola.toml",
        "fig15a.toml",
        "obstacle-appears.toml",
        "fig12-wind02.toml",
    ] {
        let s = load(name);
        let plain = standoff_sim::run(&s);
        let (rec_run, rec) = recorded(&s, &RecordOptions::default());
        assert_eq!(plain.trajectory, rec_run.trajectory, "{name}");
        assert_eq!(
            standoff_sim::summary_json(&plain),
            standoff_sim::summary_json(&rec_run),
            "{name}"
        );
        assert_eq!(rec.uavs.len(), s.uavs().len(), "{name}");
    }
}

#[test]
fn a_predictor_run_keeps_every_cloud_with_its_weights_and_the_candidates() {
    let s = load("fig14-kouvola.toml");
    let (result, rec) = recorded(&s, &RecordOptions::default());
    let u = &rec.uavs[0];
    assert_eq!(rec.cloud_every, 1);
    assert_eq!(u.clouds.len(), result.trajectory.len());
    for (k, c) in u.clouds.iter().enumerate() {
        assert_eq!(
            (c.sample, c.particle_count, c.positions.len()),
            (k, 100, 100)
        );
        let total: f64 = c.weights.iter().sum();
        assert!(
            (total - 1.0).abs() < 1e-9,
            "sample {k}: weights sum to {total}"
        );
        assert!(c.positions.iter().all(|p| p.is_finite()));
    }
    // Candidates change with the planning cycles (every sample here), 50 each.
    assert!(u.candidates.len() > 100, "{} changes", u.candidates.len());
    assert!(u.candidates.iter().all(|c| c.value.len() == 50));
    assert!(
        u.candidates
            .windows(2)
            .all(|w| w[0].from < w[1].from && w[0].value != w[1].value)
    );
    // No obstacles: no detour.
    assert!(u.detours.is_empty());
}

#[test]
fn an_obstacle_run_records_the_detours_it_follows() {
    let s = load("fig15a.toml");
    let (result, rec) = recorded(&s, &RecordOptions::default());
    let u = &rec.uavs[0];
    assert!(!u.detours.is_empty());
    // A detour is recorded exactly while the UAV follows a plan (avoiding by plan; the guard
    // alone sets `avoiding` without a plan, so each detour sample is an avoiding one).
    for (k, s) in result.trajectory.iter().enumerate() {
        let i = u.detours.partition_point(|c| c.from <= k);
        let path = i.checked_sub(1).map(|i| &u.detours[i].value);
        if path.is_some_and(|p| !p.is_empty()) {
            assert!(
                s.uavs[0].avoiding,
                "sample {k}: a detour while not avoiding"
            );
        }
    }
    for d in u.detours.iter().filter(|d| !d.value.is_empty()) {
        assert!(d.value.len() >= 2);
        for w in d.value.windows(2) {
            assert!(
                w[0].distance(w[1]) <= 5.0 + 1e-6,
                "points {} m apart",
                w[0].distance(w[1])
            );
        }
    }
}

proptest! {
    #![proptest_config(crate::common::proptest_config(12, 0x005e_c04d))]

    /// Decimation: at most `particles_per_cloud` particles per cloud, clouds every
    /// `ceil(kept * per_cloud / budget)` samples and at the last, within the budget.
    #[test]
    fn clouds_are_decimated_by_the_documented_rule(cap in 1usize..150, budget in 1usize..40_000, seed in 0u64..1000) {
        let s = load("fig14-kouvola.toml").with_seed(seed);
        let mut o = RecordOptions::default();
        o.particles_per_cloud = cap;
        o.particle_budget = budget;
        let (result, rec) = recorded(&s, &o);
        let kept = result.trajectory.len();
        let per = cap.min(100);
        let every = (kept * per).div_ceil(budget).max(1);
        prop_assert_eq!(rec.cloud_every, every);
        let clouds = &rec.uavs[0].clouds;
        let want: Vec<usize> = (0..kept).filter(|k| k % every == 0 || k + 1 == kept).collect();
        let got: Vec<usize> = clouds.iter().map(|c| c.sample).collect();
        prop_assert_eq!(got, want);
        for c in clouds {
            prop_assert_eq!(c.positions.len(), per);
            prop_assert_eq!(c.weights.len(), per);
        }
        let total: usize = clouds.iter().map(|c| c.positions.len()).sum();
        prop_assert!(total <= budget + 2 * per, "{} particles kept for a budget of {}", total, budget);
    }
}
