//! The no-fly-zone promise, tested where users meet it: whole simulated runs over random
//! obstacle fields (1-8 circles and a convex polygon), random starts one safety margin
//! outside the inflated zones with any heading, targets at rest (also next to a zone, so that
//! the standoff circle crosses it), at constant velocity and on roads, wind from 0 to 0.7 x
//! the minimum airspeed from every direction, every law, both planners, several planning
//! cycles and sample periods.
//!
//! Within the stated conditions (`docs/obstacles.md`: wind at most half the minimum
//! airspeed, zones known from the start, start one margin outside the inflated zones) every
//! run keeps `min_obstacle_clearance_m >= 0` and raises no `obstacle_unavoidable` flag;
//! beyond them (wind above half the minimum airspeed) a run either keeps the clearance or
//! is flagged. The runs are seeded (`case_seed`), so a failure names the case to re-run;
//! the counts are in `docs/testing.md`.

use std::fmt::Write as _;
use std::fs;
use std::path::{Path, PathBuf};

use rand::{Rng, SeedableRng};
use rand_pcg::Pcg64;

/// Cases per law (each planner and condition drawn per case).
const CASES_PER_LAW: u64 = 1000;

/// The file name scenarios are validated under: `maps/` resolves to the shipped maps.
fn path() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../scenarios/obstacle-safety.toml")
}

/// A random case: the scenario text, and whether it lies within the stated conditions.
struct Case {
    text: String,
    within: bool,
}

/// Bounding circle of a random obstacle: centre and radius (m).
type Disc = ([f64; 2], f64);

fn dist(a: [f64; 2], b: [f64; 2]) -> f64 {
    (a[0] - b[0]).hypot(a[1] - b[1])
}

