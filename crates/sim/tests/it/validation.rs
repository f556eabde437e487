//! Every kind of bad input gives its expected message: file, key path, what is wrong, line.

use std::path::Path;

use standoff_sim::Keyed;

use crate::common::{BASE, errors};

/// `BASE` with `from` replaced by `to` (which must occur).
fn edit(from: &str, to: &str) -> String {
    assert!(BASE.contains(from), "{from:?} not in BASE");
    BASE.replacen(from, to, 1)
}

#[test]
fn base_is_valid() {
    let s = standoff_sim::parse_scenario(BASE, Path::new("base.toml")).unwrap();
    assert_eq!(s.name, "base");
    assert!(s.warnings.is_empty());
    assert_eq!(s.sim().steps, 100);
}

#[test]
fn unknown_key() {
    let e = errors(&edit(
        "speed_m_s = 14.0",
        "speed_m_s = 14.0\nwingspan_m = 3.0",
    ));
    assert_eq!(e.len(), 1);
    assert!(
        e[0].starts_with("scenarios/bad.toml: uavs[0].wingspan_m: unknown field `wingspan_m`, expected one of `name`,"),
        "{e:?}"
    );
    assert!(e[0].ends_with("(line 12)"), "{e:?}");
}

#[test]
fn unknown_section() {
    let e = errors(&edit("[sim]", "[simulation]"));
    assert!(
        e[0].starts_with("scenarios/bad.toml: simulation: unknown field `simulation`"),
        "{e:?}"
    );
}

#[test]
fn wrong_type() {
    let e = errors(&edit("speed_m_s = 14.0", "speed_m_s = \"fast\""));
    assert_eq!(
        e,
        [
            "scenarios/bad.toml: uavs[0].speed_m_s: invalid type: string \"fast\", expected f64 (line 11)"
        ]
    );
}

#[test]
fn wrong_array_length() {
    let e = errors(&edit("position_m = [100.0, 100.0]", "position_m = [100.0]"));
    assert_eq!(
        e,
        [
            "scenarios/bad.toml: uavs[0].position_m: invalid length 1, expected an array of length 2 (line 9)"
        ]
    );
}

#[test]
fn negative_speed() {
    let e = errors(&edit("speed_m_s = 14.0", "speed_m_s = -3"));
    assert_eq!(
        e,
        ["scenarios/bad.toml: uavs[0].speed_m_s: must be > 0, got -3 (line 11)"]
    );
}

#[test]
fn nan_and_infinity() {
    let e = errors(&edit("dt_s = 1.0", "dt_s = nan"));
    assert_eq!(
        e,
        ["scenarios/bad.toml: sim.dt_s: must be a finite number, got NaN (line 4)"]
    );
    let e = errors(&edit("position_m = [0.0, 0.0]", "position_m = [0.0, -inf]"));
    assert_eq!(
        e,
        ["scenarios/bad.toml: target.position_m[1]: must be a finite number, got -inf (line 17)"]
    );
}

#[test]
fn missing_sections_and_keys() {
    let e = errors(&edit(
        "[target]\nmodel = \"stationary\"\nposition_m = [0.0, 0.0]\n",
        "",
    ));
    assert_eq!(
        e,
        ["scenarios/bad.toml: target: missing required section [target]"]
    );
    let e = errors(&edit("dt_s = 1.0\n", ""));
    assert_eq!(
        e,
        ["scenarios/bad.toml: sim.dt_s: missing required key (line 3)"]
    );
}

#[test]
fn every_problem_is_reported_in_line_order() {
    let text = edit("speed_m_s = 14.0", "speed_m_s = -3")
        .replace("duration_s = 100.0", "duration_s = 0.0")
        .replace("standoff_radius_m = 30.0", "standoff_radius_m = nan");
    let e = errors(&text);
    assert_eq!(
        e,
        [
            "scenarios/bad.toml: sim.duration_s: must be > 0, got 0 (line 5)",
            "scenarios/bad.toml: uavs[0].speed_m_s: must be > 0, got -3 (line 11)",
            "scenarios/bad.toml: uavs[0].standoff_radius_m: must be a finite number, got NaN (line 13)",
        ]
    );
}

#[test]
fn malformed_toml() {
    let e = errors(&edit("dt_s = 1.0", "dt_s = = 1.0"));
    assert!(!e.is_empty());
    assert!(
        e.iter()
            .all(|l| l.starts_with("scenarios/bad.toml: ") && l.ends_with("(line 4)")),
        "{e:?}"
    );
    let e = errors(&edit("[sim]", "[sim"));
    assert!(e[0].contains("(line 3)"), "{e:?}");
}

