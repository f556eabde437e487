//! The `baselines` figure (issue 18): every law (the paper's three, tlvfg-plus and the
//! autopilot baselines `npfg` and `l1`) in six scenarios under six conditions, as a heat
//! map of each cell's mean `standoff_rms_m` over the best law's in its scenario and
//! condition, with the CSV of every cell (the table of docs/results.md is made from it)
//! and the scenario template of a cell.

use std::path::Path;

use rayon::prelude::*;

use super::csv::{Cell, Csv};
use super::{Ctx, FigureOutput};
use crate::error::CliError;
use crate::plot::heat::{HeatMap, render_heat_svg};

/// The laws, in table order.
pub const LAWS: [&str; 6] = ["lvfg", "tvfg", "tlvfg", "tlvfg-plus", "npfg", "l1"];

/// (name, `[wind]` + `[target]` text).
pub const SCENARIOS: [(&str, &str); 6] = [
    (
        "rest / calm",
        "[target]\nmodel = \"stationary\"\nposition_m = [0.0, 0.0]\n",
    ),
    (
        "rest / wind 2",
        "[wind]\nspeed_m_s = 2.0\ntoward_deg = -45.0\n[target]\nmodel = \"stationary\"\nposition_m = [0.0, 0.0]\n",
    ),
    (
        "rest / wind 13",
        "[wind]\nspeed_m_s = 13.0\ntoward_deg = -45.0\n[target]\nmodel = \"stationary\"\nposition_m = [0.0, 0.0]\n",
    ),
    (
        "rest / wind 22",
        "[wind]\nspeed_m_s = 22.0\ntoward_deg = -45.0\n[target]\nmodel = \"stationary\"\nposition_m = [0.0, 0.0]\n",
    ),
    (
        "target 5 / calm",
        "[target]\nmodel = \"constant-velocity\"\nposition_m = [0.0, 0.0]\nspeed_m_s = 5.0\nheading_deg = 18.0\n",
    ),
    (
        "target 12 / calm",
        "[target]\nmodel = \"constant-velocity\"\nposition_m = [0.0, 0.0]\nspeed_m_s = 12.0\nheading_deg = 18.0\n",
    ),
];

/// A column: its name, `dt_s`, `[conditions]` text, and whether it is random (flown
/// over [`SEEDS`] seeds).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Condition {
    /// Column name.
    pub name: &'static str,
    /// Control step (s).
    pub dt_s: f64,
    /// The `[conditions]` section (empty: ideal).
    pub text: &'static str,
    /// Random (turbulence, sensor noise).
    pub random: bool,
}

/// The columns.
pub const CONDITIONS: [Condition; 6] = [
    Condition {
        name: "ideal / dt 1 s",
        dt_s: 1.0,
        text: "",
        random: false,
    },
    Condition {
        name: "ideal / dt 0.02 s",
        dt_s: 0.02,
        text: "",
        random: false,
    },
    Condition {
        name: "roll lag 0.5 s",
        dt_s: 1.0,
        text: "[conditions]\nroll_time_constant_s = 0.5\n",
        random: false,
    },
    Condition {
        name: "wind estimate off by 2 m/s",
        dt_s: 1.0,
        text: "[conditions]\nwind_estimate_bias_m_s = [2.0, 0.0]\n",
        random: false,
    },
    Condition {
        name: "moderate turbulence",
        dt_s: 1.0,
        text: "[conditions]\nturbulence = \"moderate\"\n",
        random: true,
    },
    Condition {
        name: "target 0.5 Hz / 3 s gaps / 2 m noise",
        dt_s: 1.0,
        text: "[conditions]\ntarget_update_rate_hz = 0.5\ntarget_noise_std_m = 2.0\ntarget_gap_s = 3.0\ntarget_gap_every_s = 10.0\n",
        random: true,
    },
];

/// Seeds of the random conditions (1 to 20).
pub const SEEDS: u64 = 20;

/// The scenario text of one cell (what `standoff run` flies for it).
pub fn cell_scenario(law: &str, world: &str, dt_s: f64, conditions: &str, seed: u64) -> String {
    format!(
        "name = \"baselines\"\n[sim]\ndt_s = {dt_s}\nduration_s = 300.0\nplanning_cycle_s = {dt_s}\nseed = {seed}\n\
         [[uavs]]\nlaw = \"{law}\"\nposition_m = [100.0, 100.0]\nrelative_heading_deg = 180.0\nspeed_m_s = 14.0\n\
         speed_min_m_s = 10.0\nspeed_max_m_s = 20.0\nturn_rate_max_deg_s = 30.0\nstandoff_radius_m = 30.0\n\
         direction = \"ccw\"\nfov_radius_m = 50.0\n{world}{conditions}"
    )
}

/// (standoff_rms_m, fov_fraction_after_orbit) of one run (NaN where the metric is null).
fn measure(text: &str) -> Result<(f64, f64), CliError> {
    let s = standoff_sim::parse_scenario(text, Path::new("baselines.toml"))
        .map_err(|e| CliError::Failure(format!("a cell's scenario does not parse: {e}")))?;
    let r = standoff_sim::run(&s);
    let m = r
        .summary
        .metrics
        .ok_or_else(|| CliError::Failure("a cell's run has no metrics".into()))?;
    Ok((
        m.standoff_rms_m.unwrap_or(f64::NAN),
        m.fov_fraction_after_orbit.unwrap_or(f64::NAN),
    ))
}

