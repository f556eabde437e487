//! The particle predictor wired into the loop: validation, tracking quality, determinism.

use std::path::Path;

use crate::common::errors;

fn load(name: &str) -> standoff_sim::Scenario {
    standoff_sim::load_scenario(Path::new(&format!("../../scenarios/{name}.toml"))).unwrap()
}

#[test]
fn fig14_estimates_follow_the_road_target() {
    for name in ["fig14-crossroads", "fig14-kouvola"] {
        let r = standoff_sim::run(&load(name));
        let m = r.summary.metrics.as_ref().unwrap();
        // A 2 m sensor noise and 100 road particles: the estimate stays within a few metres.
        let est = m.estimation_rms_m.unwrap();
        assert!(est < 5.0, "{name}: estimation RMS {est} m");
        assert!(m.time_to_orbit_s.is_some(), "{name}");
        assert!(m.fov_fraction.unwrap() > 0.5, "{name}: {m:?}");
        // Every sample carries the estimate; the plan starts at the first sample.
        assert!(r.trajectory.iter().all(|s| s.uavs[0].track.is_some()));
        assert!(
            r.trajectory
                .iter()
                .all(|s| s.uavs[0].track.unwrap().destination.is_some())
        );
        let csv = standoff_sim::trajectory_csv(&r);
        assert!(
            csv.lines()
                .next()
                .unwrap()
                .ends_with(",uav0_dest_y_m,uav0_searching")
        );
    }
}

#[test]
fn a_hidden_target_is_detected_less_often() {
    for (full, hidden) in [
        ("fig14-crossroads", "fig14-crossroads-pd07"),
        ("fig14-kouvola", "fig14-kouvola-pd07"),
    ] {
        let detections = |name: &str| {
            let r = standoff_sim::run(&load(name));
            let seen = r.trajectory.iter().filter(|s| s.uavs[0].in_fov).count();
            let detected = r.trajectory.iter().filter(|s| s.uavs[0].detected).count();
            detected as f64 / seen as f64
        };
        assert_eq!(detections(full), 1.0, "{full}");
        let share = detections(hidden);
        // 0.7 on a few hundred looks: well inside (0.6, 0.8).
        assert!(
            share > 0.6 && share < 0.8,
            "{hidden}: detected {share} of the looks in view"
        );
    }
}

#[test]
fn predictor_runs_are_byte_identical() {
    let s = load("fig14-kouvola-pd07");
    let a = standoff_sim::run(&s);
    let b = standoff_sim::run(&s);
    assert_eq!(
        standoff_sim::trajectory_csv(&a),
        standoff_sim::trajectory_csv(&b)
    );
    assert_eq!(
        standoff_sim::summary_json(&a),
        standoff_sim::summary_json(&b)
    );
}

const FREE: &str = r#"[sim]
dt_s = 1.0
duration_s = 50.0

[target]
model = "constant-velocity"
position_m = [0.0, 0.0]
speed_m_s = 5.0
heading_deg = 0.0

[[uavs]]
law = "tlvfg"
position_m = [60.0, 0.0]
heading_deg = 90.0
speed_m_s = 14.0
turn_rate_max_deg_s = 30.0
standoff_radius_m = 30.0

[predictor]
particles = 200
"#;

#[test]
fn predictor_validation_messages() {
    let e = errors(FREE);
    assert_eq!(
        e,
        [
            "scenarios/bad.toml: predictor.accel_noise_m_s_per_sqrt_s: missing required key (free-space particles need it unless the target is \"ncv\") (line 19)",
            "scenarios/bad.toml: predictor.speed_max_m_s: missing required key (free-space particles need it unless the target is \"ncv\") (line 19)",
        ]
    );
    let e = errors(&FREE.replace("particles = 200", "particles = 2000000\nmotion = \"road\""));
    assert_eq!(
        e,
        [
            "scenarios/bad.toml: predictor.particles: must be an integer in [1, 1000000], got 2000000 (line 20)",
            "scenarios/bad.toml: predictor.motion: \"road\" particles need a road target, the target model is \"constant-velocity\" (line 21)",
        ]
    );
    let ok = FREE.replace(
        "particles = 200",
        "particles = 200\naccel_noise_m_s_per_sqrt_s = 0.1\nspeed_max_m_s = 12.0",
    );
    let s = standoff_sim::parse_scenario(&ok, Path::new("free.toml")).unwrap();
    let r = standoff_sim::run(&s);
    let est = r
        .summary
        .metrics
        .as_ref()
        .unwrap()
        .estimation_rms_m
        .unwrap();
    assert!(est < 5.0, "free-space estimate error {est}");
    let e = errors(&ok.replace(
        "standoff_radius_m = 30.0",
        "standoff_radius_m = 30.0\nmeasurement_noise_std_m = 0.0",
    ));
    assert_eq!(
        e,
        [
            "scenarios/bad.toml: uavs[0].measurement_noise_std_m: must be > 0 with a [predictor] (the particle likelihood needs sensor noise) (line 18)"
        ]
    );
}
