//! Trajectory figures (fig05, fig11-fig15): every `scenarios/<id>*.toml` is run as
//! `standoff run` would, one panel per file, all UAVs of a file on its panel.

use std::path::{Path, PathBuf};

use rayon::prelude::*;
use standoff_sim::PlotData;

use super::csv::{Cell, Csv};
use super::sims::{metric, summary};
use super::{Ctx, FigureOutput};
use crate::commands::scenario_error;
use crate::error::CliError;
use crate::plot::labels::{law_label, panel_title};
use crate::plot::trajectory::{Panel, render_panels_svg};

/// The scenario files of figure `id` in `dir`: `<id>.toml` and `<id>*.toml`, sorted (empty
/// when there are none).
pub fn scenario_files(dir: &Path, id: &str) -> Result<Vec<PathBuf>, CliError> {
    let entries = std::fs::read_dir(dir).map_err(|e| {
        CliError::BadInput(format!("{}: cannot list the scenarios: {e}", dir.display()))
    })?;
    let mut files: Vec<PathBuf> = entries
        .filter_map(Result::ok)
        .map(|e| e.path())
        .filter(|p| {
            p.extension().is_some_and(|e| e == "toml")
                && p.file_stem()
                    .and_then(|s| s.to_str())
                    .is_some_and(|s| s.starts_with(id))
        })
        .collect();
    files.sort();
    Ok(files)
}

/// `x` rounded to 0.001 (mm for positions, ms for times): the trajectory CSVs are for
/// plotting, the exact values are in `standoff run --out`'s trajectory.csv.
fn mm(x: f64) -> f64 {
    let r = (x * 1000.0).round() / 1000.0;
    if r == 0.0 { 0.0 } else { r }
}

/// One run of a figure: its panel title and plot data, its CSV rows, a one-line metric note
/// per UAV.
type FileRun = (String, PlotData, Vec<String>, Vec<String>);

/// One run: its panel, its CSV rows and a one-line metric note per UAV.
fn run_file(path: &Path) -> Result<FileRun, CliError> {
    let scenario = standoff_sim::load_scenario(path).map_err(scenario_error)?;
    let result = standoff_sim::run(&scenario);
    let stem = path
        .file_stem()
        .and_then(|s| s.to_str())
        .unwrap_or("scenario")
        .to_owned();
    let title = panel_title(&scenario);
    let mut rows = Vec::new();
    for (i, cfg) in scenario.uavs().iter().enumerate() {
        let mut csv = Csv::new(&[]);
        for s in &result.trajectory {
            if let Some(u) = s.uavs.get(i) {
                csv.row(&[
                    Cell::Text(&stem),
                    Cell::Text(&cfg.name),
                    Cell::Text(cfg.law.key()),
                    Cell::Num(mm(s.t_s)),
                    Cell::Num(mm(u.pos.x)),
                    Cell::Num(mm(u.pos.y)),
                    Cell::Num(mm(s.target_pos.x)),
                    Cell::Num(mm(s.target_pos.y)),
                    Cell::Num(mm(u.range_m)),
                ]);
            }
        }
        rows.push(csv.finish().trim_start_matches('\n').to_owned());
    }
    let s = summary(&result)?;
    let fmt = |v: Option<f64>| v.map_or_else(|| "n/a".to_owned(), |x| format!("{x:.3}"));
    let notes = scenario
        .uavs()
        .iter()
        .enumerate()
        .map(|(i, cfg)| {
            format!(
                "{stem} {} ({}): standoff_rms_m {}, asb_m {}, fov_fraction {}, time_to_orbit_s {}",
                cfg.name,
                law_label(cfg.law),
                fmt(metric(&s, i, "standoff_rms_m")),
                fmt(metric(&s, i, "asb_m")),
                fmt(metric(&s, i, "fov_fraction")),
                fmt(metric(&s, i, "time_to_orbit_s")),
            )
        })
        .collect();
    Ok((title, result.plot, rows, notes))
}

/// A trajectory figure from the scenario files of `id`.
pub fn trajectory_figure(ctx: &Ctx, id: &str) -> Result<FigureOutput, CliError> {
    let files = scenario_files(&ctx.scenarios_dir, id)?;
    if files.is_empty() {
        return Ok(FigureOutput {
            files: vec![],
            notes: vec![format!(
                "skipped: no {}/{id}*.toml",
                ctx.scenarios_dir.display()
            )],
        });
    }
    let runs: Vec<_> = files
        .par_iter()
        .map(|p| run_file(p))
        .collect::<Result<_, _>>()?;
    let mut csv =
        String::from("scenario,uav,law,t_s,uav_x_m,uav_y_m,target_x_m,target_y_m,range_m\n");
    let mut notes = Vec::new();
    for (_, _, rows, n) in &runs {
        rows.iter().for_each(|r| csv.push_str(r));
        notes.extend(n.iter().cloned());
    }
    let panels: Vec<Panel<'_>> = runs
        .iter()
        .map(|(title, data, _, _)| Panel { title, data })
        .collect();
    let cols = if panels.len() <= 1 { 1 } else { 2 };
    let svg = render_panels_svg(&panels, cols, 620)?;
    Ok(FigureOutput {
        files: vec![(format!("{id}.svg"), svg), (format!("{id}.csv"), csv)],
        notes,
    })
}

/// fig05: example trajectories at rho = 0 and pi, LVFG and TVFG.
pub fn fig05(ctx: &Ctx) -> Result<FigureOutput, CliError> {
    trajectory_figure(ctx, "fig05")
}
/// fig11: the four T+LVFG target-model cases.
pub fn fig11(ctx: &Ctx) -> Result<FigureOutput, CliError> {
    trajectory_figure(ctx, "fig11")
}
/// fig12: stationary target in winds of 1, 2, 13, 14 m/s, LVFG and T+LVFG.
pub fn fig12(ctx: &Ctx) -> Result<FigureOutput, CliError> {
    trajectory_figure(ctx, "fig12")
}
/// fig13: moving targets with and without wind, LVFG and T+LVFG.
pub fn fig13(ctx: &Ctx) -> Result<FigureOutput, CliError> {
    trajectory_figure(ctx, "fig13")
}
/// fig14: particle-filter tracking on road maps.
pub fn fig14(ctx: &Ctx) -> Result<FigureOutput, CliError> {
    trajectory_figure(ctx, "fig14")
}
/// fig15: obstacle avoidance.
pub fn fig15(ctx: &Ctx) -> Result<FigureOutput, CliError> {
    trajectory_figure(ctx, "fig15")
}
