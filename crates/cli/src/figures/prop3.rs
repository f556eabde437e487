//! fig07: average steady-state bias (ASB) against the standoff radius for several sampling
//! intervals: Prop. 3's closed forms (i) for T+LVFG and (ii) for LVFG as lines, the ASB
//! measured by the simulator (`asb_m` of `standoff run`) as markers. V = 14 m/s, turn limit
//! 30 deg/s, stationary target.

use rayon::prelude::*;
use standoff_guidance::{asb_bound_tlvfg, asb_lvfg};

use super::csv::{Cell, Csv};
use super::sims::{metric, run_text, summary};
use super::{Ctx, FigureOutput};
use crate::error::CliError;
use crate::plot::xy::{Legend, LineChart, Mark, Series, render_charts_svg};

/// UAV speed (m/s).
pub const SPEED_M_S: f64 = 14.0;
/// Sampling intervals (s).
pub const DTS_S: [f64; 3] = [0.5, 1.0, 2.0];
/// Radii of the simulated markers (m).
pub const SIM_RADII_M: [f64; 7] = [30.0, 40.0, 60.0, 80.0, 100.0, 120.0, 150.0];
/// Radius range of the lines (m).
const LINE_R_M: (f64, f64) = (30.0, 150.0);

/// The scenario one marker runs: a UAV starting 150 m outside the circle, heading east,
/// around a stationary target at the origin; steady state from 300 s of 600 s.
pub fn scenario_toml(law: &str, radius_m: f64, dt_s: f64) -> String {
    format!(
        r#"name = "fig07-{law}-R{radius_m}-dt{dt_s}"
[sim]
dt_s = {dt_s}
duration_s = 600.0
planning_cycle_s = {dt_s}
seed = 7
[[uavs]]
law = "{law}"
position_m = [0.0, {y}]
heading_deg = 0.0
speed_m_s = {SPEED_M_S}
turn_rate_max_deg_s = 30.0
standoff_radius_m = {radius_m}
direction = "ccw"
fov_radius_m = 200.0
[target]
model = "stationary"
position_m = [0.0, 0.0]
[metrics]
steady_state_from_s = 300.0
orbit_tolerance_m = 1.0
"#,
        y = -(radius_m + 150.0)
    )
}

/// Simulated ASB (m) of `law` at (`radius_m`, `dt_s`).
pub fn simulated_asb(law: &str, radius_m: f64, dt_s: f64) -> Result<Option<f64>, CliError> {
    let (_, result) = run_text(&scenario_toml(law, radius_m, dt_s), "fig07 sweep")?;
    Ok(metric(&summary(&result)?, 0, "asb_m"))
}

/// fig07 data and plot.
pub fn fig07(_: &Ctx) -> Result<FigureOutput, CliError> {
    let mut csv = Csv::new(&["law", "dt_s", "radius_m", "kind", "asb_m"]);
    let jobs: Vec<(usize, &str, f64, f64)> = DTS_S
        .iter()
        .enumerate()
        .flat_map(|(k, &dt)| {
            ["tlvfg", "lvfg"]
                .into_iter()
                .flat_map(move |law| SIM_RADII_M.iter().map(move |&r| (k, law, dt, r)))
        })
        .collect();
    let sims: Vec<Option<f64>> = jobs
        .par_iter()
        .map(|&(_, law, dt, r)| simulated_asb(law, r, dt))
        .collect::<Result<_, _>>()?;
    // One panel per law (their biases differ by an order of magnitude); the line and the
    // markers of one sampling interval share a colour.
    let mut panels: Vec<LineChart> = Vec::new();
    for (law, label, f) in [
        ("lvfg", "LVFG", asb_lvfg as fn(f64, f64, f64) -> f64),
        ("tlvfg", "T+LVFG", asb_bound_tlvfg),
    ] {
        let mut series = Vec::new();
        for (k, &dt) in DTS_S.iter().enumerate() {
            let pts: Vec<(f64, f64)> = (0..=120)
                .map(|i| {
                    let r = LINE_R_M.0 + (LINE_R_M.1 - LINE_R_M.0) * f64::from(i) / 120.0;
                    (r, f(r, SPEED_M_S, dt))
                })
                .collect();
            for (r, a) in &pts {
                csv.row(&[
                    Cell::Text(law),
                    Cell::Num(dt),
                    Cell::Num(*r),
                    Cell::Text("prop3"),
                    Cell::Num(*a),
                ]);
            }
            let sim_pts: Vec<(f64, f64)> = jobs
                .iter()
                .zip(&sims)
                .filter(|((kk, l, _, _), _)| *kk == k && *l == law)
                .map(|((_, _, _, r), a)| (*r, a.unwrap_or(f64::NAN)))
                .collect();
            for (r, a) in &sim_pts {
                csv.row(&[
                    Cell::Text(law),
                    Cell::Num(dt),
                    Cell::Num(*r),
                    Cell::Text("simulated"),
                    Cell::Num(*a),
                ]);
            }
            let what = if law == "lvfg" {
                "Prop. 3(ii)"
            } else {
                "Prop. 3(i), least bias"
            };
            series.push(Series {
                label: format!("{what}, dt = {dt} s"),
                points: pts,
                mark: Mark::Line,
                color: k,
            });
            series.push(Series {
                label: format!("simulated, dt = {dt} s"),
                points: sim_pts,
                mark: Mark::Dots,
                color: k,
            });
        }
        panels.push(LineChart {
            title: format!("fig07: {label} average steady-state bias, V = {SPEED_M_S} m/s"),
            x_desc: "standoff radius R (m)".into(),
            y_desc: "average steady-state bias ASB (m)".into(),
            series,
            y_range: None,
            legend: if law == "lvfg" {
                Legend::MiddleRight
            } else {
                Legend::UpperRight
            },
        });
    }
    let at40 = format!(
        "R = 40 m, dt = 1 s: Prop. 3 gives T+LVFG {:.3} m, LVFG {:.3} m (paper: 0.65 m, 6.5 m)",
        asb_bound_tlvfg(40.0, SPEED_M_S, 1.0),
        asb_lvfg(40.0, SPEED_M_S, 1.0)
    );
    let sim40: Vec<String> = ["tlvfg", "lvfg"]
        .iter()
        .filter_map(|law| {
            jobs.iter()
                .zip(&sims)
                .find(|((_, l, dt, r), _)| l == law && *dt == 1.0 && *r == 40.0)
                .map(|(_, a)| {
                    format!(
                        "{law} {}",
                        a.map_or_else(|| "n/a".to_owned(), |a| format!("{a:.3} m"))
                    )
                })
        })
        .collect();
    Ok(FigureOutput {
        files: vec![
            ("fig07.svg".into(), render_charts_svg(&panels, 2, 760, 600)?),
            ("fig07.csv".into(), csv.finish()),
        ],
        notes: vec![
            at40,
            format!("R = 40 m, dt = 1 s simulated: {}", sim40.join(", ")),
        ],
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn marker_scenarios_validate() {
        for law in ["tlvfg", "lvfg"] {
            for &dt in &DTS_S {
                let text = scenario_toml(law, 40.0, dt);
                assert!(
                    standoff_sim::parse_scenario(&text, std::path::Path::new("t.toml")).is_ok(),
                    "{text}"
                );
            }
        }
    }

    #[test]
    fn simulated_lvfg_matches_prop3_at_40_m() {
        let asb = simulated_asb("lvfg", 40.0, 1.0).unwrap().unwrap();
        let want = asb_lvfg(40.0, SPEED_M_S, 1.0);
        assert!((asb - want).abs() < 1e-3 * want, "{asb} vs {want}");
    }
}
