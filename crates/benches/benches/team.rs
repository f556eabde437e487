//! Criterion bench: a team of 64 UAVs on `ring` against the same 64 UAVs flying alone.
//!
//! - `team_64/phase_ring`: [`standoff_sim::run`] of 64 T+LVFG UAVs spread on a 400 m circle
//!   (about 39 m apart) about a target at rest in a 5 m/s wind, `[team]` with the phase
//!   law, `ring` neighbours, the give-way rule, a link with 10 % loss; 100 steps.
//! - `team_64/independent`: the same file without `[team]` (64 single-UAV steps per step).
//!
//! Throughput in UAV steps per second; the ratio of the two is the team's overhead
//! (docs/performance.md; issue 17 asks for at most 2x).

// criterion_group!/criterion_main! generate undocumented items.
#![allow(missing_docs)]

use std::fmt::Write as _;
use std::hint::black_box;
use std::path::Path;

use criterion::{Criterion, Throughput, criterion_group, criterion_main};

/// UAVs in the team and steps per run.
const N: usize = 64;
const STEPS: usize = 100;

/// The bench scenario, with or without its `[team]` table.
fn scenario(team: bool) -> standoff_sim::Scenario {
    let mut text = format!(
        "[sim]\ndt_s = 1.0\nduration_s = {STEPS}.0\nseed = 3\n\
         [wind]\nspeed_m_s = 5.0\ntoward_deg = 90.0\n\
         [target]\nmodel = \"stationary\"\nposition_m = [0.0, 0.0]\n"
    );
    if team {
        text.push_str(
            "[team]\ncoordination = \"phase\"\nneighbours = \"ring\"\nmin_separation_m = 10.0\n\
             loss_probability = 0.1\n",
        );
    }
    for i in 0..N {
        // Counter-clockwise order of flight: UAV i trails UAV 0 by i * 360 / N deg.
        let phase = -(i as f64) * std::f64::consts::TAU / N as f64;
        let p = 410.0 * glam::DVec2::from_angle(phase);
        let heading = (phase + std::f64::consts::FRAC_PI_2).to_degrees();
        let _ = write!(
            text,
            "[[uavs]]\nlaw = \"tlvfg\"\nposition_m = [{}, {}]\nheading_deg = {heading}\n\
             speed_m_s = 14.0\nspeed_min_m_s = 10.0\nspeed_max_m_s = 20.0\n\
             turn_rate_max_deg_s = 30.0\nstandoff_radius_m = 400.0\nfov_radius_m = 450.0\n",
            p.x, p.y
        );
    }
    standoff_sim::parse_scenario(&text, Path::new("team-bench.toml"))
        .expect("the bench scenario is valid")
}

fn bench_team(c: &mut Criterion) {
    let mut group = c.benchmark_group("team_64");
    group.sample_size(20);
    group.throughput(Throughput::Elements((N * STEPS) as u64));
    for (name, team) in [("phase_ring", true), ("independent", false)] {
        let s = scenario(team);
        group.bench_function(name, |b| b.iter(|| standoff_sim::run(black_box(&s))));
    }
    group.finish();
}

criterion_group!(benches, bench_team);
criterion_main!(benches);