/// A random case for `law` from `seed`.
fn case(law: &str, seed: u64) -> Case {
    let mut rng = Pcg64::seed_from_u64(seed);
    let dt_s = [0.5, 1.0, 1.0, 1.0][rng.random_range(0..4)];
    let cycle_steps = [1u32, 1, 2, 5][rng.random_range(0..4)];
    let turn_deg: f64 = rng.random_range(20.0..60.0);
    let plus = law == "tlvfg-plus";
    let (speed, v_min, v_max) = if plus {
        (14.0, 10.0, 20.0)
    } else {
        let v = rng.random_range(10.0..20.0);
        (v, v, v)
    };
    let wind_ratio: f64 = rng.random_range(0.0..0.7);
    let wind = wind_ratio * v_min;
    let within = wind_ratio <= 0.5;
    let margin = standoff_obstacles::safety_margin_m(v_max, turn_deg.to_radians(), dt_s)
        + standoff_obstacles::wind_margin_m(wind, turn_deg.to_radians());
    // The field: non-overlapping discs, the last one a convex polygon.
    let n = rng.random_range(1..=8) + 1;
    let mut discs: Vec<Disc> = Vec::new();
    let mut tries = 0;
    while discs.len() < n && tries < 500 {
        tries += 1;
        let c = [
            rng.random_range(-350.0..350.0),
            rng.random_range(-350.0..350.0),
        ];
        let r = rng.random_range(10.0..60.0);
        if discs.iter().all(|&(o, ro)| dist(c, o) > r + ro + 1.0) {
            discs.push((c, r));
        }
    }
    let mut s = String::new();
    let planner = ["exact", "paper"][rng.random_range(0..2)];
    let _ = writeln!(
        s,
        "name = \"safety-{seed}\"\n[sim]\ndt_s = {dt_s}\nduration_s = {}\nplanning_cycle_s = {}\n\
         seed = {seed}\nrecord_every_steps = 10\n[avoidance]\nplanner = \"{planner}\"\n\
         [wind]\nspeed_m_s = {wind:.4}\ntoward_deg = {:.3}",
        rng.random_range(150..=300),
        f64::from(cycle_steps) * dt_s,
        rng.random_range(-180.0..180.0),
    );
    let last = discs.len() - 1;
    // A fifth of the time one zone appears during the flight: beyond the stated conditions
    // (it may appear too close), so the run must keep the clearance or say it could not.
    let appearing = rng
        .random_bool(0.2)
        .then(|| rng.random_range(0..discs.len()));
    let within = within && appearing.is_none();
    for (i, &(c, r)) in discs.iter().enumerate() {
        if appearing == Some(i) {
            let _ = writeln!(
                s,
                "[[obstacles]]\nappears_at_s = {:.1}",
                rng.random_range(1.0..120.0)
            );
        } else {
            let _ = writeln!(s, "[[obstacles]]");
        }
        if i == last {
            // A convex polygon inside the disc: vertices on its circle at sorted angles.
            let k = rng.random_range(3..=6);
            let mut angles: Vec<f64> = (0..k).map(|_| rng.random_range(0.0..360.0)).collect();
            angles.sort_by(f64::total_cmp);
            angles.dedup_by(|a, b| (*a - *b).abs() < 20.0);
            if angles.len() < 3 {
                angles = vec![0.0, 120.0, 240.0];
            }
            let vertices: Vec<String> = angles
                .iter()
                .map(|a: &f64| {
                    let (sn, cs) = a.to_radians().sin_cos();
                    format!("[{:.4}, {:.4}]", c[0] + r * cs, c[1] + r * sn)
                })
                .collect();
            let _ = writeln!(
                s,
                "shape = \"polygon\"\nvertices_m = [{}]",
                vertices.join(", ")
            );
        } else {
            let _ = writeln!(
                s,
                "shape = \"circle\"\ncenter_m = [{:.4}, {:.4}]\nradius_m = {r:.4}",
                c[0], c[1]
            );
        }
    }
    let radius: f64 = rng.random_range(20.0..80.0);
    // The start: one margin outside every inflated disc (the stated condition; the guard's
    // derivation covers 1 m more, so this also probes the edge of what is derived).
    let start = loop {
        let p = [
            rng.random_range(-500.0..500.0),
            rng.random_range(-500.0..500.0),
        ];
        if discs.iter().all(|&(c, r)| dist(p, c) >= r + 2.0 * margin) {
            break p;
        }
    };
    // The target: outside the real obstacles; a third of the time next to one, so that the
    // standoff circle crosses it.
    let target = loop {
        let p = if rng.random_bool(0.35) {
            let (c, r) = discs[rng.random_range(0..discs.len())];
            let a: f64 = rng.random_range(0.0..std::f64::consts::TAU);
            let d = r + rng.random_range(1.0..radius + 10.0);
            [c[0] + d * a.cos(), c[1] + d * a.sin()]
        } else {
            [
                rng.random_range(-350.0..350.0),
                rng.random_range(-350.0..350.0),
            ]
        };
        if discs.iter().all(|&(c, r)| dist(p, c) > r + 1.0) {
            break p;
        }
    };
    match rng.random_range(0..3) {
        0 => {
            let _ = writeln!(
                s,
                "[target]\nmodel = \"stationary\"\nposition_m = [{:.4}, {:.4}]",
                target[0], target[1]
            );
        }
        1 => {
            let _ = writeln!(
                s,
                "[target]\nmodel = \"constant-velocity\"\nposition_m = [{:.4}, {:.4}]\n\
                 speed_m_s = {:.3}\nheading_deg = {:.2}",
                target[0],
                target[1],
                rng.random_range(0.5..5.0),
                rng.random_range(-180.0..180.0)
            );
        }
        _ => {
            let _ = writeln!(
                s,
                "[target]\nmodel = \"road\"\nmap = \"maps/crossroads.toml\"\n\
                 position_m = [0.0, 0.0]\nspeed_min_m_s = 2.0\nspeed_max_m_s = 8.0\n\
                 speed_noise_std_m_s = 0.5\nu_turn_probability = 0.1"
            );
        }
    }
    let _ = writeln!(
        s,
        "[[uavs]]\nlaw = \"{law}\"\nposition_m = [{:.4}, {:.4}]\nheading_deg = {:.3}\n\
         speed_m_s = {speed}\nturn_rate_max_deg_s = {turn_deg:.4}\nstandoff_radius_m = {radius:.3}\n\
         direction = \"{}\"\nfov_radius_m = {:.1}",
        start[0],
        start[1],
        rng.random_range(-180.0..180.0),
        ["cw", "ccw"][rng.random_range(0..2)],
        radius * 1.7,
    );
    if plus {
        let _ = writeln!(s, "speed_min_m_s = {v_min}\nspeed_max_m_s = {v_max}");
    }
    Case { text: s, within }
}

/// Runs `CASES_PER_LAW` cases of `law`; returns (runs within the conditions, beyond them,
/// flagged beyond them).
fn sweep(law: &str, law_index: u64) -> (u64, u64, u64) {
    let (mut within, mut beyond, mut flagged) = (0, 0, 0);
    for i in 0..CASES_PER_LAW {
        let case_seed = 0x5afe_0000 + law_index * 100_000 + i;
        let c = case(law, case_seed);
        let scenario = standoff_sim::parse_scenario(&c.text, &path())
            .unwrap_or_else(|e| panic!("case {case_seed} does not validate: {e}\n{}", c.text));
        let result = standoff_sim::run(&scenario);
        let s = &result.summary;
        let clearance = s.uavs[0].metrics.min_obstacle_clearance_m;
        let flag = s.flags.contains(&standoff_sim::Flag::ObstacleUnavoidable);
        let kept = clearance.is_none_or(|c| c >= 0.0);
        if c.within {
            within += 1;
            assert!(
                kept && !flag,
                "case {case_seed} ({law}) within the conditions: clearance {clearance:?} m, \
                 flagged {flag}, warnings {:?}\n{}",
                s.warnings,
                c.text
            );
        } else {
            beyond += 1;
            flagged += u64::from(flag);
            assert!(
                kept || flag,
                "case {case_seed} ({law}) entered an obstacle ({clearance:?} m) without the flag\n{}",
                c.text
            );
        }
    }
    eprintln!("{law}: {within} runs within the conditions, {beyond} beyond ({flagged} flagged)");
    (within, beyond, flagged)
}

