//! Monte Carlo sweeps: grid order, thread-count independence (a team with link loss too),
//! shards merged byte for byte, stats against the runs, and the messages for bad `[sweep]` tables.

use std::path::Path;

use standoff_sim::sweep::{Shard, SweepError, merge_shards, plan_sweep, run_sweep};

/// Two UAVs, a moving target with noise (seeds matter), a 3 x 2 grid and 4 seeds.
const SWEEP: &str = r#"name = "campaign"
[sim]
dt_s = 1.0
duration_s = 80.0
seed = 100

[[uavs]]
name = "a"
law = "lvfg"
position_m = [150.0, 100.0]
heading_deg = 0.0
speed_m_s = 14.0
turn_rate_max_deg_s = 30.0
standoff_radius_m = 40.0

[[uavs]]
name = "b"
law = "tlvfg"
position_m = [150.0, 100.0]
heading_deg = 0.0
speed_m_s = 14.0
turn_rate_max_deg_s = 30.0
standoff_radius_m = 40.0

[target]
model = "ncv"
position_m = [0.0, 0.0]
speed_m_s = 3.0
heading_deg = 30.0
speed_max_m_s = 6.0
accel_noise_m_s_per_sqrt_s = 0.5

[sweep]
seeds = 4
"uavs[0].speed_m_s" = [12.0, 14.0]
"wind.speed_m_s" = [0.0, 2.0, 5.0]
"#;

fn plan(text: &str) -> Result<standoff_sim::sweep::SweepPlan, SweepError> {
    plan_sweep(text, Path::new("scenarios/campaign.toml"))
}

fn in_pool<T: Send>(threads: usize, f: impl FnOnce() -> T + Send) -> T {
    rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .unwrap()
        .install(f)
}

fn error_text(text: &str) -> String {
    match plan(text) {
        Ok(_) => panic!("the sweep planned:\n{text}"),
        Err(e) => e.to_string(),
    }
}

#[test]
fn grid_is_every_combination_in_key_order_times_seeds() {
    let p = plan(SWEEP).unwrap();
    assert_eq!(p.keys(), ["uavs[0].speed_m_s", "wind.speed_m_s"]);
    assert_eq!(p.grid_points(), 6);
    assert_eq!(p.seed_count(), 4);
    let seeds: Vec<_> = (0..5).map(|i| p.seed(i)).collect();
    assert_eq!(seeds, [Some(100), Some(101), Some(102), Some(103), None]);
    assert_eq!(p.total_runs(), 24);
    let csv = run_sweep(&p, Shard::WHOLE, &|| {}).runs_csv();
    let lines: Vec<&str> = csv.lines().collect();
    assert_eq!(lines.len(), 25);
    assert!(lines[0].starts_with(
        "run,point,uavs[0].speed_m_s,wind.speed_m_s,seed,\
         a.standoff_radius_below_turn_radius,a.wind_at_or_above_airspeed,a.orbit_infeasible,\
         a.obstacle_unavoidable,\
         b.standoff_radius_below_turn_radius,b.wind_at_or_above_airspeed,b.orbit_infeasible,\
         b.obstacle_unavoidable,\
         a.asb_m,"
    ));
    assert!(lines[0].contains(",b.standoff_rms_m"));
    // First key slowest, then the seeds fastest.
    assert!(lines[1].starts_with("0,0,12.0,0.0,100,"), "{}", lines[1]);
    assert!(lines[2].starts_with("1,0,12.0,0.0,101,"), "{}", lines[2]);
    assert!(lines[5].starts_with("4,1,12.0,2.0,100,"), "{}", lines[5]);
    assert!(lines[13].starts_with("12,3,14.0,0.0,100,"), "{}", lines[13]);
    // The run's scenario really carries the point's values and the seed.
    let s = p.scenario_of_run(13).unwrap();
    assert_eq!(s.uavs()[0].start.speed_m_s, 14.0);
    assert_eq!(s.sim().seed, 101);
    assert!(p.scenario_of_run(24).is_none());
}

