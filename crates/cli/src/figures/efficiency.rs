//! fig06: distance and time efficiency (D_x / d and T_x V / d) against the relative heading
//! rho in [0, pi] for TVFG and LVFG. UAV at (100, 100) m, target at the origin, R = 30 m,
//! V = 14 m/s, turn limit pi/6 rad/s, dt = 1 s.
//!
//! LVFG commanded to R settles on a larger circle, R + asb_lvfg (36.44 m), and approaches
//! it asymptotically; both laws count as arrived within [`TOLERANCE_BAND_M`] of that circle
//! (`r <= R + asb_lvfg + 1 m`). The figure shows two definitions of the comparison:
//!
//! - [`Definition::CommandedRadius`]: both laws commanded to R = 30 m. TVFG then is counted
//!   on its way to its own circle, 7.44 m before it (the README's "LVFG needs 1.52x").
//! - [`Definition::SameOrbit`], the paper's: TVFG commanded to LVFG's settled radius
//!   R + asb_lvfg, so both fly to the same orbit and are counted on arrival there.
//!
//! Each point is a `standoff run` of a generated scenario; the efficiency is the simulator's
//! `efficiency` metric (distance_to_orbit_m / initial distance) with the orbit tolerance set
//! so that "on the orbit" means `r <= R + asb_lvfg + 1 m`.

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

/// Which comparison a point belongs to.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Definition {
    /// Both laws commanded to R; arrival within the band of LVFG's settled orbit.
    CommandedRadius,
    /// TVFG commanded to LVFG's settled radius R + asb_lvfg, LVFG to R; both counted on
    /// arrival within the band of that orbit (the paper's comparison).
    SameOrbit,
}

/// LVFG's settled orbit radius R + asb_lvfg (m).
pub fn settled_radius_m() -> f64 {
    RADIUS_M + asb_lvfg(RADIUS_M, SPEED_M_S, DT_S)
}

/// The orbit tolerance that makes "reached" mean `r <= R + asb_lvfg + band` (m).
pub fn orbit_tolerance_m() -> f64 {
    asb_lvfg(RADIUS_M, SPEED_M_S, DT_S) + TOLERANCE_BAND_M
}

/// The commanded radius and orbit tolerance (m) of `law` under `definition`: arrival always
/// means `r <= R + asb_lvfg + band`.
pub fn radius_and_tolerance_m(law: &str, definition: Definition) -> (f64, f64) {
    match (definition, law) {
        (Definition::SameOrbit, "tvfg") => (settled_radius_m(), TOLERANCE_BAND_M),
        _ => (RADIUS_M, orbit_tolerance_m()),
    }
}

/// The scenario of one point.
pub fn scenario_toml(law: &str, rho_deg: f64, definition: Definition) -> String {
    let (radius_m, tol) = radius_and_tolerance_m(law, definition);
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
standoff_radius_m = {radius_m}
direction = "ccw"
fov_radius_m = 100.0
[target]
model = "stationary"
position_m = [0.0, 0.0]
[metrics]
steady_state_from_s = 100.0
orbit_tolerance_m = {tol}
"#
    )
}

/// (distance efficiency D_x / d, time efficiency T_x V / d) of one point; `None` when the
/// orbit was not reached.
pub fn efficiencies(
    law: &str,
    rho_deg: f64,
    definition: Definition,
) -> Result<(Option<f64>, Option<f64>), CliError> {
    let (_, result) = run_text(&scenario_toml(law, rho_deg, definition), "fig06 sweep")?;
    let s = summary(&result)?;
    let d0 = 100.0f64.hypot(100.0);
    let time_eff = metric(&s, 0, "time_to_orbit_s").map(|t| t * SPEED_M_S / d0);
    Ok((metric(&s, 0, "efficiency"), time_eff))
}

/// The mean distance efficiencies of TVFG and LVFG over the headings where both arrived,
/// and the mean of their ratio LVFG / TVFG: `(n, mean_tvfg, mean_lvfg, mean_ratio)`.
fn means(tvfg: &[(f64, f64)], lvfg: &[(f64, f64)]) -> (usize, f64, f64, f64) {
    let pairs: Vec<(f64, f64)> = tvfg
        .iter()
        .zip(lvfg)
        .map(|(a, b)| (a.1, b.1))
        .filter(|(a, b)| a.is_finite() && b.is_finite())
        .collect();
    let n = pairs.len().max(1) as f64;
    let mean_t = pairs.iter().map(|p| p.0).sum::<f64>() / n;
    let mean_l = pairs.iter().map(|p| p.1).sum::<f64>() / n;
    let mean_ratio = pairs.iter().map(|p| p.1 / p.0).sum::<f64>() / n;
    (pairs.len(), mean_t, mean_l, mean_ratio)
}

