//! fig06: distance and time efficiency (D_x / d and T_x V / d) against the relative heading
//! rho in [0, pi] for TVFG and LVFG, both measured to LVFG's own orbit R + asb_lvfg (as the
//! paper does, so the comparison is fair). UAV at (100, 100) m, target at the origin,
//! R = 30 m, V = 14 m/s, turn limit pi/6 rad/s, dt = 1 s.
//!
//! Each point is a `standoff run` of a generated scenario; the efficiency is the simulator's
//! `efficiency` metric (distance_to_orbit_m / initial distance) with the orbit tolerance set
//! so that "on the orbit" means `r <= R + asb_lvfg + 1 m` (LVFG approaches its orbit
//! asymptotically, so an exact crossing would never come): see [`TOLERANCE_BAND_M`].

use rayon::prelude::*;
use standoff_guidance::asb_lvfg;

use super::csv::{Cell, Csv};
use super::sims::{metric, run_text, summary};
use super::{Ctx, FigureOutput};
use crate::error::CliError;
use crate::plot::xy::{Legend, LineChart, Mark, Series, render_charts_svg};

/// Standoff radius (m).
pub const RADIUS_M: f64 = 30.0;
/// UAV speed (m/s).
pub const SPEED_M_S: f64 = 14.0;
/// Sample period (s).
pub const DT_S: f64 = 1.0;
/// Band (m) above LVFG's orbit that counts as arrived.
pub const TOLERANCE_BAND_M: f64 = 1.0;
/// Relative headings (deg): 0, 5, ..., 180.
pub fn rhos_deg() -> Vec<f64> {
    (0..=36).map(|i| 5.0 * f64::from(i)).collect()
}

/// The orbit tolerance that makes "reached" mean `r <= R + asb_lvfg + band` (m).
pub fn orbit_tolerance_m() -> f64 {
    asb_lvfg(RADIUS_M, SPEED_M_S, DT_S) + TOLERANCE_BAND_M
}

/// The scenario of one point.
pub fn scenario_toml(law: &str, rho_deg: f64) -> String {
    format!(
        r#"name = "fig06-{law}-rho{rho_deg}"
[sim]
dt_s = {DT_S}
duration_s = 200.0
planning_cycle_s = {DT_S}
seed = 6
[[uavs]]
law = "{law}"
position_m = [100.0, 100.0]
relative_heading_deg = {rho_deg}
speed_m_s = {SPEED_M_S}
turn_rate_max_deg_s = 30.0
standoff_radius_m = {RADIUS_M}
direction = "ccw"
fov_radius_m = 100.0
[target]
model = "stationary"
position_m = [0.0, 0.0]
[metrics]
steady_state_from_s = 100.0
orbit_tolerance_m = {tol}
"#,
        tol = orbit_tolerance_m()
    )
}

/// (distance efficiency D_x / d, time efficiency T_x V / d) of one point; `None` when the
/// orbit was not reached.
pub fn efficiencies(law: &str, rho_deg: f64) -> Result<(Option<f64>, Option<f64>), CliError> {
    let (_, result) = run_text(&scenario_toml(law, rho_deg), "fig06 sweep")?;
    let s = summary(&result)?;
    let d0 = 100.0f64.hypot(100.0);
    let time_eff = metric(&s, 0, "time_to_orbit_s").map(|t| t * SPEED_M_S / d0);
    Ok((metric(&s, 0, "efficiency"), time_eff))
}