#[test]
fn seeds_change_the_results_and_the_swept_value_is_flown() {
    let p = plan(SWEEP).unwrap();
    let r = run_sweep(&p, Shard::WHOLE, &|| {});
    let csv = r.runs_csv();
    let rows: Vec<Vec<&str>> = csv
        .lines()
        .skip(1)
        .map(|l| l.split(',').collect())
        .collect();
    // Different seeds of one point differ (NCV target noise), so the seed reaches the run.
    assert_ne!(rows[0][5..], rows[1][5..]);
    // The same run through standoff_sim::run gives the same metrics text.
    let direct = standoff_sim::run(&p.scenario_of_run(7).unwrap());
    let rms = direct.summary.uavs[1]
        .metrics
        .standoff_rms_m
        .unwrap()
        .to_string();
    let header: Vec<&str> = csv.lines().next().unwrap().split(',').collect();
    let col = header
        .iter()
        .position(|h| *h == "b.standoff_rms_m")
        .unwrap();
    assert_eq!(rows[7][col], rms);
}

#[test]
fn flag_columns_show_which_runs_raised_a_flag() {
    // Wind 20 m/s is above the 14 m/s airspeed: wind_at_or_above_airspeed for both UAVs.
    let text = SWEEP
        .replace("seeds = 4", "seeds = 1")
        .replace("[12.0, 14.0]", "[14.0]")
        .replace("[0.0, 2.0, 5.0]", "[0.0, 20.0]");
    let r = run_sweep(&plan(&text).unwrap(), Shard::WHOLE, &|| {});
    let csv = r.runs_csv();
    let lines: Vec<&str> = csv.lines().collect();
    let header: Vec<&str> = lines[0].split(',').collect();
    let col = |name: &str| header.iter().position(|h| *h == name).unwrap();
    let cell = |row: usize, name: &str| lines[row].split(',').nth(col(name)).unwrap();
    for uav in ["a", "b"] {
        let wind = format!("{uav}.wind_at_or_above_airspeed");
        assert_eq!((cell(1, &wind), cell(2, &wind)), ("0", "1"), "{csv}");
    }
    // stats.csv gives the share of runs that raised it.
    let stats = r.stats_csv().unwrap();
    assert!(
        stats.contains("\n1,14.0,20.0,a.wind_at_or_above_airspeed,1,1,,,\n"),
        "{stats}"
    );
}

#[test]
fn interleaved_shards_spread_every_point() {
    let p = plan(SWEEP).unwrap();
    // 24 runs, 4 seeds per point: shard k of 4 holds seed k of every grid point.
    let r = run_sweep(&p, Shard::new(1, 4).unwrap(), &|| {});
    assert_eq!(r.len(), 6);
    let csv = r.runs_csv();
    let runs: Vec<&str> = csv
        .lines()
        .skip(1)
        .map(|l| l.split(',').next().unwrap())
        .collect();
    assert_eq!(runs, ["1", "5", "9", "13", "17", "21"]);
    assert!(
        r.manifest_json().contains("\"shard_runs\": 6"),
        "{}",
        r.manifest_json()
    );
}

#[test]
fn row_order_and_bytes_do_not_depend_on_the_thread_count() {
    let p = plan(SWEEP).unwrap();
    let one = in_pool(1, || run_sweep(&p, Shard::WHOLE, &|| {}));
    let two = in_pool(2, || run_sweep(&p, Shard::WHOLE, &|| {}));
    assert_eq!(one.runs_csv(), two.runs_csv());
    assert_eq!(one.stats_csv(), two.stats_csv());
    assert_eq!(one.manifest_json(), two.manifest_json());
}

