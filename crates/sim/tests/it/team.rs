//! Teams (`[team]`, issue 17): bad input, the phase law against DCF and no coordination on
//! the shipped team scenarios (table `team` of docs/results.md, rewritten with
//! `STANDOFF_UPDATE_RESULTS=1`), the lossy link, a lost member, reproducibility, a
//! property test over random bunched starts, and the Kouvola road target with shared looks
//! and joint destinations (table `team-kouvola`).

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use proptest::prelude::*;
use rand::{Rng, SeedableRng};
use rand_pcg::Pcg64;
use standoff_sim::{RunResult, TeamSummary};

use crate::common::{check_block, errors, root};

fn scenario_path(name: &str) -> PathBuf {
    root().join("scenarios").join(format!("{name}.toml"))
}

/// Runs the shipped scenario `name`, with its coordination replaced by `coordination`.
fn run_as(name: &str, coordination: &str) -> RunResult {
    let path = scenario_path(name);
    let text = std::fs::read_to_string(&path).unwrap().replace(
        "coordination = \"phase\"",
        &format!("coordination = \"{coordination}\""),
    );
    let scenario = standoff_sim::parse_scenario(&text, &path).unwrap();
    standoff_sim::run(&scenario)
}

fn team(r: &RunResult) -> &TeamSummary {
    r.summary.team.as_ref().expect("a team summary")
}

/// The largest `standoff_rms_m` of the team's UAVs still flying at the end.
fn worst_standoff_rms_m(r: &RunResult) -> f64 {
    r.summary
        .uavs
        .iter()
        .filter_map(|u| u.metrics.standoff_rms_m)
        .fold(0.0, f64::max)
}

fn opt(x: Option<f64>, decimals: usize) -> String {
    x.map_or_else(|| "never".to_owned(), |v| format!("{v:.decimals$}"))
}

#[test]
fn bad_team_input_names_the_key() {
    let two = |team: &str, second: &str| {
        format!(
            "[sim]\ndt_s = 1.0\nduration_s = 10.0\n[target]\nmodel = \"stationary\"\n\
             position_m = [0.0, 0.0]\n[team]\n{team}\n\
             [[uavs]]\nlaw = \"tlvfg\"\nposition_m = [100.0, 0.0]\nheading_deg = 0.0\n\
             speed_m_s = 14.0\nturn_rate_max_deg_s = 30.0\nstandoff_radius_m = 30.0\n\
             [[uavs]]\nlaw = \"tlvfg\"\nposition_m = [{second}]\nheading_deg = 0.0\n\
             speed_m_s = 14.0\nturn_rate_max_deg_s = 30.0\nstandoff_radius_m = 30.0\n"
        )
    };
    let cases = [
        (
            two("phase_offsets_deg = [0.0, 90.0, 180.0]", "130.0, 0.0"),
            "team.phase_offsets_deg: must give one offset per UAV (2), got 3 (line 8)",
        ),
        (
            two("loss_probability = 1.5", "130.0, 0.0"),
            "team.loss_probability: must be in [0, 1], got 1.5 (line 8)",
        ),
        (
            two("min_separation_m = 40.0", "130.0, 0.0"),
            "uavs[1].position_m: starts 30.00 m from \"uav0\", closer than \
             team.min_separation_m = 40 m",
        ),
        (
            two("coordination = \"swarm\"", "130.0, 0.0"),
            "team.coordination: unknown coordination \"swarm\", expected \"phase\", \"dcf\" or \
             \"none\" (line 8)",
        ),
        (
            two("timeout_s = 1.0", "130.0, 0.0"),
            "team.timeout_s: must be longer than latency_s + the time between two messages",
        ),
        (
            two("phase_offsets_deg = [0.0, 0.0]", "130.0, 0.0"),
            "team.phase_offsets_deg[1]: offsets must increase",
        ),
        (
            two("", "130.0, 0.0").replacen(
                "standoff_radius_m = 30.0\n[[uavs]]",
                "standoff_radius_m = 30.0\ndirection = \"cw\"\n[[uavs]]",
                1,
            ),
            "uavs[1].direction: every UAV of a team must orbit in the same direction",
        ),
        (
            two("destinations = \"joint\"", "130.0, 0.0"),
            "team.destinations: \"joint\" needs [predictor] with search = \"horizon\"",
        ),
        (
            two("destinations = \"joint\"", "130.0, 0.0").replace(
                "[team]",
                "[predictor]\nsearch = \"one-cycle\"\naccel_noise_m_s_per_sqrt_s = 0.1\n\
                 speed_max_m_s = 5.0\n[team]",
            ),
            "team.destinations: \"joint\" needs [predictor] with search = \"horizon\" \
             (the members share their planned pursuits); use \"own\" or change the search \
             (line 12)",
        ),
        (
            two("destinations = \"everyone\"", "130.0, 0.0"),
            "team.destinations: unknown destinations \"everyone\", expected \"joint\" or \"own\"",
        ),
    ];
    for (text, want) in cases {
        let got = errors(&text).join("\n");
        assert!(got.contains(want), "want {want:?} in\n{got}\n{text}");
        assert!(got.starts_with("scenarios/bad.toml: "), "{got}");
    }
    // A team of one, and lost_at_s without a team.
    let one = crate::common::BASE.replace("[target]", "[team]\n[target]");
    let got = errors(&one).join("\n");
    assert!(got.contains("team: a team needs at least 2 UAVs"), "{got}");
    let lost = crate::common::BASE.replace(
        "standoff_radius_m = 30.0",
        "standoff_radius_m = 30.0\nlost_at_s = 5.0",
    );
    let got = errors(&lost).join("\n");
    assert!(
        got.contains("uavs[0].lost_at_s: applies only with [team]"),
        "{got}"
    );
}