/// fig06 data and plot; notes the mean efficiency ratio LVFG / TVFG.
pub fn fig06(_: &Ctx) -> Result<FigureOutput, CliError> {
    let rhos = rhos_deg();
    let jobs: Vec<(&str, f64)> = ["tvfg", "lvfg"]
        .into_iter()
        .flat_map(|l| rhos.iter().map(move |&r| (l, r)))
        .collect();
    let effs: Vec<(Option<f64>, Option<f64>)> = jobs
        .par_iter()
        .map(|&(law, rho)| efficiencies(law, rho))
        .collect::<Result<_, _>>()?;
    let mut csv = Csv::new(&[
        "law",
        "rho_deg",
        "rho_rad",
        "distance_efficiency",
        "time_efficiency",
    ]);
    for (&(law, rho), (de, te)) in jobs.iter().zip(&effs) {
        csv.row(&[
            Cell::Text(law),
            Cell::Num(rho),
            Cell::Num(rho.to_radians()),
            Cell::Num(de.unwrap_or(f64::NAN)),
            Cell::Num(te.unwrap_or(f64::NAN)),
        ]);
    }
    let pick = |law: &str, time: bool| -> Vec<(f64, f64)> {
        jobs.iter()
            .zip(&effs)
            .filter(|((l, _), _)| *l == law)
            .map(|((_, r), (de, te))| {
                (
                    r.to_radians(),
                    if time { *te } else { *de }.unwrap_or(f64::NAN),
                )
            })
            .collect()
    };
    let series = vec![
        Series {
            label: "TVFG distance D_x/d".into(),
            points: pick("tvfg", false),
            mark: Mark::Line,
            color: 0,
        },
        Series {
            label: "TVFG time T_x V/d".into(),
            points: pick("tvfg", true),
            mark: Mark::Dots,
            color: 0,
        },
        Series {
            label: "LVFG distance D_x/d".into(),
            points: pick("lvfg", false),
            mark: Mark::Line,
            color: 1,
        },
        Series {
            label: "LVFG time T_x V/d".into(),
            points: pick("lvfg", true),
            mark: Mark::Dots,
            color: 1,
        },
    ];
    let chart = LineChart {
        title: format!(
            "fig06: efficiency to LVFG's orbit (R + {:.2} m) vs relative heading",
            asb_lvfg(RADIUS_M, SPEED_M_S, DT_S)
        ),
        x_desc: "relative heading rho (rad)".into(),
        y_desc: "efficiency (D_x/d, T_x V/d)".into(),
        series,
        y_range: None,
        legend: Legend::UpperLeft,
    };
    let (tv, lv) = (pick("tvfg", false), pick("lvfg", false));
    let pairs: Vec<(f64, f64)> = tv
        .iter()
        .zip(&lv)
        .map(|(a, b)| (a.1, b.1))
        .filter(|(a, b)| a.is_finite() && b.is_finite())
        .collect();
    let n = pairs.len().max(1) as f64;
    let mean_t = pairs.iter().map(|p| p.0).sum::<f64>() / n;
    let mean_l = pairs.iter().map(|p| p.1).sum::<f64>() / n;
    let mean_ratio = pairs.iter().map(|p| p.1 / p.0).sum::<f64>() / n;
    let note = format!(
        "mean distance efficiency over {} headings: TVFG {mean_t:.3}, LVFG {mean_l:.3}; mean LVFG/TVFG ratio {mean_ratio:.3} (TVFG {:.0} % shorter; paper: about 40 % better)",
        pairs.len(),
        100.0 * (1.0 - mean_t / mean_l)
    );
    Ok(FigureOutput {
        files: vec![
            (
                "fig06.svg".into(),
                render_charts_svg(&[chart], 1, 900, 600)?,
            ),
            ("fig06.csv".into(), csv.finish()),
        ],
        notes: vec![note],
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn sweep_scenarios_validate_and_cover_zero_to_pi() {
        let rhos = rhos_deg();
        assert_eq!(
            (rhos[0], rhos[rhos.len() - 1], rhos.len()),
            (0.0, 180.0, 37)
        );
        for law in ["tvfg", "lvfg"] {
            let text = scenario_toml(law, 90.0);
            assert!(
                standoff_sim::parse_scenario(&text, std::path::Path::new("t.toml")).is_ok(),
                "{text}"
            );
        }
        assert_relative_eq!(
            orbit_tolerance_m(),
            asb_lvfg(30.0, 14.0, 1.0) + 1.0,
            epsilon = 1e-12
        );
    }

    #[test]
    fn tvfg_heading_at_the_target_is_more_efficient_than_lvfg() {
        let (tv, tt) = efficiencies("tvfg", 0.0).unwrap();
        let (lv, _) = efficiencies("lvfg", 0.0).unwrap();
        let (tv, tt, lv) = (tv.unwrap(), tt.unwrap(), lv.unwrap());
        assert!(tv < lv, "TVFG {tv} vs LVFG {lv}");
        // Constant speed, no wind: time and distance efficiency agree.
        assert_relative_eq!(tv, tt, epsilon = 1e-9);
    }
}
