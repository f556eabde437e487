//! The road target kept in the conditions users fly in: a road scenario flown by tlvfg-plus
//! (10-20 m/s) over 20 seeds in calm air, in wind from a direction drawn per seed and with
//! missed detections, with the paper's one-cycle choice beside the horizon search; and random
//! starts near a road target, every law, wind from every direction.
//!
//! The checks take the scenario (and so its map) as a parameter: [`condition_stats`] and
//! [`random_start_cases`] run on any road scenario with a `[predictor]`. The Kouvola
//! numbers are the `road-search` table of docs/results.md (rewritten with
//! STANDOFF_UPDATE_RESULTS=1).

use std::fmt::Write as _;
use std::fs;
use std::path::{Path, PathBuf};

use glam::DVec2;
use rand::{Rng, SeedableRng};
use rand_pcg::Pcg64;
use standoff_targets::RoadNetwork;

/// Seeds per condition.
const SEEDS: u64 = 20;

/// A condition: wind speed (toward a direction drawn per seed) and detection probability.
#[derive(Clone, Copy)]
struct Condition {
    wind_m_s: f64,
    detection_probability: f64,
}

const CONDITIONS: [Condition; 5] = [
    Condition {
        wind_m_s: 0.0,
        detection_probability: 1.0,
    },
    Condition {
        wind_m_s: 5.0,
        detection_probability: 1.0,
    },
    Condition {
        wind_m_s: 8.0,
        detection_probability: 1.0,
    },
    Condition {
        wind_m_s: 0.0,
        detection_probability: 0.7,
    },
    Condition {
        wind_m_s: 5.0,
        detection_probability: 0.7,
    },
];

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

/// The UAV table of a tlvfg-plus UAV (10-20 m/s, 30 deg/s, R = 30 m, 50 m view).
fn plus_uav(pos: [f64; 2], heading_deg: f64, law: &str, pd: f64) -> String {
    let band = if law == "tlvfg-plus" {
        "speed_min_m_s = 10.0\nspeed_max_m_s = 20.0\n"
    } else {
        ""
    };
    format!(
        "[[uavs]]\nname = \"uav\"\nlaw = \"{law}\"\nposition_m = [{}, {}]\nheading_deg = {heading_deg}\n\
         speed_m_s = 14.0\n{band}turn_rate_max_deg_s = 30.0\nstandoff_radius_m = 30.0\n\
         direction = \"ccw\"\nfov_radius_m = 50.0\ndetection_probability = {pd}\n\
         measurement_noise_std_m = 2.0\n",
        pos[0], pos[1]
    )
}

/// `text` (a road scenario) up to its first UAV, with `seed`, `search` and a wind of
/// `wind_m_s` toward `toward_deg`.
fn head(text: &str, seed: u64, search: &str, wind_m_s: f64, toward_deg: f64) -> String {
    let uav = text.find("[[uavs]]").expect("a UAV");
    let mut s = text[..uav].to_owned();
    let set = |s: &mut String, table: &str, key: &str, value: &str| {
        let line = s
            .find(&format!("\n{key} = "))
            .filter(|&i| s[..i].rfind(table).is_some());
        match line {
            Some(i) => {
                let end = s[i + 1..].find('\n').map_or(s.len(), |e| i + 1 + e);
                s.replace_range(i + 1..end, &format!("{key} = {value}"));
            }
            None => {
                let t = s.find(table).expect("the table") + table.len();
                s.insert_str(t, &format!("\n{key} = {value}"));
            }
        }
    };
    set(&mut s, "[sim]", "seed", &seed.to_string());
    set(&mut s, "[predictor]", "search", &format!("\"{search}\""));
    let _ = write!(
        s,
        "\n[wind]\nspeed_m_s = {wind_m_s}\ntoward_deg = {toward_deg}\n\n"
    );
    s
}

/// One run's numbers.
struct RunNumbers {
    fov: f64,
    est_rms_m: f64,
    reacquisition_max_s: Option<f64>,
    reacquisition_median_s: Option<f64>,
    lost_at_end: bool,
}

fn run(text: &str, file: &Path) -> standoff_sim::RunResult {
    let scenario = standoff_sim::parse_scenario(text, file).unwrap();
    standoff_sim::run(&scenario)
}