#[test]
fn the_phase_law_holds_the_bars_and_the_team_table_is_measured() {
    let mut table = String::from(
        "| scenario | coordination | phase lock (s) | phase error RMS (deg) | worst UAV \
         standoff RMS (m) | min separation (m) | team fov | multi-view |\n\
         | --- | --- | ---: | ---: | ---: | ---: | ---: | ---: |\n",
    );
    let mut failures = Vec::new();
    for n in 2..=4 {
        for cond in ["rest", "target5", "wind5"] {
            let name = format!("team{n}-{cond}-phase");
            let mut locks = Vec::new();
            for coordination in ["phase", "dcf", "none"] {
                let r = run_as(&name, coordination);
                let t = team(&r);
                let worst = worst_standoff_rms_m(&r);
                let _ = writeln!(
                    table,
                    "| team{n}-{cond} | {coordination} | {} | {} | {worst:.3} | {} | {:.3} | {:.3} |",
                    opt(t.phase_lock_time_s, 0),
                    opt(t.phase_error_rms_deg, 3),
                    opt(t.min_separation_m, 2),
                    t.team_fov_fraction,
                    t.multi_view_fraction,
                );
                locks.push(t.phase_lock_time_s);
                if coordination == "phase" {
                    let lock = t.phase_lock_time_s.unwrap_or(f64::INFINITY);
                    let rms = t.phase_error_rms_deg.unwrap_or(f64::INFINITY);
                    let sep = t.min_separation_m.unwrap_or(0.0);
                    if lock > 40.0 || rms > 0.2 || sep < 10.0 || worst > STANDOFF_RMS_BAR_M {
                        failures.push(format!(
                            "{name}: lock {lock} s, rms {rms} deg, separation {sep} m, \
                             standoff {worst} m"
                        ));
                    }
                }
            }
            // phase locks, and faster than dcf.
            let (phase, dcf) = (locks[0].unwrap_or(f64::INFINITY), locks[1]);
            if dcf.is_some_and(|d| d <= phase) {
                failures.push(format!("{name}: dcf locked at {dcf:?}, phase at {phase}"));
            }
        }
    }
    assert!(failures.is_empty(), "{failures:#?}\n{table}");
    check_block("team", &table);
}

