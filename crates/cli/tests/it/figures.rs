//! `standoff figures`: writes every file, the same bytes whatever the thread count, and the
//! fig06/fig07 CSVs hold the numbers the library computes (recomputed here, not copied).

use std::collections::HashMap;
use std::fs;
use std::path::Path;

use serde_json::Value;
use standoff_guidance::{asb_bound_tlvfg, asb_lvfg};

use crate::helpers::{all_figures, arg, code, scenario_files, standoff_env, stderr, stdout};

/// Every figure the command writes: the computed ones always, the trajectory figures for
/// every figure that has scenario files (fig05 and fig11-fig13 must have them).
fn ids() -> Vec<&'static str> {
    let files = scenario_files();
    let has = |id: &str| {
        files.iter().any(|p| {
            p.file_stem()
                .and_then(|s| s.to_str())
                .is_some_and(|s| s.starts_with(id))
        })
    };
    for id in ["fig05", "fig11", "fig12", "fig13"] {
        assert!(has(id), "scenarios/{id}*.toml missing");
    }
    let mut ids = vec![
        "baselines",
        "fig02",
        "fig03",
        "fig05",
        "fig06",
        "fig07",
        "fig08",
        "fig11",
        "fig12",
        "fig13",
    ];
    ids.extend(["fig14", "fig15"].into_iter().filter(|id| has(id)));
    if has("team4-wind5") {
        ids.extend(["team", "team-gaps"]);
    }
    ids
}

/// Rows of a CSV as maps column -> cell.
fn read_csv(path: &Path) -> Vec<HashMap<String, String>> {
    let text = fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let mut lines = text.lines();
    let header: Vec<String> = lines
        .next()
        .unwrap()
        .split(',')
        .map(str::to_owned)
        .collect();
    lines
        .map(|l| {
            header
                .iter()
                .cloned()
                .zip(l.split(',').map(str::to_owned))
                .collect()
        })
        .collect()
}

/// Cell as f64 (empty -> NaN).
fn num(row: &HashMap<String, String>, key: &str) -> f64 {
    row[key].parse().unwrap_or(f64::NAN)
}

/// Runs a scenario text through the library and returns UAV 0's metrics.
fn library_metrics(text: &str) -> Value {
    let scenario = standoff_sim::parse_scenario(text, Path::new("test.toml")).unwrap();
    let result = standoff_sim::run(&scenario);
    let v: Value = serde_json::from_str(&standoff_sim::summary_json(&result)).unwrap();
    v["uavs"][0]["metrics"].clone()
}

/// The fig07 sweep scenario, as the figure documents it: V = 14 m/s, turn limit 30 deg/s,
/// start 150 m outside the circle heading east, 600 s, steady state from 300 s.
fn fig07_scenario(law: &str, r: f64, dt: f64) -> String {
    format!(
        "[sim]\ndt_s = {dt}\nduration_s = 600.0\nplanning_cycle_s = {dt}\nseed = 7\n\
         [[uavs]]\nlaw = \"{law}\"\nposition_m = [0.0, {y}]\nheading_deg = 0.0\nspeed_m_s = 14.0\n\
         turn_rate_max_deg_s = 30.0\nstandoff_radius_m = {r}\ndirection = \"ccw\"\nfov_radius_m = 200.0\n\
         [target]\nmodel = \"stationary\"\nposition_m = [0.0, 0.0]\n\
         [metrics]\nsteady_state_from_s = 300.0\norbit_tolerance_m = 1.0\n",
        y = -(r + 150.0)
    )
}

/// The fig06 sweep scenario: from (100, 100) m at relative heading rho, R = 30 m, arrival
/// within 1 m of LVFG's own orbit R + asb_lvfg.
fn fig06_scenario(law: &str, rho_deg: f64) -> String {
    format!(
        "[sim]\ndt_s = 1.0\nduration_s = 200.0\nplanning_cycle_s = 1.0\nseed = 6\n\
         [[uavs]]\nlaw = \"{law}\"\nposition_m = [100.0, 100.0]\nrelative_heading_deg = {rho_deg}\n\
         speed_m_s = 14.0\nturn_rate_max_deg_s = 30.0\nstandoff_radius_m = 30.0\ndirection = \"ccw\"\n\
         fov_radius_m = 100.0\n[target]\nmodel = \"stationary\"\nposition_m = [0.0, 0.0]\n\
         [metrics]\nsteady_state_from_s = 100.0\norbit_tolerance_m = {tol}\n",
        tol = asb_lvfg(30.0, 14.0, 1.0) + 1.0
    )
}