/// The fig14-like scenario `file` in condition `c` with `search`, seed by seed.
fn condition_runs(file: &Path, c: Condition, search: &str) -> Vec<RunNumbers> {
    let text = fs::read_to_string(file).unwrap();
    let uav = &text[text.find("[[uavs]]").unwrap()..];
    let num = |key: &str| -> [f64; 2] {
        let i = uav.find(&format!("{key} = [")).unwrap() + key.len() + 4;
        let j = uav[i..].find(']').unwrap();
        let v: Vec<f64> = uav[i..i + j]
            .split(',')
            .map(|x| x.trim().parse().unwrap())
            .collect();
        [v[0], v[1]]
    };
    let start = num("position_m");
    let heading: f64 = {
        let i = uav.find("heading_deg = ").unwrap() + 14;
        uav[i..].lines().next().unwrap().trim().parse().unwrap()
    };
    (0..SEEDS)
        .map(|seed| {
            let toward = Pcg64::seed_from_u64(seed ^ 0x16).random_range(0.0..360.0);
            let mut s = head(&text, seed, search, c.wind_m_s, toward);
            s.push_str(&plus_uav(
                start,
                heading,
                "tlvfg-plus",
                c.detection_probability,
            ));
            let r = run(&s, file);
            let m = &r.summary.uavs[0].metrics;
            RunNumbers {
                fov: m.fov_fraction.unwrap(),
                est_rms_m: m.estimation_rms_m.unwrap(),
                reacquisition_max_s: m.reacquisition_time_max_s,
                reacquisition_median_s: m.reacquisition_time_median_s,
                lost_at_end: m.lost_at_end,
            }
        })
        .collect()
}

/// Per condition: mean and worst fov, seeds below 0.7, mean and worst estimation RMS,
/// median (over seeds) of the median reacquisition time, the worst reacquisition, runs
/// lost at the end.
struct ConditionStats {
    mean_fov: f64,
    worst_fov: f64,
    below_07: usize,
    mean_est_m: f64,
    worst_est_m: f64,
    reacq_median_s: Option<f64>,
    reacq_worst_s: Option<f64>,
    lost_at_end: usize,
}

fn condition_stats(file: &Path, c: Condition, search: &str) -> ConditionStats {
    let runs = condition_runs(file, c, search);
    let n = runs.len() as f64;
    let mut medians: Vec<f64> = runs
        .iter()
        .filter_map(|r| r.reacquisition_median_s)
        .collect();
    medians.sort_by(f64::total_cmp);
    ConditionStats {
        mean_fov: runs.iter().map(|r| r.fov).sum::<f64>() / n,
        worst_fov: runs.iter().map(|r| r.fov).fold(1.0, f64::min),
        below_07: runs.iter().filter(|r| r.fov < 0.7).count(),
        mean_est_m: runs.iter().map(|r| r.est_rms_m).sum::<f64>() / n,
        worst_est_m: runs.iter().map(|r| r.est_rms_m).fold(0.0, f64::max),
        reacq_median_s: medians.get(medians.len() / 2).copied(),
        reacq_worst_s: runs
            .iter()
            .filter_map(|r| r.reacquisition_max_s)
            .reduce(f64::max),
        lost_at_end: runs.iter().filter(|r| r.lost_at_end).count(),
    }
}

fn opt(x: Option<f64>) -> String {
    x.map_or_else(|| "-".to_owned(), |v| format!("{v:.0}"))
}

/// Issue 16's conditions on fig14-kouvola: the horizon search keeps the target in view at
/// least 90 % of the time on average in every condition, no seed below 70 %, and the mean
/// estimation RMS within 10 m; the table beside the paper's one-cycle choice is the
/// `road-search` block of docs/results.md.
#[test]
fn kouvola_search_keeps_the_target_in_wind_and_with_misses() {
    let file = root().join("scenarios/fig14-kouvola.toml");
    let mut table = String::from(
        "| condition | search | mean `fov_fraction` | worst seed | seeds below 0.7 | mean `estimation_rms_m` | worst `estimation_rms_m` | median reacquisition (s) | worst reacquisition (s) | lost at end |\n\
         | --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |\n",
    );
    let mut failures = Vec::new();
    for c in CONDITIONS {
        let (w, pd) = (c.wind_m_s, c.detection_probability);
        let name = match (w > 0.0, pd < 1.0) {
            (false, false) => "calm, P_d 1".to_owned(),
            (true, false) => format!("wind {w} m/s"),
            (false, true) => format!("P_d {pd}, calm"),
            (true, true) => format!("P_d {pd}, wind {w} m/s"),
        };
        for search in ["one-cycle", "horizon"] {
            let s = condition_stats(&file, c, search);
            let _ = writeln!(
                table,
                "| {name} | {search} | {:.3} | {:.3} | {} | {:.1} | {:.1} | {} | {} | {} |",
                s.mean_fov,
                s.worst_fov,
                s.below_07,
                s.mean_est_m,
                s.worst_est_m,
                opt(s.reacq_median_s),
                opt(s.reacq_worst_s),
                s.lost_at_end
            );
            if search == "horizon" && (s.mean_fov < 0.9 || s.below_07 > 0 || s.mean_est_m > 10.0) {
                failures.push(format!(
                    "{name}: mean fov {:.3}, {} seeds below 0.7, mean estimation rms {:.1} m",
                    s.mean_fov, s.below_07, s.mean_est_m
                ));
            }
        }
    }
    assert!(failures.is_empty(), "{failures:#?}\n{table}");
    crate::common::check_block("road-search", &table);
}