/// The worst UAV's `standoff_rms_m` the phase law is held to in the 2-4 UAV scenarios (m),
/// the bar. The scenarios fly T+LVFG with the chord-midpoint aim: with the paper's
/// tangent aim some members of the calm-air teams settle into the sampled two-cycle 1.37 m
/// out (1.07-1.08 m RMS, docs/results.md, `team`).
const STANDOFF_RMS_BAR_M: f64 = 1.0;

#[test]
fn a_lossy_link_still_locks_and_a_lost_member_is_noticed_and_the_rest_respace() {
    let lossy = standoff_sim::run(
        &standoff_sim::load_scenario(&scenario_path("team5-lossy-phase")).unwrap(),
    );
    let t = team(&lossy);
    assert!(t.phase_lock_time_s.is_some_and(|l| l <= 60.0), "{t:?}");
    assert!(t.phase_error_rms_deg.is_some_and(|e| e <= 2.0), "{t:?}");
    let share = t.messages_lost as f64 / t.messages_sent as f64;
    assert!((share - 0.3).abs() < 0.02, "lost share {share}");
    let lost = standoff_sim::run(
        &standoff_sim::load_scenario(&scenario_path("team4-loses-one-phase")).unwrap(),
    );
    let t = team(&lost);
    let loss = &t.losses[0];
    assert_eq!((loss.uav.as_str(), loss.lost_at_s), ("uav1", 300.0));
    let noticed = loss.noticed_at_s.expect("the loss is noticed");
    assert!((300.0..=311.0).contains(&noticed), "{loss:?}");
    let respaced = loss.respaced_at_s.expect("the rest re-space");
    assert!(respaced <= 360.0, "{loss:?}");
    // Afterwards every gap of the three is within 5 deg of 120 deg.
    let last = lost.trajectory.last().unwrap();
    let mut phases: Vec<f64> = last
        .uavs
        .iter()
        .filter_map(|u| {
            u.team
                .filter(|s| s.alive)
                .map(|s| s.phase_deg.rem_euclid(360.0))
        })
        .collect();
    assert_eq!(phases.len(), 3);
    phases.sort_by(f64::total_cmp);
    for k in 0..3 {
        let next = if k < 2 {
            phases[k + 1]
        } else {
            phases[0] + 360.0
        };
        assert!((next - phases[k] - 120.0).abs() <= 5.0, "{phases:?}");
    }
    let mut table = String::from(
        "| scenario | phase lock (s) | phase error RMS (deg) | messages sent / lost / late | \
         loss noticed (s) | re-spaced (s) |\n| --- | ---: | ---: | ---: | ---: | ---: |\n",
    );
    for (name, r) in [
        ("team5-lossy-phase", &lossy),
        ("team4-loses-one-phase", &lost),
    ] {
        let t = team(r);
        let l = t.losses.first();
        let _ = writeln!(
            table,
            "| {name} | {} | {} | {} / {} / {} | {} | {} |",
            opt(t.phase_lock_time_s, 0),
            opt(t.phase_error_rms_deg, 3),
            t.messages_sent,
            t.messages_lost,
            t.messages_late,
            opt(l.and_then(|l| l.noticed_at_s), 0),
            opt(l.and_then(|l| l.respaced_at_s), 0),
        );
    }
    check_block("team-link", &table);
}