/// A team sweep with link loss (issue 17): the shipped lossy team (5 UAVs, 30 % loss, 1 s
/// latency) over 2 loss probabilities and 3 seeds, shortened to 150 s. On 1 and on 2
/// threads: the sweep's tables, and each run's summary (with its team object: messages
/// sent, lost and late, the lock time, the separation) and trajectory, byte for byte.
#[test]
fn a_team_sweep_with_link_loss_is_byte_identical_on_one_and_two_threads() {
    use rayon::prelude::*;
    let path = crate::common::root().join("scenarios/team5-lossy-phase.toml");
    let text = std::fs::read_to_string(&path)
        .unwrap()
        .replace("duration_s = 600.0", "duration_s = 150.0")
        + "\n[sweep]\nseeds = 3\n\"team.loss_probability\" = [0.3, 0.6]\n";
    let p = plan_sweep(&text, &path).unwrap();
    assert_eq!(p.total_runs(), 6);
    let runs = |threads| {
        let sweep = in_pool(threads, || run_sweep(&p, Shard::WHOLE, &|| {}));
        let outputs: Vec<(String, String)> = in_pool(threads, || {
            (0..p.total_runs())
                .into_par_iter()
                .map(|r| {
                    let result = standoff_sim::run(&p.scenario_of_run(r).unwrap());
                    (
                        standoff_sim::summary_json(&result),
                        standoff_sim::trajectory_csv(&result),
                    )
                })
                .collect()
        });
        (sweep, outputs)
    };
    let (sweep_1, one) = runs(1);
    let (sweep_2, two) = runs(2);
    assert_eq!(sweep_1.runs_csv(), sweep_2.runs_csv());
    assert_eq!(sweep_1.stats_csv(), sweep_2.stats_csv());
    assert_eq!(sweep_1.manifest_json(), sweep_2.manifest_json());
    for (r, (a, b)) in one.iter().zip(&two).enumerate() {
        assert!(a.0 == b.0, "run {r}: summary.json differs, 1 vs 2 threads");
        assert!(
            a.1 == b.1,
            "run {r}: trajectory.csv differs, 1 vs 2 threads"
        );
    }
    // The runs differ (the seed and the loss reach the link), and copies were lost.
    let lost = |json: &str| {
        let at = json.find("\"messages_lost\": ").expect("a team summary") + 17;
        json[at..]
            .split(',')
            .next()
            .unwrap()
            .trim()
            .parse::<u64>()
            .unwrap()
    };
    let lost: Vec<u64> = one.iter().map(|o| lost(&o.0)).collect();
    assert!(lost.iter().all(|&l| l > 0), "{lost:?}");
    assert!(
        lost[3..].iter().sum::<u64>() > lost[..3].iter().sum::<u64>(),
        "{lost:?}"
    );
    assert_ne!(one[0].1, one[1].1, "another seed, another run");
}

#[test]
fn three_shards_merged_equal_one_run_byte_for_byte() {
    let p = plan(SWEEP).unwrap();
    let whole = run_sweep(&p, Shard::WHOLE, &|| {});
    // Shards in any order, each on its own thread count.
    let mut parts = Vec::new();
    for k in [2u64, 0, 1] {
        let r = in_pool(1 + k as usize % 2, || {
            run_sweep(&p, Shard::new(k, 3).unwrap(), &|| {})
        });
        assert!(!r.is_complete());
        assert_eq!(r.stats_csv(), None);
        parts.push((r.manifest_json(), r.runs_csv()));
    }
    let merged = merge_shards(&parts).unwrap();
    assert!(merged.is_complete());
    assert_eq!(merged.runs_csv(), whole.runs_csv());
    assert_eq!(merged.stats_csv(), whole.stats_csv());
    assert_eq!(merged.manifest_json(), whole.manifest_json());
    assert_eq!(merged.len(), 24);
}

