//! `team` (not in the paper): four UAVs on one circle about a target at rest in a 5 m/s
//! wind, the phase law against DCF: their tracks (`team.svg`, from
//! `scenarios/team4-wind5-*.toml`) and every gap between members adjacent in phase against
//! time (`team-gaps.svg`, `team-gaps.csv`).

use std::path::Path;

use rayon::prelude::*;

use super::csv::{Cell, Csv};
use super::scenarios::trajectory_figure;
use super::{Ctx, FigureOutput};
use crate::commands::scenario_error;
use crate::error::CliError;
use crate::plot::xy::{Legend, LineChart, Mark, Series, render_charts_svg};

/// The scenario files of the figure, `<dir>/team4-wind5-{phase,dcf}.toml`.
const STEM: &str = "team4-wind5";

/// The gaps (deg) between the members adjacent in phase at each kept sample of the run of
/// `path`: `(t_s, [gap of the member k positions behind the first in phase order])`.
fn gaps(path: &Path) -> Result<Vec<(f64, Vec<f64>)>, CliError> {
    let scenario = standoff_sim::load_scenario(path).map_err(scenario_error)?;
    let result = standoff_sim::run(&scenario);
    Ok(result
        .trajectory
        .iter()
        .map(|s| {
            let mut phases: Vec<f64> = s
                .uavs
                .iter()
                .filter_map(|u| u.team.filter(|t| t.alive))
                .map(|t| t.phase_deg.rem_euclid(360.0))
                .collect();
            phases.sort_by(f64::total_cmp);
            let n = phases.len();
            let g = (0..n)
                .map(|k| {
                    let next = if k + 1 < n {
                        phases[k + 1]
                    } else {
                        phases[0] + 360.0
                    };
                    next - phases[k]
                })
                .collect();
            (s.t_s, g)
        })
        .collect())
}

/// The team figure: tracks of both coordinations and their gaps against time.
pub fn team(ctx: &Ctx) -> Result<FigureOutput, CliError> {
    let mut out = trajectory_figure(ctx, STEM)?;
    if out.files.is_empty() {
        return Ok(out);
    }
    for (name, _) in &mut out.files {
        *name = name.replace(STEM, "team");
    }
    let laws = ["phase", "dcf"];
    let runs: Vec<Vec<(f64, Vec<f64>)>> = laws
        .par_iter()
        .map(|law| gaps(&ctx.scenarios_dir.join(format!("{STEM}-{law}.toml"))))
        .collect::<Result<_, _>>()?;
    let mut csv = Csv::new(&["coordination", "t_s", "gap", "gap_deg"]);
    let mut charts = Vec::new();
    for (law, run) in laws.iter().zip(&runs) {
        let members = run.first().map_or(0, |(_, g)| g.len());
        let series = (0..members)
            .map(|k| Series {
                label: format!("gap {k}"),
                points: run.iter().map(|(t, g)| (*t, g[k])).collect(),
                mark: Mark::Line,
                color: k,
            })
            .collect();
        for (t, g) in run {
            for (k, gap) in g.iter().enumerate() {
                csv.row(&[
                    Cell::Text(law),
                    Cell::Num(*t),
                    Cell::Num(k as f64),
                    Cell::Num(*gap),
                ]);
            }
        }
        if let Some((_, last)) = run.last() {
            let worst = last.iter().map(|g| (g - 90.0).abs()).fold(0.0, f64::max);
            out.notes.push(format!(
                "{law}: at the end every gap within {worst:.2} deg of 90 deg"
            ));
        }
        charts.push(LineChart {
            title: format!(
                "team-gaps, {law}: gaps between neighbours in phase, 4 UAVs, wind 5 m/s"
            ),
            x_desc: "time (s)".into(),
            y_desc: "gap (deg)".into(),
            series,
            y_range: Some((0.0, 360.0)),
            legend: Legend::UpperRight,
        });
    }
    let svg = render_charts_svg(&charts, 2, 620, 420)?;
    out.files.push(("team-gaps.svg".into(), svg));
    out.files.push(("team-gaps.csv".into(), csv.finish()));
    Ok(out)
}