#[test]
fn empty_waypoints() {
    let e = errors(&edit(
        "model = \"stationary\"\nposition_m = [0.0, 0.0]",
        "model = \"speed-waypoints\"\npoints_m = []\nspeeds_m_s = []",
    ));
    assert_eq!(
        e,
        ["scenarios/bad.toml: target.points_m: must list at least 2 waypoints, got 0 (line 17)"]
    );
}

#[test]
fn waypoint_lists_must_match() {
    let e = errors(&edit(
        "model = \"stationary\"\nposition_m = [0.0, 0.0]",
        "model = \"speed-waypoints\"\npoints_m = [[0.0, 0.0], [10.0, 0.0], [10.0, 10.0]]\nspeeds_m_s = [3.0]",
    ));
    assert_eq!(
        e,
        [
            "scenarios/bad.toml: target.speeds_m_s: must give one speed per leg: 3 points make 2 legs, got 1 speeds (line 18)"
        ]
    );
    let e = errors(&edit(
        "model = \"stationary\"\nposition_m = [0.0, 0.0]",
        "model = \"timed-waypoints\"\npoints_m = [[0.0, 0.0], [10.0, 0.0]]\ntimes_s = [0.0, 0.0]",
    ));
    assert_eq!(
        e,
        ["scenarios/bad.toml: target.times_s[1]: times must increase, got 0 after 0 (line 18)"]
    );
}

#[test]
fn key_of_another_target_model() {
    let e = errors(&edit(
        "position_m = [0.0, 0.0]",
        "position_m = [0.0, 0.0]\nspeed_m_s = 3.0",
    ));
    assert_eq!(
        e,
        [
            "scenarios/bad.toml: target.speed_m_s: is not a key of target model \"stationary\" (its keys: position_m) (line 18)"
        ]
    );
}

#[test]
fn unknown_names() {
    let e = errors(&edit("law = \"tlvfg\"", "law = \"pid\""));
    assert_eq!(
        e,
        [
            "scenarios/bad.toml: uavs[0].law: unknown law \"pid\", expected one of \"lvfg\", \"tvfg\", \"tlvfg\", \"tlvfg-plus\", \"npfg\", \"l1\" (line 8)"
        ]
    );
    let e = errors(&edit("model = \"stationary\"", "model = \"teleport\""));
    assert!(
        e[0].starts_with("scenarios/bad.toml: target.model: unknown target model \"teleport\""),
        "{e:?}"
    );
}

#[test]
fn missing_map_file() {
    let e = errors(&edit(
        "model = \"stationary\"\nposition_m = [0.0, 0.0]",
        "model = \"road\"\nmap = \"maps/nowhere.toml\"\nposition_m = [0.0, 0.0]\nspeed_min_m_s = 5.0\nspeed_max_m_s = 10.0",
    ));
    assert_eq!(e.len(), 1, "{e:?}");
    assert!(
        e[0].starts_with(
            "scenarios/bad.toml: target.map: cannot read map \"maps/nowhere.toml\" (scenarios/maps/nowhere.toml): "
        ),
        "{e:?}"
    );
    assert!(e[0].ends_with("(line 17)"), "{e:?}");
}

#[test]
fn heading_given_twice_or_not_at_all() {
    let e = errors(&edit(
        "heading_deg = 0.0",
        "heading_deg = 0.0\nrelative_heading_deg = 0.0",
    ));
    assert_eq!(
        e,
        [
            "scenarios/bad.toml: uavs[0].relative_heading_deg: give heading_deg or relative_heading_deg, not both (line 11)"
        ]
    );
    let e = errors(&edit("heading_deg = 0.0\n", ""));
    assert_eq!(
        e,
        [
            "scenarios/bad.toml: uavs[0].heading_deg: missing required key (or give relative_heading_deg) (line 7)"
        ]
    );
}

#[test]
fn speed_limits_must_hold_the_speed() {
    let e = errors(&edit(
        "speed_m_s = 14.0",
        "speed_m_s = 14.0\nspeed_min_m_s = 16.0",
    ));
    assert_eq!(
        e,
        ["scenarios/bad.toml: uavs[0].speed_min_m_s: must be <= speed_m_s = 14, got 16 (line 12)"]
    );
}

#[test]
fn probabilities_and_names() {
    let e = errors(&edit(
        "speed_m_s = 14.0",
        "speed_m_s = 14.0\ndetection_probability = 1.5",
    ));
    assert_eq!(
        e,
        ["scenarios/bad.toml: uavs[0].detection_probability: must be in [0, 1], got 1.5 (line 12)"]
    );
    let two = format!(
        "{BASE}\n[[uavs]]\nname = \"uav0\"\nlaw = \"lvfg\"\nposition_m = [1.0, 1.0]\nheading_deg = 0.0\nspeed_m_s = 14.0\nturn_rate_max_deg_s = 30.0\nstandoff_radius_m = 30.0\n"
    );
    let e = errors(&two);
    assert_eq!(
        e,
        [
            "scenarios/bad.toml: uavs[1].name: UAV names must be unique, \"uav0\" is used twice (line 20)"
        ]
    );
    let start = BASE.find("[[uavs]]").unwrap();
    let end = BASE.find("[target]").unwrap();
    let no_uavs = format!("uavs = []\n{}{}", &BASE[..start], &BASE[end..]);
    assert_eq!(
        errors(&no_uavs),
        ["scenarios/bad.toml: uavs: must list at least one UAV (line 1)"]
    );
}