/// A random case on the road scenario `file`: the target starts anywhere on the map, the UAV
/// within 300 m of it with any heading, any law, wind 0-8 m/s toward any direction, P_d
/// 0.7-1, the horizon search; the scenario text and the law.
fn random_case(text: &str, bounds: (DVec2, DVec2), seed: u64) -> (String, &'static str) {
    let mut rng = Pcg64::seed_from_u64(seed);
    let (lo, hi) = bounds;
    let target = DVec2::new(rng.random_range(lo.x..hi.x), rng.random_range(lo.y..hi.y));
    let offset = DVec2::from_angle(rng.random_range(0.0..std::f64::consts::TAU))
        * 300.0
        * rng.random::<f64>().sqrt();
    let laws = <standoff_sim::LawKind as standoff_sim::Keyed>::ALL;
    let law = standoff_sim::Keyed::key(laws[rng.random_range(0..laws.len())]);
    let wind = rng.random_range(0.0..8.0);
    let toward = rng.random_range(0.0..360.0);
    let pd = rng.random_range(0.7..=1.0);
    let heading = rng.random_range(-180.0..180.0);
    let mut s = head(text, seed, "horizon", wind, toward);
    s = s.replacen(
        "position_m = [0.0, 0.0]",
        &format!("position_m = [{}, {}]", target.x, target.y),
        1,
    );
    // 180 s: the bound on finding the target is 120 s.
    s = s.replacen("duration_s = 300.0", "duration_s = 180.0", 1);
    let u = target + offset;
    s.push_str(&plus_uav([u.x, u.y], heading, law, pd));
    (s, law)
}

/// What [`random_start_cases`] found: cases with the target in view within 120 s, the
/// cases that were not (seed, law), and every sample with the estimate off the road
/// (seed, time, distance).
struct RandomStarts {
    cases: u64,
    found: u64,
    missed: Vec<(u64, &'static str)>,
    off_road: Vec<(u64, f64, f64)>,
}

/// `cases` random starts (seeds from `first_seed`) on the road scenario `file` whose target
/// drives on the GeoJSON map `map` (see [`random_case`]).
fn random_start_cases(file: &Path, map: &Path, first_seed: u64, cases: u64) -> RandomStarts {
    let text = fs::read_to_string(file).unwrap();
    let net = RoadNetwork::from_geojson_str(&fs::read_to_string(map).unwrap(), None).unwrap();
    let (lo, hi) = net.segments().fold(
        (DVec2::splat(f64::INFINITY), DVec2::splat(f64::NEG_INFINITY)),
        |(lo, hi), (a, b)| (lo.min(a).min(b), hi.max(a).max(b)),
    );
    // Inside the map, away from its edge.
    let bounds = (lo + (hi - lo) * 0.2, hi - (hi - lo) * 0.2);
    let mut out = RandomStarts {
        cases,
        found: 0,
        missed: Vec::new(),
        off_road: Vec::new(),
    };
    for seed in first_seed..first_seed + cases {
        let (s, law) = random_case(&text, bounds, seed);
        let r = run(&s, file);
        let mut first_seen = None;
        for (k, u) in r.trajectory.uav(0).enumerate() {
            let t_s = k as f64 * r.summary.dt_s;
            if first_seen.is_none() && u.in_fov {
                first_seen = Some(t_s);
            }
            let est = u.track.as_ref().unwrap().estimate_pos;
            let on = net.point(&net.closest(est));
            if (on - est).length() > 1e-6 {
                out.off_road.push((seed, t_s, (on - est).length()));
            }
        }
        if first_seen.is_some_and(|t| t <= 120.0) {
            out.found += 1;
        } else {
            out.missed.push((seed, law));
        }
    }
    out
}

/// From random starts within 300 m of a road target on the shipped Kouvola map (any law,
/// wind 0-8 m/s from every direction, P_d 0.7-1), the horizon search has the target in view
/// within 120 s in at least 95 % of the cases, and the estimate is on the road network at
/// every sample of every case.
#[test]
fn random_starts_find_the_road_target_and_the_estimate_stays_on_the_road() {
    let r = random_start_cases(
        &root().join("scenarios/fig14-kouvola.toml"),
        &root().join("scenarios/maps/osm-roads-kouvola.geojson"),
        1600,
        200,
    );
    let RandomStarts {
        cases,
        found,
        missed,
        off_road,
    } = r;
    eprintln!("found within 120 s in {found} of {cases} cases; missed (seed, law): {missed:?}");
    assert!(off_road.is_empty(), "estimates off the road: {off_road:?}");
    assert!(
        found * 100 >= 95 * cases,
        "found within 120 s in {found} of {cases} cases; missed (seed, law): {missed:?}"
    );
}