#[test]
fn merge_refuses_missing_duplicate_and_foreign_shards() {
    let p = plan(SWEEP).unwrap();
    let shard = |k| {
        let r = run_sweep(&p, Shard::new(k, 3).unwrap(), &|| {});
        (r.manifest_json(), r.runs_csv())
    };
    let (s0, s1, s2) = (shard(0), shard(1), shard(2));
    let missing = merge_shards(&[s0.clone(), s2.clone()])
        .unwrap_err()
        .to_string();
    // Shard 1 of 3 holds runs 1, 4, 7, ...
    assert!(missing.contains("run 1 is missing"), "{missing}");
    let twice = merge_shards(&[s0.clone(), s1.clone(), s1.clone(), s2.clone()])
        .unwrap_err()
        .to_string();
    assert!(twice.contains("run 1 is in two shards"), "{twice}");
    let other = plan(&SWEEP.replace("duration_s = 80.0", "duration_s = 81.0")).unwrap();
    let foreign = run_sweep(&other, Shard::new(1, 3).unwrap(), &|| {});
    let e = merge_shards(&[
        s0.clone(),
        (foreign.manifest_json(), foreign.runs_csv()),
        s2,
    ])
    .unwrap_err()
    .to_string();
    assert!(e.contains("shard 2: fingerprint"), "{e}");
    let e = merge_shards(&[(s0.0.clone(), "garbage\n".into())])
        .unwrap_err()
        .to_string();
    assert!(e.contains("shard 1: runs.csv header differs"), "{e}");
    assert!(merge_shards(&[]).is_err());
}

#[test]
fn stats_are_the_mean_std_and_interval_of_the_runs() {
    let p = plan(SWEEP).unwrap();
    let r = run_sweep(&p, Shard::WHOLE, &|| {});
    let runs = r.runs_csv();
    let header: Vec<&str> = runs.lines().next().unwrap().split(',').collect();
    let col = header.iter().position(|h| *h == "a.asb_m").unwrap();
    // Point 2 is runs 8..12.
    let xs: Vec<f64> = runs
        .lines()
        .skip(1 + 8)
        .take(4)
        .map(|l| l.split(',').nth(col).unwrap().parse().unwrap())
        .collect();
    let mean = xs.iter().sum::<f64>() / 4.0;
    let std = (xs.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / 3.0).sqrt();
    let stats = r.stats_csv().unwrap();
    assert!(stats.starts_with(
        "point,uavs[0].speed_m_s,wind.speed_m_s,metric,n,mean,std,ci95_low,ci95_high\n"
    ));
    let row: Vec<&str> = stats
        .lines()
        .find(|l| l.starts_with("2,12.0,5.0,a.asb_m,"))
        .unwrap()
        .split(',')
        .collect();
    assert_eq!(row[4], "4");
    let num = |i: usize| row[i].parse::<f64>().unwrap();
    approx::assert_relative_eq!(num(5), mean, max_relative = 1e-12);
    approx::assert_relative_eq!(num(6), std, max_relative = 1e-12);
    // t(0.975, 3) = 3.182446.
    let half = 3.182446 * std / 2.0;
    approx::assert_abs_diff_eq!(num(7), mean - half, epsilon = 1e-5 * (1.0 + half));
    approx::assert_abs_diff_eq!(num(8), mean + half, epsilon = 1e-5 * (1.0 + half));
    // One row per point and metric.
    assert_eq!(stats.lines().count(), 1 + 6 * (header.len() - 5));
}

#[test]
fn every_key_is_validated_at_every_point() {
    let bad_value = SWEEP.replace("[12.0, 14.0]", "[12.0, -3.0]");
    let e = error_text(&bad_value);
    assert!(
        e.starts_with("sweep point 3 (uavs[0].speed_m_s = -3.0, wind.speed_m_s = 0.0):"),
        "{e}"
    );
    assert!(e.contains("uavs[0].speed_m_s: must be > 0, got -3"), "{e}");
    assert!(!e.contains("(line"), "{e}");
    let typo = SWEEP.replace("\"wind.speed_m_s\"", "\"wind.sped_m_s\"");
    let e = error_text(&typo);
    assert!(e.contains("sped_m_s"), "{e}");
    let wrong_type = SWEEP.replace("[0.0, 2.0, 5.0]", "[\"calm\"]");
    assert!(error_text(&wrong_type).starts_with("sweep point 0"));
}