#[test]
fn figures_writes_every_file_with_the_library_numbers() {
    let (dir, out) = all_figures();
    assert_eq!(code(out), Some(0), "{}", stderr(out));
    for id in ids() {
        for ext in ["svg", "csv"] {
            let p = dir.join(format!("{id}.{ext}"));
            let text = fs::read_to_string(&p).unwrap_or_else(|e| panic!("{}: {e}", p.display()));
            if ext == "svg" {
                assert!(text.starts_with("<svg") && text.contains("</svg>"), "{id}");
                assert!(text.contains(id), "{id}: title");
                assert!(
                    text.contains("(m)") || text.contains("(rad)") || text.contains("(deg)"),
                    "{id}: axis units"
                );
            } else {
                assert!(text.lines().count() > 2, "{id}.csv has data");
            }
        }
    }
    // Every figure has its scenarios, and stderr is no terminal here: no warning, no bar.
    assert!(stderr(out).is_empty(), "stderr: {}", stderr(out));
    let report = stdout(out);
    assert!(report.contains("mean LVFG/TVFG ratio"), "{report}");

    // team: at the last sample the phase law's four gaps are within 5 deg of 90 deg, DCF's
    // are not (it never locks in wind).
    let rows = read_csv(&dir.join("team-gaps.csv"));
    let t_end = rows.iter().map(|r| num(r, "t_s")).fold(0.0, f64::max);
    for (law, locked) in [("phase", true), ("dcf", false)] {
        let last: Vec<f64> = rows
            .iter()
            .filter(|r| r["coordination"] == law && num(r, "t_s") == t_end)
            .map(|r| num(r, "gap_deg"))
            .collect();
        assert_eq!(last.len(), 4, "{law}");
        let worst = last.iter().map(|g| (g - 90.0).abs()).fold(0.0, f64::max);
        assert_eq!(worst <= 5.0, locked, "{law}: gaps {last:?}");
    }

    // fig07: every closed-form row is Prop. 3 itself; two simulated rows re-run here.
    let rows = read_csv(&dir.join("fig07.csv"));
    let mut prop3 = 0;
    for row in rows.iter().filter(|r| r["kind"] == "prop3") {
        let (r, dt, asb) = (num(row, "radius_m"), num(row, "dt_s"), num(row, "asb_m"));
        let want = if row["law"] == "lvfg" {
            asb_lvfg(r, 14.0, dt)
        } else {
            asb_bound_tlvfg(r, 14.0, dt)
        };
        assert_eq!(asb, want, "{row:?}");
        prop3 += 1;
    }
    assert!(prop3 > 100, "{prop3} closed-form rows");
    for law in ["lvfg", "tlvfg"] {
        let row = rows
            .iter()
            .find(|r| {
                r["kind"] == "simulated"
                    && r["law"] == law
                    && num(r, "dt_s") == 1.0
                    && num(r, "radius_m") == 40.0
            })
            .unwrap_or_else(|| panic!("fig07.csv lacks simulated {law} at R = 40, dt = 1"));
        let lib = library_metrics(&fig07_scenario(law, 40.0, 1.0))["asb_m"]
            .as_f64()
            .unwrap();
        assert_eq!(num(row, "asb_m"), lib, "{law}");
    }
    // The simulated LVFG markers sit on Prop. 3(ii) (the guidance crate's 0.1 % claim).
    for row in rows
        .iter()
        .filter(|r| r["kind"] == "simulated" && r["law"] == "lvfg")
    {
        let (r, dt) = (num(row, "radius_m"), num(row, "dt_s"));
        let rel = (num(row, "asb_m") - asb_lvfg(r, 14.0, dt)).abs() / asb_lvfg(r, 14.0, dt);
        assert!(rel < 0.01, "LVFG at R = {r}, dt = {dt}: rel. error {rel}");
    }

    // fig06: the efficiency rows are the simulator's `efficiency` for the same runs.
    let rows = read_csv(&dir.join("fig06.csv"));
    assert_eq!(rows.len(), 2 * 37);
    for (law, rho) in [
        ("tvfg", 0.0),
        ("lvfg", 0.0),
        ("tvfg", 90.0),
        ("lvfg", 180.0),
    ] {
        let row = rows
            .iter()
            .find(|r| r["law"] == law && num(r, "rho_deg") == rho)
            .unwrap();
        let lib = library_metrics(&fig06_scenario(law, rho))["efficiency"]
            .as_f64()
            .unwrap();
        assert_eq!(num(row, "distance_efficiency"), lib, "{law} rho {rho}");
        // Definition (b): TVFG commanded to LVFG's settled orbit, arrival within 1 m of it
        // as for LVFG; LVFG's run is the same under both definitions.
        let same_orbit = if law == "tvfg" {
            fig06_scenario(law, rho)
                .replace(
                    "standoff_radius_m = 30.0",
                    &format!("standoff_radius_m = {}", 30.0 + asb_lvfg(30.0, 14.0, 1.0)),
                )
                .replace(
                    &format!("orbit_tolerance_m = {}", asb_lvfg(30.0, 14.0, 1.0) + 1.0),
                    "orbit_tolerance_m = 1",
                )
        } else {
            fig06_scenario(law, rho)
        };
        let lib = library_metrics(&same_orbit)["efficiency"].as_f64().unwrap();
        assert_eq!(
            num(row, "distance_efficiency_same_orbit"),
            lib,
            "{law} rho {rho} (b)"
        );
    }
    assert!(
        report.contains("(a) TVFG commanded to R = 30 m") && report.contains("(b) same orbit"),
        "{report}"
    );
}

#[test]
fn figures_are_the_same_whatever_the_thread_count() {
    let a = tempfile::tempdir().unwrap();
    let b = tempfile::tempdir().unwrap();
    for id in ["fig07", "fig08"] {
        let ra = standoff_env(
            &["figures", "--only", id, "--out", &arg(a.path())],
            &[("RAYON_NUM_THREADS", "1")],
        );
        let rb = standoff_env(
            &["figures", "--only", id, "--out", &arg(b.path())],
            &[("RAYON_NUM_THREADS", "3")],
        );
        assert_eq!(code(&ra), Some(0), "{}", stderr(&ra));
        assert_eq!(code(&rb), Some(0), "{}", stderr(&rb));
        for ext in ["svg", "csv"] {
            let f = format!("{id}.{ext}");
            assert!(
                fs::read(a.path().join(&f)).unwrap() == fs::read(b.path().join(&f)).unwrap(),
                "{f} differs"
            );
        }
    }
}
