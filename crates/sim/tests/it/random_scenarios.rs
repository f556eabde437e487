//! Property test over random valid scenarios: any law, wind up to twice the airspeed, every
//! target model, particles and obstacles. Every output number is finite, no UAV exceeds its
//! turn-rate or speed limits, and the same scenario gives the same bytes twice.
//!
//! Fixed seed (reproducible CI); `PROPTEST_RNG_SEED=<u64> PROPTEST_CASES=<n>` explores more.

use std::fmt::Write as _;
use std::path::Path;

use proptest::prelude::*;
use rand::{Rng, SeedableRng};
use rand_pcg::Pcg64;
use standoff_geometry::wrap_angle;

/// The file name scenarios are validated under: `maps/` resolves to the shipped maps.
fn path() -> std::path::PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../scenarios/random.toml")
}

/// What the simulator under test accepts (laws and sections land crate by crate).
struct Features {
    laws: Vec<&'static str>,
    obstacles: bool,
}

const MINIMAL: &str = "[sim]\ndt_s = 1.0\nduration_s = 5.0\n[[uavs]]\nlaw = \"LAW\"\n\
    position_m = [100.0, 0.0]\nheading_deg = 0.0\nspeed_m_s = 14.0\nturn_rate_max_deg_s = 30.0\n\
    standoff_radius_m = 30.0\n[target]\nmodel = \"stationary\"\nposition_m = [0.0, 0.0]\n";

fn features() -> Features {
    let ok = |text: &str| standoff_sim::parse_scenario(text, &path()).is_ok();
    let laws = ["lvfg", "tvfg", "tlvfg", "tlvfg-plus", "npfg", "l1"]
        .into_iter()
        .filter(|l| ok(&MINIMAL.replace("LAW", l)))
        .collect();
    let obstacle = "[[obstacles]]\nshape = \"circle\"\ncenter_m = [50.0, 50.0]\nradius_m = 5.0\n";
    Features {
        laws,
        obstacles: ok(&format!("{}{obstacle}", MINIMAL.replace("LAW", "tlvfg"))),
    }
}

fn pt(rng: &mut Pcg64, half: f64) -> String {
    format!(
        "[{:.3}, {:.3}]",
        rng.random_range(-half..half),
        rng.random_range(-half..half)
    )
}