/// fig06 data and plot; notes the mean efficiency ratio LVFG / TVFG of both definitions.
pub fn fig06(_: &Ctx) -> Result<FigureOutput, CliError> {
    let rhos = rhos_deg();
    let jobs: Vec<(&str, f64)> = ["tvfg", "lvfg"]
        .into_iter()
        .flat_map(|l| rhos.iter().map(move |&r| (l, r)))
        .collect();
    // LVFG is commanded to R under both definitions: one run serves both.
    let effs: Vec<[(Option<f64>, Option<f64>); 2]> = jobs
        .par_iter()
        .map(|&(law, rho)| {
            let commanded = efficiencies(law, rho, Definition::CommandedRadius)?;
            let same = if law == "tvfg" {
                efficiencies(law, rho, Definition::SameOrbit)?
            } else {
                commanded
            };
            Ok([commanded, same])
        })
        .collect::<Result<_, CliError>>()?;
    let mut csv = Csv::new(&[
        "law",
        "rho_deg",
        "rho_rad",
        "distance_efficiency",
        "time_efficiency",
        "distance_efficiency_same_orbit",
        "time_efficiency_same_orbit",
    ]);
    for (&(law, rho), [(de, te), (ds, ts)]) in jobs.iter().zip(&effs) {
        csv.row(&[
            Cell::Text(law),
            Cell::Num(rho),
            Cell::Num(rho.to_radians()),
            Cell::Num(de.unwrap_or(f64::NAN)),
            Cell::Num(te.unwrap_or(f64::NAN)),
            Cell::Num(ds.unwrap_or(f64::NAN)),
            Cell::Num(ts.unwrap_or(f64::NAN)),
        ]);
    }
    let pick = |law: &str, definition: Definition, time: bool| -> Vec<(f64, f64)> {
        let d = usize::from(definition == Definition::SameOrbit);
        jobs.iter()
            .zip(&effs)
            .filter(|((l, _), _)| *l == law)
            .map(|((_, r), e)| {
                let (de, te) = e[d];
                (
                    r.to_radians(),
                    if time { te } else { de }.unwrap_or(f64::NAN),
                )
            })
            .collect()
    };
    let settled = settled_radius_m();
    let series = vec![
        Series {
            label: format!("TVFG to R = {RADIUS_M} m, distance D_x/d"),
            points: pick("tvfg", Definition::CommandedRadius, false),
            mark: Mark::Line,
            color: 0,
        },
        Series {
            label: format!("TVFG to R = {RADIUS_M} m, time T_x V/d"),
            points: pick("tvfg", Definition::CommandedRadius, true),
            mark: Mark::Dots,
            color: 0,
        },
        Series {
            label: format!("TVFG to R' = {settled:.2} m (same orbit), distance D_x/d"),
            points: pick("tvfg", Definition::SameOrbit, false),
            mark: Mark::Line,
            color: 2,
        },
        Series {
            label: "LVFG distance D_x/d".into(),
            points: pick("lvfg", Definition::CommandedRadius, false),
            mark: Mark::Line,
            color: 1,
        },
        Series {
            label: "LVFG time T_x V/d".into(),
            points: pick("lvfg", Definition::CommandedRadius, true),
            mark: Mark::Dots,
            color: 1,
        },
    ];
    let chart = LineChart {
        title: format!(
            "fig06: efficiency to LVFG's orbit R' = R + {:.2} m vs relative heading",
            asb_lvfg(RADIUS_M, SPEED_M_S, DT_S)
        ),
        x_desc: "relative heading rho (rad)".into(),
        y_desc: "efficiency (D_x/d, T_x V/d)".into(),
        series,
        y_range: None,
        legend: Legend::UpperLeft,
    };
    let lvfg = pick("lvfg", Definition::CommandedRadius, false);
    let note = |definition: Definition, what: &str| {
        let (n, mean_t, mean_l, ratio) = means(&pick("tvfg", definition, false), &lvfg);
        format!(
            "{what}: mean distance efficiency over {n} headings: TVFG {mean_t:.3}, LVFG \
             {mean_l:.3}; mean LVFG/TVFG ratio {ratio:.3} (LVFG {:.0} % longer, TVFG {:.0} % \
             shorter)",
            100.0 * (ratio - 1.0),
            100.0 * (1.0 - mean_t / mean_l)
        )
    };
    let notes = vec![
        note(
            Definition::CommandedRadius,
            &format!("(a) TVFG commanded to R = {RADIUS_M} m"),
        ),
        note(
            Definition::SameOrbit,
            &format!(
                "(b) same orbit, TVFG commanded to R' = {settled:.2} m (the paper's \
                 comparison: \"about 40 % better\")"
            ),
        ),
    ];
    Ok(FigureOutput {
        files: vec![
            (
                "fig06.svg".into(),
                render_charts_svg(&[chart], 1, 900, 600)?,
            ),
            ("fig06.csv".into(), csv.finish()),
        ],
        notes,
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
            for definition in [Definition::CommandedRadius, Definition::SameOrbit] {
                let text = scenario_toml(law, 90.0, definition);
                assert!(
                    standoff_sim::parse_scenario(&text, std::path::Path::new("t.toml")).is_ok(),
                    "{text}"
                );
            }
        }
        // Both definitions count arrival at the same radius, R + asb_lvfg + band.
        for definition in [Definition::CommandedRadius, Definition::SameOrbit] {
            for law in ["tvfg", "lvfg"] {
                let (r, tol) = radius_and_tolerance_m(law, definition);
                assert_relative_eq!(r + tol, settled_radius_m() + 1.0, epsilon = 1e-12);
            }
        }
        assert_relative_eq!(
            orbit_tolerance_m(),
            asb_lvfg(30.0, 14.0, 1.0) + 1.0,
            epsilon = 1e-12
        );
    }

    #[test]
    fn tvfg_heading_at_the_target_is_more_efficient_than_lvfg() {
        let (tv, tt) = efficiencies("tvfg", 0.0, Definition::CommandedRadius).unwrap();
        let (lv, _) = efficiencies("lvfg", 0.0, Definition::CommandedRadius).unwrap();
        let (tv, tt, lv) = (tv.unwrap(), tt.unwrap(), lv.unwrap());
        assert!(tv < lv, "TVFG {tv} vs LVFG {lv}");
        // Constant speed, no wind: time and distance efficiency agree.
        assert_relative_eq!(tv, tt, epsilon = 1e-9);
        // Flying to the larger circle, TVFG arrives there sooner than on its way to R.
        let (same, _) = efficiencies("tvfg", 0.0, Definition::SameOrbit).unwrap();
        assert!(same.unwrap() < lv, "TVFG same orbit {same:?} vs LVFG {lv}");
    }
}