#[test]
fn malformed_sweep_tables_name_the_key() {
    let e = error_text(&SWEEP.replace("[0.0, 2.0, 5.0]", "3.0"));
    assert_eq!(
        e,
        "scenarios/campaign.toml: sweep.\"wind.speed_m_s\": must be a non-empty array of values, got 3.0"
    );
    let e = error_text(&SWEEP.replace("[0.0, 2.0, 5.0]", "[]"));
    assert!(e.contains("must be a non-empty array"), "{e}");
    let e = error_text(&SWEEP.replace("seeds = 4", "seeds = 0"));
    assert!(
        e.starts_with("scenarios/campaign.toml: sweep.seeds: must be a number of seeds"),
        "{e}"
    );
    let e = error_text(&SWEEP.replace("seeds = 4", "seeds = [1, -2]"));
    assert!(
        e.contains("every listed seed must be an integer >= 0, got -2"),
        "{e}"
    );
    let e = error_text(&SWEEP.replace("\"uavs[0].speed_m_s\"", "\"uavs[5].speed_m_s\""));
    assert!(e.contains("index 5 is past the 2 entries of uavs"), "{e}");
    let e = error_text(&SWEEP.replace("\"uavs[0].speed_m_s\"", "\"uavs[x].speed_m_s\""));
    assert!(e.contains("bad index"), "{e}");
    let no_table = SWEEP.split("[sweep]").next().unwrap();
    assert!(error_text(no_table).contains("the scenario has no [sweep] table"));
    // The base scenario's own problems come first, with their lines.
    let e = error_text(&SWEEP.replace("duration_s = 80.0", "duration_s = -1.0"));
    assert!(
        e.contains("sim.duration_s") && e.contains("(line 4)"),
        "{e}"
    );
}

#[test]
fn absurd_grids_are_refused_before_running() {
    let values: Vec<String> = (0..400).map(|i| format!("{}.0", 10 + i % 5)).collect();
    let list = format!("[{}]", values.join(", "));
    let big = SWEEP
        .replace("[12.0, 14.0]", &list)
        .replace("[0.0, 2.0, 5.0]", &list);
    let e = error_text(&big);
    assert!(
        e.contains("more than the limit of 100000 grid points"),
        "{e}"
    );
    let e = error_text(&SWEEP.replace("seeds = 4", "seeds = 1000000000000"));
    assert!(e.contains("sweep.seeds"), "{e}");
    let e = error_text(&SWEEP.replace("seeds = 4", "seeds = 1000000000"));
    assert!(
        e.contains("6 grid points x 1000000000 seeds exceed the limit of 1000000000 runs"),
        "{e}"
    );
    // 10^9 seeds on one point plan without holding 10^9 seeds in memory.
    let one_point = SWEEP
        .replace("seeds = 4", "seeds = 1000000000")
        .replace("[12.0, 14.0]", "[12.0]")
        .replace("[0.0, 2.0, 5.0]", "[0.0]");
    let p = plan(&one_point).unwrap();
    assert_eq!(p.total_runs(), 1_000_000_000);
    assert_eq!(p.seed(999_999_999), Some(100 + 999_999_999));
}

#[test]
fn more_shards_than_runs_leave_empty_shards_that_still_merge() {
    let text = SWEEP
        .replace("seeds = 4", "seeds = 1")
        .replace("[0.0, 2.0, 5.0]", "[0.0]");
    let p = plan(&text).unwrap();
    assert_eq!(p.total_runs(), 2);
    let parts: Vec<_> = (0..5)
        .map(|k| run_sweep(&p, Shard::new(k, 5).unwrap(), &|| {}))
        .collect();
    assert!(parts.iter().filter(|r| r.is_empty()).count() == 3);
    let texts: Vec<_> = parts
        .iter()
        .map(|r| (r.manifest_json(), r.runs_csv()))
        .collect();
    let merged = merge_shards(&texts).unwrap();
    assert_eq!(
        merged.runs_csv(),
        run_sweep(&p, Shard::WHOLE, &|| {}).runs_csv()
    );
}