#[test]
fn lvfg_never_enters_a_no_fly_zone() {
    let (within, beyond, _) = sweep("lvfg", 0);
    assert_eq!(within + beyond, CASES_PER_LAW);
    assert!(within > CASES_PER_LAW / 2);
}

#[test]
fn tvfg_never_enters_a_no_fly_zone() {
    let (within, beyond, _) = sweep("tvfg", 1);
    assert!(within > CASES_PER_LAW / 2 && beyond > 0);
}

#[test]
fn tlvfg_never_enters_a_no_fly_zone() {
    let (within, beyond, _) = sweep("tlvfg", 2);
    assert!(within > CASES_PER_LAW / 2 && beyond > 0);
}

#[test]
fn tlvfg_plus_never_enters_a_no_fly_zone() {
    let (within, beyond, _) = sweep("tlvfg-plus", 3);
    assert!(within > CASES_PER_LAW / 2 && beyond > 0);
}

/// The obstacle scenarios shipped in `scenarios/`.
const SHIPPED: [&str; 5] = [
    "fig15a",
    "fig15b",
    "obstacle-appears",
    "obstacle-on-orbit",
    "obstacle-polygon",
];

/// Every shipped obstacle scenario flown in wind of 0-5 m/s toward 8 directions keeps every
/// flown segment out of the obstacles and raises no flag, except where a zone appears too
/// close to be avoided, which must be flagged as such; the worst clearance per scenario is
/// the `obstacle-wind` table of docs/results.md (rewritten with STANDOFF_UPDATE_RESULTS=1).
#[test]
fn shipped_obstacle_scenarios_hold_in_wind_from_every_direction() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let mut table = String::from(
        "| scenario | law | runs | worst min_obstacle_clearance_m | at wind | calm | flagged runs |\n\
         | --- | --- | ---: | ---: | --- | ---: | --- |\n",
    );
    for name in SHIPPED {
        let file = root.join("scenarios").join(format!("{name}.toml"));
        let text = fs::read_to_string(&file).unwrap();
        assert!(!text.contains("[wind]"), "{name} has its own wind");
        let (mut worst, mut at, mut calm, mut runs) = (f64::INFINITY, String::new(), 0.0, 0);
        let (mut law, mut flagged) = (String::new(), Vec::new());
        for speed in 0..=5 {
            for toward in (0..8).map(|i| i * 45) {
                if speed == 0 && toward > 0 {
                    continue;
                }
                let wind = format!("{speed} m/s toward {toward} deg");
                let windy =
                    format!("{text}\n[wind]\nspeed_m_s = {speed}.0\ntoward_deg = {toward}.0\n");
                let scenario = standoff_sim::parse_scenario(&windy, &file).unwrap();
                let result = standoff_sim::run(&scenario);
                runs += 1;
                let s = &result.summary;
                let flag = s.flags.contains(&standoff_sim::Flag::ObstacleUnavoidable);
                for u in &s.uavs {
                    law.clone_from(&u.law);
                    let c = u.metrics.min_obstacle_clearance_m.unwrap();
                    if flag {
                        // Only a zone appearing too close to the UAV may do this.
                        assert!(
                            s.warnings.iter().any(|w| w.contains("appeared too close")),
                            "{name} in {wind}: {:?}",
                            s.warnings
                        );
                        flagged.push(format!("{wind}: {c:.3} m"));
                    } else {
                        assert!(c >= 0.0, "{name} in {wind}: {c} m without the flag");
                    }
                    if speed == 0 {
                        calm = c;
                    }
                    if c < worst {
                        worst = c;
                        at.clone_from(&wind);
                    }
                }
            }
        }
        let flagged = if flagged.is_empty() {
            "none".to_owned()
        } else {
            flagged.join("; ")
        };
        let _ = writeln!(
            table,
            "| {name} | {law} | {runs} | {worst:.3} | {at} | {calm:.3} | {flagged} |"
        );
    }
    let path = root.join("docs/results.md");
    let mut doc = fs::read_to_string(&path).unwrap();
    let (begin, end) = (
        "<!-- measured:obstacle-wind -->\n",
        "<!-- /measured:obstacle-wind -->",
    );
    let (b, e) = (
        doc.find(begin).unwrap() + begin.len(),
        doc.find(end).unwrap(),
    );
    if doc[b..e] != table {
        assert!(
            std::env::var_os("STANDOFF_UPDATE_RESULTS").is_some(),
            "docs/results.md block obstacle-wind differs from the measured values:\n{table}"
        );
        doc.replace_range(b..e, &table);
        fs::write(&path, doc).unwrap();
    }
}