/// A random scenario that should validate, from `seed`.
fn scenario_text(seed: u64, f: &Features) -> String {
    let mut rng = Pcg64::seed_from_u64(seed);
    let dt_s = [0.2, 0.5, 1.0][rng.random_range(0..3)];
    let mut s = String::new();
    let _ = writeln!(
        s,
        "name = \"random-{seed}\"\n[sim]\ndt_s = {dt_s}\nduration_s = {}\nseed = {}\n\
         record_every_steps = 1",
        rng.random_range(10..=120),
        rng.random::<u32>()
    );
    let mut speed_max = 0.0f64;
    let n_uavs = rng.random_range(1..=3);
    let mut uavs = String::new();
    for i in 0..n_uavs {
        let law = f.laws[rng.random_range(0..f.laws.len())];
        let speed: f64 = rng.random_range(8.0..25.0);
        let _ = writeln!(
            uavs,
            "[[uavs]]\nname = \"u{i}\"\nlaw = \"{law}\"\nposition_m = {}\nheading_deg = {:.2}\n\
             speed_m_s = {speed:.3}\nturn_rate_max_deg_s = {:.2}\nstandoff_radius_m = {:.2}\n\
             direction = \"{}\"\nfov_radius_m = {:.1}\ndetection_probability = {:.3}\n\
             measurement_noise_std_m = {:.2}",
            pt(&mut rng, 600.0),
            rng.random_range(-180.0..180.0),
            rng.random_range(5.0..60.0),
            rng.random_range(10.0..150.0),
            ["cw", "ccw"][rng.random_range(0..2)],
            rng.random_range(20.0..200.0),
            rng.random_range(0.3..=1.0),
            rng.random_range(0.5..5.0),
        );
        if rng.random_bool(0.4) {
            let (lo, hi) = (speed * 0.7, speed * 1.3);
            let _ = writeln!(uavs, "speed_min_m_s = {lo:.3}\nspeed_max_m_s = {hi:.3}");
            speed_max = speed_max.max(hi);
        } else {
            speed_max = speed_max.max(speed);
        }
        if rng.random_bool(0.3) {
            let _ = writeln!(
                uavs,
                "min_turn_radius_m = {:.2}",
                rng.random_range(5.0..60.0)
            );
        }
    }
    // Wind up to twice the (largest) airspeed.
    let _ = writeln!(
        s,
        "[wind]\nspeed_m_s = {:.3}\ntoward_deg = {:.2}",
        rng.random_range(0.0..=2.0) * speed_max,
        rng.random_range(-180.0..180.0)
    );
    let model = rng.random_range(0..6);
    let road = model == 5;
    match model {
        0 => {
            let _ = writeln!(
                s,
                "[target]\nmodel = \"stationary\"\nposition_m = {}",
                pt(&mut rng, 200.0)
            );
        }
        1 => {
            let _ = writeln!(
                s,
                "[target]\nmodel = \"constant-velocity\"\nposition_m = {}\nspeed_m_s = {:.2}\nheading_deg = {:.1}",
                pt(&mut rng, 200.0),
                rng.random_range(0.0..20.0),
                rng.random_range(-180.0..180.0)
            );
        }
        2 => {
            let _ = writeln!(
                s,
                "[target]\nmodel = \"ncv\"\nposition_m = {}\nspeed_m_s = {:.2}\nheading_deg = {:.1}\n\
                 speed_max_m_s = 15.0\naccel_noise_m_s_per_sqrt_s = {:.2}",
                pt(&mut rng, 200.0),
                rng.random_range(0.0..10.0),
                rng.random_range(-180.0..180.0),
                rng.random_range(0.0..2.0)
            );
        }
        3 | 4 => {
            let n = rng.random_range(2..=5);
            let points: Vec<String> = (0..n).map(|_| pt(&mut rng, 300.0)).collect();
            let _ = write!(s, "[target]\npoints_m = [{}]\n", points.join(", "));
            if model == 3 {
                let speeds: Vec<String> = (1..n)
                    .map(|_| format!("{:.2}", rng.random_range(1.0..15.0)))
                    .collect();
                let _ = writeln!(
                    s,
                    "model = \"speed-waypoints\"\nspeeds_m_s = [{}]",
                    speeds.join(", ")
                );
            } else {
                let mut t = 0.0;
                let times: Vec<String> = (0..n)
                    .map(|_| {
                        let now = t;
                        t += rng.random_range(5.0..60.0);
                        format!("{now:.2}")
                    })
                    .collect();
                let _ = writeln!(
                    s,
                    "model = \"timed-waypoints\"\ntimes_s = [{}]",
                    times.join(", ")
                );
            }
        }
        _ => {
            let _ = writeln!(
                s,
                "[target]\nmodel = \"road\"\nmap = \"maps/crossroads.toml\"\nposition_m = {}\n\
                 speed_min_m_s = 2.0\nspeed_max_m_s = {:.2}\nspeed_noise_std_m_s = 0.5\n\
                 u_turn_probability = {:.2}",
                pt(&mut rng, 150.0),
                rng.random_range(3.0..12.0),
                rng.random_range(0.0..0.5)
            );
        }
    }
    if rng.random_bool(0.35) {
        let _ = writeln!(
            s,
            "[predictor]\nparticles = {}\ncandidates = {}\ninitial_position_std_m = {:.1}",
            rng.random_range(10..=150),
            rng.random_range(5..=40),
            rng.random_range(1.0..30.0)
        );
        if !road && model != 2 {
            let _ = writeln!(
                s,
                "motion = \"free-space\"\naccel_noise_m_s_per_sqrt_s = 0.5\nspeed_max_m_s = 20.0"
            );
        }
    }
    s.push_str(&uavs);
    if f.obstacles && rng.random_bool(0.4) {
        for _ in 0..rng.random_range(1..=3) {
            let _ = writeln!(
                s,
                "[[obstacles]]\nshape = \"circle\"\ncenter_m = {}\nradius_m = {:.2}\nappears_at_s = {:.1}",
                pt(&mut rng, 400.0),
                rng.random_range(5.0..40.0),
                rng.random_range(0.0..60.0)
            );
        }
        if rng.random_bool(0.5) {
            let (x, y) = (
                rng.random_range(-300.0..300.0),
                rng.random_range(-300.0..300.0),
            );
            let _ = writeln!(
                s,
                "[[obstacles]]\nshape = \"polygon\"\nvertices_m = [[{x:.1}, {y:.1}], [{:.1}, {y:.1}], [{:.1}, {:.1}]]",
                x + 40.0,
                x + 20.0,
                y + 30.0
            );
        }
    }
    s
}