#[test]
fn absurd_sizes_are_refused_with_the_limit() {
    let e = errors(&edit("duration_s = 100.0", "duration_s = 1e12"));
    assert_eq!(
        e,
        [
            "scenarios/bad.toml: sim.duration_s: 1000000000000 s at dt_s = 1 s is 1000000000000 steps, more than the limit of 10000000 (line 5)"
        ]
    );
    let e = errors(&edit("duration_s = 100.0", "duration_s = 5e6"));
    assert!(
        e[0].starts_with("scenarios/bad.toml: sim.duration_s: the trajectory would keep 5000001 UAV samples, more than the limit of 2000000"),
        "{e:?}"
    );
    let e = errors(&edit(
        "duration_s = 100.0",
        "duration_s = 100.0\nplanning_cycle_s = 1.5",
    ));
    assert_eq!(
        e,
        [
            "scenarios/bad.toml: sim.planning_cycle_s: must be a whole multiple of sim.dt_s = 1 s, got 1.5 s (line 6)"
        ]
    );
}

#[test]
fn unreadable_files_are_read_errors() {
    let e = standoff_sim::load_scenario(Path::new("does/not/exist.toml")).unwrap_err();
    assert!(e.is_bad_input());
    assert!(
        e.to_string()
            .starts_with("does/not/exist.toml: cannot read the scenario file: "),
        "{e}"
    );
    let dir = std::env::temp_dir().join(format!("standoff-sim-it-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let bin = dir.join("binary.toml");
    std::fs::write(&bin, [0xff, 0xfe, 0x00, 0x41]).unwrap();
    let e = standoff_sim::load_scenario(&bin).unwrap_err();
    assert!(e.is_bad_input());
    assert!(e.to_string().contains("not UTF-8"), "{e}");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn doubtful_input_warns_and_flags() {
    let text = edit("standoff_radius_m = 30.0", "standoff_radius_m = 20.0").replace(
        "[target]",
        "[wind]\nspeed_m_s = 14.0\ntoward_deg = -45.0\n\n[target]",
    );
    let s = standoff_sim::parse_scenario(&text, Path::new("w.toml")).unwrap();
    assert_eq!(s.warnings.len(), 2, "{:?}", s.warnings);
    assert!(
        s.warnings[0].starts_with(
            "uavs[0].standoff_radius_m: 20 m is below the minimum turn radius 26.74 m"
        )
    );
    assert!(s.warnings[1].starts_with(
        "wind.speed_m_s: 14 m/s is at or above the airspeed 14 m/s of uavs[0] (its law never changes speed)"
    ));
    let names: Vec<&str> = s.flags().iter().map(|f| f.name()).collect();
    assert_eq!(
        names,
        [
            "standoff_radius_below_turn_radius",
            "wind_at_or_above_airspeed"
        ]
    );
}

/// The wind flag compares with the speed the law can fly: the start speed for the
/// paper's constant-speed laws, the top of the band for tlvfg-plus.
#[test]
fn wind_flag_uses_the_speed_the_law_can_fly() {
    let banded = |law: &str| {
        BASE.replace("law = \"tlvfg\"", &format!("law = \"{law}\""))
            .replace(
                "speed_m_s = 14.0",
                "speed_m_s = 14.0\nspeed_min_m_s = 10.0\nspeed_max_m_s = 20.0",
            )
            .replace(
                "[target]",
                "[wind]\nspeed_m_s = 15.0\ntoward_deg = 0.0\n\n[target]",
            )
    };
    let flags = |text: String| {
        let s = standoff_sim::parse_scenario(&text, Path::new("w.toml")).unwrap();
        s.flags().iter().map(|f| f.name()).collect::<Vec<_>>()
    };
    assert_eq!(flags(banded("tlvfg")), ["wind_at_or_above_airspeed"]);
    assert_eq!(flags(banded("lvfg")), ["wind_at_or_above_airspeed"]);
    assert!(flags(banded("tlvfg-plus")).is_empty());
}

#[test]
fn obstacle_messages() {
    let with = |obstacle: &str| format!("{BASE}\n[[obstacles]]\n{obstacle}\n");
    let e = errors(&with("shape = \"hexagon\""));
    assert_eq!(
        e,
        [
            "scenarios/bad.toml: obstacles[0].shape: unknown obstacle shape \"hexagon\", expected one of \"circle\", \"polygon\", \"rectangle\", \"capsule\" (line 20)"
        ]
    );
    let e = errors(&with(
        "shape = \"circle\"\ncenter_m = [50.0, 0.0]\nradius_m = -1.0",
    ));
    assert_eq!(
        e,
        ["scenarios/bad.toml: obstacles[0].radius_m: must be > 0, got -1 (line 22)"]
    );
    let e = errors(&with(
        "shape = \"polygon\"\nvertices_m = [[0.0, 0.0], [1.0, 1.0], [2.0, 2.0]]",
    ));
    assert_eq!(e.len(), 1, "{e:?}");
    assert!(e[0].starts_with("scenarios/bad.toml: obstacles[0]: convex polygon needs at least 3 points not all on one line"), "{e:?}");
    let e = errors(&with(
        "shape = \"circle\"\ncenter_m = [50.0, 0.0]\nradius_m = 5.0\nvertices_m = []",
    ));
    assert_eq!(
        e,
        [
            "scenarios/bad.toml: obstacles[0].vertices_m: is not a key of obstacle shape \"circle\" (its keys: center_m, radius_m, appears_at_s) (line 23)"
        ]
    );
    let e = errors(&format!("{BASE}\n[avoidance]\nplanner = \"exact\"\n"));
    assert_eq!(
        e,
        ["scenarios/bad.toml: avoidance: applies only with [[obstacles]] (line 19)"]
    );
    // Starting inside an obstacle is a warning, not an error.
    let s = standoff_sim::parse_scenario(
        &with("shape = \"circle\"\ncenter_m = [100.0, 100.0]\nradius_m = 10.0"),
        Path::new("inside.toml"),
    )
    .unwrap();
    assert_eq!(
        s.warnings,
        [
            "uavs[0].position_m: the UAV starts inside an obstacle: it leaves it by the shortest way first"
        ]
    );
}

#[test]
fn infeasible_orbit_choice_is_checked_and_for_tlvfg_plus_only() {
    let plus = edit("law = \"tlvfg\"", "law = \"tlvfg-plus\"");
    let with = |v: &str| {
        plus.replacen(
            "standoff_radius_m = 30.0",
            &format!("standoff_radius_m = 30.0\ninfeasible_orbit = \"{v}\""),
            1,
        )
    };
    for choice in ["receding-horizon", "turn-limited", "adapt-radius"] {
        let s = standoff_sim::parse_scenario(&with(choice), Path::new("ok.toml")).unwrap();
        assert_eq!(s.uavs()[0].infeasible_orbit.key(), choice);
    }
    let e = errors(&with("spiral"));
    assert_eq!(e.len(), 1);
    assert!(
        e[0].starts_with("scenarios/bad.toml: uavs[0].infeasible_orbit: unknown choice \"spiral\", expected \"receding-horizon\""),
        "{e:?}"
    );
    let e = errors(&edit(
        "standoff_radius_m = 30.0",
        "standoff_radius_m = 30.0\ninfeasible_orbit = \"turn-limited\"",
    ));
    assert!(
        e[0].starts_with("scenarios/bad.toml: uavs[0].infeasible_orbit: \"turn-limited\" is for law \"tlvfg-plus\" only"),
        "{e:?}"
    );
}

#[test]
fn tangent_aim_is_checked_and_for_tvfg_and_tlvfg_only() {
    // The base file flies tlvfg.
    let with = |text: &str, v: &str| {
        text.replacen(
            "standoff_radius_m = 30.0",
            &format!("standoff_radius_m = 30.0\ntangent_aim = \"{v}\""),
            1,
        )
    };
    let tvfg = edit("law = \"tlvfg\"", "law = \"tvfg\"");
    for base in [BASE.to_string(), tvfg] {
        for aim in ["tangent-point", "chord-midpoint"] {
            let s = standoff_sim::parse_scenario(&with(&base, aim), Path::new("ok.toml")).unwrap();
            assert_eq!(s.uavs()[0].tangent_aim.key(), aim);
        }
    }
    let e = errors(&with(BASE, "midpoint"));
    assert_eq!(e.len(), 1, "{e:?}");
    assert!(
        e[0].starts_with("scenarios/bad.toml: uavs[0].tangent_aim: unknown tangent aim \"midpoint\", expected \"tangent-point\" or \"chord-midpoint\""),
        "{e:?}"
    );
    let e = errors(&with(
        &edit("law = \"tlvfg\"", "law = \"lvfg\""),
        "chord-midpoint",
    ));
    assert!(
        e[0].starts_with("scenarios/bad.toml: uavs[0].tangent_aim: \"chord-midpoint\" is for laws \"tvfg\" and \"tlvfg\" only"),
        "{e:?}"
    );
}