/// One cell: mean and worst (largest) rms, mean and worst (smallest) fov over its runs.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CellStats {
    /// Mean `standoff_rms_m` (m).
    pub rms_mean_m: f64,
    /// Largest `standoff_rms_m` (m).
    pub rms_worst_m: f64,
    /// Mean `fov_fraction_after_orbit`.
    pub fov_mean: f64,
    /// Smallest `fov_fraction_after_orbit`.
    pub fov_worst: f64,
}

/// Every cell, scenario by scenario, law by law, condition by condition (in the order of
/// [`SCENARIOS`], [`LAWS`], [`CONDITIONS`]); the runs in parallel, collected in order.
pub fn cells() -> Result<Vec<CellStats>, CliError> {
    let mut runs = Vec::new();
    for (_, world) in SCENARIOS {
        for law in LAWS {
            for (j, c) in CONDITIONS.iter().enumerate() {
                let seeds = if c.random { SEEDS } else { 1 };
                for seed in 1..=seeds {
                    runs.push((
                        runs.len(),
                        j,
                        cell_scenario(law, world, c.dt_s, c.text, seed),
                    ));
                }
            }
        }
    }
    let measured: Vec<(f64, f64)> = runs
        .par_iter()
        .map(|(_, _, text)| measure(text))
        .collect::<Result<_, _>>()?;
    let mut out = Vec::new();
    let mut k = 0;
    for _ in SCENARIOS {
        for _ in LAWS {
            for c in CONDITIONS {
                let n = if c.random { SEEDS as usize } else { 1 };
                let r = &measured[k..k + n];
                k += n;
                out.push(CellStats {
                    rms_mean_m: r.iter().map(|x| x.0).sum::<f64>() / n as f64,
                    rms_worst_m: r.iter().map(|x| x.0).fold(f64::NEG_INFINITY, f64::max),
                    fov_mean: r.iter().map(|x| x.1).sum::<f64>() / n as f64,
                    fov_worst: r.iter().map(|x| x.1).fold(f64::INFINITY, f64::min),
                });
            }
        }
    }
    Ok(out)
}

/// The colour of the reddest cells: 20 times the best law's rms.
const RED_AT: f64 = 20.0;

/// `baselines.svg` (heat map), `baselines.csv` (every cell) and `baselines-cell.toml`
/// (the template of a cell, with `LAW`, `WORLD` and `CONDITIONS` to fill in).
pub fn baselines(_: &Ctx) -> Result<FigureOutput, CliError> {
    let cells = cells()?;
    let mut csv = Csv::new(&[
        "scenario",
        "law",
        "condition",
        "runs",
        "rms_mean_m",
        "rms_worst_m",
        "fov_mean",
        "fov_worst",
    ]);
    let (nl, nc) = (LAWS.len(), CONDITIONS.len());
    let mut map = HeatMap {
        title: "baselines: mean standoff_rms_m (m) over the best law's, per scenario and condition (R = 30 m)".into(),
        cols: CONDITIONS.iter().map(|c| c.name.to_owned()).collect(),
        max: RED_AT,
        key: format!(
            "cell: mean rms (m) / mean fov after the orbit; colour: rms over the best law's (log, red from {RED_AT:.0} x); grey: orbit never reached; random columns: seeds 1-{SEEDS}"
        ),
        ..HeatMap::default()
    };
    for (s, (scenario, _)) in SCENARIOS.iter().enumerate() {
        let block = &cells[s * nl * nc..(s + 1) * nl * nc];
        let best: Vec<f64> = (0..nc)
            .map(|j| {
                (0..nl)
                    .map(|l| block[l * nc + j].rms_mean_m)
                    .filter(|x| x.is_finite())
                    .fold(f64::INFINITY, f64::min)
            })
            .collect();
        for (l, law) in LAWS.iter().enumerate() {
            map.rows.push(format!("{scenario}: {law}"));
            let mut values = Vec::new();
            let mut texts = Vec::new();
            for (j, c) in CONDITIONS.iter().enumerate() {
                let cell = block[l * nc + j];
                csv.row(&[
                    Cell::Text(scenario),
                    Cell::Text(law),
                    Cell::Text(c.name),
                    Cell::Num(if c.random { SEEDS as f64 } else { 1.0 }),
                    Cell::Num(cell.rms_mean_m),
                    Cell::Num(cell.rms_worst_m),
                    Cell::Num(cell.fov_mean),
                    Cell::Num(cell.fov_worst),
                ]);
                let ratio = if best[j] < 0.005 && cell.rms_mean_m < 0.005 {
                    1.0
                } else {
                    cell.rms_mean_m / best[j].max(0.005)
                };
                values.push(if cell.fov_mean.is_finite() {
                    ratio
                } else {
                    f64::NAN
                });
                let fov = if cell.fov_mean.is_finite() {
                    format!("{:.3}", cell.fov_mean)
                } else {
                    "n/a".into()
                };
                texts.push(format!("{:.2} / {fov}", cell.rms_mean_m));
            }
            map.values.push(values);
            map.texts.push(texts);
        }
        map.separators.push((s + 1) * nl);
    }
    Ok(FigureOutput {
        files: vec![
            ("baselines.svg".into(), render_heat_svg(&map)?),
            ("baselines.csv".into(), csv.finish()),
            (
                "baselines-cell.toml".into(),
                cell_scenario("LAW", "WORLD\n", 1.0, "CONDITIONS\n", 1),
            ),
        ],
        notes: vec![],
    })
}