/// Every float of the summary is finite (TOML keeps NaN and infinity, JSON would hide them).
fn assert_finite(value: &toml::Value, at: &str) {
    match value {
        toml::Value::Float(x) => assert!(x.is_finite(), "{at} = {x}"),
        toml::Value::Array(items) => {
            for (i, v) in items.iter().enumerate() {
                assert_finite(v, &format!("{at}[{i}]"));
            }
        }
        toml::Value::Table(t) => {
            for (k, v) in t {
                assert_finite(v, &format!("{at}.{k}"));
            }
        }
        _ => {}
    }
}

fn check(seed: u64, f: &Features) {
    let text = scenario_text(seed, f);
    let scenario = match standoff_sim::parse_scenario(&text, &path()) {
        Ok(s) => s,
        Err(e) => panic!("generated scenario is invalid:\n{e}\n{text}"),
    };
    let result = standoff_sim::run(&scenario);
    let summary = toml::Value::try_from(&result.summary).expect("the summary serialises");
    assert_finite(&summary, "summary");
    let csv = standoff_sim::trajectory_csv(&result);
    for (n, line) in csv.lines().enumerate().skip(1) {
        for field in line.split(',') {
            if let Ok(x) = field.parse::<f64>() {
                assert!(x.is_finite(), "trajectory line {n}: {field}\n{text}");
            }
        }
    }
    for p in result.plot.uav_paths.iter().flat_map(|u| &u.points) {
        assert!(p.is_finite(), "plot point {p}\n{text}");
    }
    let dt_s = scenario.sim().dt_s;
    assert_eq!(result.trajectory.len() as u64, scenario.sim().steps + 1);
    for (i, uav) in scenario.uavs().iter().enumerate() {
        let lim = &uav.limits;
        for pair in result
            .trajectory
            .iter()
            .zip(result.trajectory.iter().skip(1))
        {
            let (a, b) = (&pair.0.uavs[i], &pair.1.uavs[i]);
            assert!(
                b.speed_m_s >= lim.speed_min_m_s - 1e-9 && b.speed_m_s <= lim.speed_max_m_s + 1e-9,
                "uav {i} speed {} outside [{}, {}] at t = {}\n{text}",
                b.speed_m_s,
                lim.speed_min_m_s,
                lim.speed_max_m_s,
                pair.1.t_s
            );
            let turn = wrap_angle(b.heading_rad - a.heading_rad).abs();
            let max = lim.turn_rate_limit_rad_s(b.speed_m_s) * dt_s;
            assert!(
                turn <= max * (1.0 + 1e-9) + 1e-12,
                "uav {i} turned {turn} rad in one step, limit {max} at t = {}\n{text}",
                pair.1.t_s
            );
        }
    }
    let again = standoff_sim::run(&scenario);
    assert_eq!(
        standoff_sim::summary_json(&result),
        standoff_sim::summary_json(&again)
    );
    assert!(
        csv == standoff_sim::trajectory_csv(&again),
        "trajectory differs on a rerun\n{text}"
    );
}

#[test]
fn the_probe_finds_the_core_laws() {
    let f = features();
    for law in ["lvfg", "tvfg", "tlvfg", "npfg", "l1"] {
        assert!(
            f.laws.contains(&law),
            "{law} refused by the minimal scenario"
        );
    }
}

proptest! {
    #![proptest_config(crate::common::proptest_config(96, 0x0005_eed5_ca1e))]

    #[test]
    fn random_valid_scenarios_are_finite_within_limits_and_reproducible(seed in any::<u64>()) {
        check(seed, &features());
    }
}