/// A random bunched team: 2-5 UAVs in an echelon 11-15 m apart 120-200 m out in any
/// direction, headings within 20 deg of the first's, any law, coordination and neighbours,
/// wind and target up to 5 m/s from any direction, a lossy link; 240 s.
fn random_team(seed: u64) -> String {
    let mut rng = Pcg64::seed_from_u64(seed);
    let n = rng.random_range(2..=5);
    let laws = ["lvfg", "tvfg", "tlvfg", "tlvfg-plus", "npfg", "l1"];
    let law = laws[rng.random_range(0..laws.len())];
    let coord = ["phase", "dcf", "none"][rng.random_range(0..3)];
    let neighbours = ["ring", "all"][rng.random_range(0..2)];
    let bearing = rng.random_range(0.0..std::f64::consts::TAU);
    let out = rng.random_range(120.0..200.0);
    let spacing = rng.random_range(11.0..15.0);
    let side = glam::DVec2::from_angle(bearing + rng.random_range(1.0..2.1));
    let heading = (bearing + std::f64::consts::PI).to_degrees() + rng.random_range(-20.0..20.0);
    let (wind, wind_to) = (rng.random_range(0.0..5.0), rng.random_range(-180.0..180.0));
    let (speed, speed_to) = (rng.random_range(0.0..5.0), rng.random_range(-180.0..180.0));
    let loss = rng.random_range(0.0..0.3);
    let latency = rng.random_range(0.0..1.5);
    let mut text = format!(
        "[sim]\ndt_s = 1.0\nduration_s = 240.0\nseed = {}\n\
         [wind]\nspeed_m_s = {wind}\ntoward_deg = {wind_to}\n\
         [target]\nmodel = \"constant-velocity\"\nposition_m = [0.0, 0.0]\nspeed_m_s = {speed}\n\
         heading_deg = {speed_to}\n\
         [team]\ncoordination = \"{coord}\"\nneighbours = \"{neighbours}\"\n\
         min_separation_m = 10.0\nloss_probability = {loss}\nlatency_s = {latency}\n",
        seed >> 1
    );
    for i in 0..n {
        let p = glam::DVec2::from_angle(bearing) * out + side * spacing * i as f64;
        let h = heading + rng.random_range(-5.0..5.0);
        let _ = write!(
            text,
            "[[uavs]]\nlaw = \"{law}\"\nposition_m = [{}, {}]\nheading_deg = {h}\n\
             speed_m_s = 14.0\nspeed_min_m_s = 10.0\nspeed_max_m_s = 20.0\n\
             turn_rate_max_deg_s = 30.0\nstandoff_radius_m = 60.0\nfov_radius_m = 80.0\n",
            p.x, p.y
        );
    }
    text
}

proptest! {
    #![proptest_config(crate::common::proptest_config(48, 0x7ea4_0017))]

    /// Every random bunched team runs finite, within its speed band, reproducibly; with
    /// coordination its members keep at least the separation the docs promise.
    #[test]
    fn random_bunched_teams_are_finite_separated_and_reproducible(seed in any::<u64>()) {
        let text = random_team(seed);
        let scenario = standoff_sim::parse_scenario(&text, Path::new("random-team.toml"))
            .unwrap_or_else(|e| panic!("{e}\n{text}"));
        let r = standoff_sim::run(&scenario);
        let json = standoff_sim::summary_json(&r);
        let csv = standoff_sim::trajectory_csv(&r);
        for field in csv.lines().skip(1).flat_map(|l| l.split(',')) {
            prop_assert!(field.parse::<f64>().is_ok_and(f64::is_finite) || field.is_empty()
                || field.chars().all(|c| c.is_ascii_lowercase() || c == '-'), "{field}\n{text}");
        }
        let t = team(&r);
        if t.coordination != "none" {
            let sep = t.min_separation_m.unwrap_or(f64::INFINITY);
            prop_assert!(sep >= SEPARATION_KEPT_M, "separation {sep} m\n{text}");
        }
        for s in r.trajectory.iter() {
            for u in s.uavs {
                prop_assert!((10.0 - 1e-9..=20.0 + 1e-9).contains(&u.speed_m_s), "{text}");
            }
        }
        let again = standoff_sim::run(&scenario);
        prop_assert_eq!(json, standoff_sim::summary_json(&again));
        prop_assert_eq!(csv, standoff_sim::trajectory_csv(&again));
    }
}

/// The separation the give-way rule keeps from random bunched starts (m), as measured: it
/// is a rule of thumb over a 3 s look-ahead, not a guarantee (docs/scenario-format.md).
const SEPARATION_KEPT_M: f64 = 8.0;

/// The share of samples with the target in at least one UAV's view.
fn any_view_fraction(r: &RunResult) -> f64 {
    let seen = r
        .trajectory
        .iter()
        .filter(|s| s.uavs.iter().any(|u| u.in_fov))
        .count();
    seen as f64 / r.trajectory.len().max(1) as f64
}

#[test]
fn on_the_kouvola_road_target_joint_destinations_see_more_than_three_alone_and_one() {
    let path = scenario_path("team3-kouvola-pd07-wind5");
    let text = std::fs::read_to_string(&path).unwrap();
    assert!(
        text.contains("destinations = \"joint\""),
        "the shipped team plans jointly"
    );
    let own = text.replace("destinations = \"joint\"", "destinations = \"own\"");
    let team_table = &text[text.find("[team]").unwrap()..text.find("[[uavs]]").unwrap()];
    let alone = text.replace(team_table, "");
    let second = alone.match_indices("[[uavs]]").nth(1).unwrap().0;
    let one = alone[..second].to_owned();
    let variants = [
        ("team, shared looks, joint destinations", &text),
        ("team, shared looks, own destinations", &own),
        ("three alone", &alone),
        ("one UAV", &one),
    ];
    let seeds = 1..=20u64;
    let mut means = Vec::new();
    let mut table = String::from(
        "| UAVs | mean fov (target in at least one view) | worst seed | mean estimation RMS (m) |\n\
         | --- | ---: | ---: | ---: |\n",
    );
    for (name, variant) in variants {
        let (mut sum, mut worst, mut est) = (0.0, f64::INFINITY, 0.0);
        for seed in seeds.clone() {
            let t = variant.replace("seed = 14", &format!("seed = {seed}"));
            let scenario = standoff_sim::parse_scenario(&t, &path).unwrap();
            let r = standoff_sim::run(&scenario);
            let fov = any_view_fraction(&r);
            sum += fov;
            worst = worst.min(fov);
            est += r.summary.uavs[0]
                .metrics
                .estimation_rms_m
                .unwrap_or(f64::NAN);
        }
        let n = seeds.clone().count() as f64;
        means.push(sum / n);
        let _ = writeln!(
            table,
            "| {name} | {:.3} | {worst:.3} | {:.1} |",
            sum / n,
            est / n
        );
    }
    // The bar (issue 17): joint destinations see more than three alone and than one UAV.
    assert!(means[0] > means[2] && means[0] > means[3], "{table}");
    check_block("team-kouvola", &table);
}

/// Joint destinations use only what the link delivered: with every copy lost no member
/// hears of another's plan (nor look), and the run is the one with own destinations, byte
/// for byte; with the link working they differ.
#[test]
fn joint_destinations_use_only_the_plans_that_reached_a_member() {
    let path = scenario_path("team3-kouvola-pd07-wind5");
    let text = std::fs::read_to_string(&path).unwrap();
    let run = |t: &str| {
        let r = standoff_sim::run(&standoff_sim::parse_scenario(t, &path).unwrap());
        (
            standoff_sim::summary_json(&r),
            standoff_sim::trajectory_csv(&r),
        )
    };
    let own = |t: &str| t.replace("destinations = \"joint\"", "destinations = \"own\"");
    let deaf = text.replace("latency_s = 1.0", "latency_s = 1.0\nloss_probability = 1.0");
    assert!(run(&deaf) == run(&own(&deaf)), "with no copy delivered");
    assert!(run(&text) != run(&own(&text)), "with the link");
}
