//! fig08: the coverage probability of Prop. 4 (eq. 13-16) against the UAV-target distance
//! for a few (FOV radius, uncertainty radius) pairs, with independent Monte Carlo points.

use rand::{Rng, SeedableRng};
use rand_pcg::Pcg64;
use rayon::prelude::*;
use standoff_predict::coverage_probability;

use super::csv::{Cell, Csv};
use super::{Ctx, FigureOutput};
use crate::error::CliError;
use crate::plot::xy::{Legend, LineChart, Mark, Series, render_charts_svg};

/// (FOV radius R_c, target uncertainty radius R_t) pairs in metres: both orderings and equal.
pub const PAIRS_M: [(f64, f64); 3] = [(40.0, 20.0), (30.0, 30.0), (20.0, 40.0)];
/// Monte Carlo samples per point.
pub const MC_SAMPLES: usize = 20_000;

/// Monte Carlo estimate of the share of a uniform disc of radius `rt` at distance `d` from
/// the FOV centre that lies inside the FOV disc of radius `rc` (seeded per point).
pub fn monte_carlo(rc: f64, rt: f64, d: f64, seed: u64) -> f64 {
    let mut rng = Pcg64::seed_from_u64(seed);
    let mut hits = 0usize;
    for _ in 0..MC_SAMPLES {
        let r = rt * rng.random::<f64>().sqrt();
        let a = std::f64::consts::TAU * rng.random::<f64>();
        let (x, y) = (d + r * a.cos(), r * a.sin());
        if x * x + y * y <= rc * rc {
            hits += 1;
        }
    }
    hits as f64 / MC_SAMPLES as f64
}

/// fig08 data and plot.
pub fn fig08(_: &Ctx) -> Result<FigureOutput, CliError> {
    let mut csv = Csv::new(&[
        "fov_radius_m",
        "uncertainty_radius_m",
        "distance_m",
        "kind",
        "probability",
    ]);
    let mut series = Vec::new();
    for (k, &(rc, rt)) in PAIRS_M.iter().enumerate() {
        let d_max = 1.1 * (rc + rt);
        let line: Vec<(f64, f64)> = (0..=220)
            .map(|i| {
                let d = d_max * f64::from(i) / 220.0;
                (d, coverage_probability(rc, rt, d))
            })
            .collect();
        let mc: Vec<(f64, f64)> = (0..=22u32)
            .into_par_iter()
            .map(|i| {
                let d = d_max * f64::from(i) / 22.0;
                (
                    d,
                    monte_carlo(rc, rt, d, 0x5eed_0800 + 1000 * k as u64 + u64::from(i)),
                )
            })
            .collect();
        for (d, p) in &line {
            csv.row(&[
                Cell::Num(rc),
                Cell::Num(rt),
                Cell::Num(*d),
                Cell::Text("prop4"),
                Cell::Num(*p),
            ]);
        }
        for (d, p) in &mc {
            csv.row(&[
                Cell::Num(rc),
                Cell::Num(rt),
                Cell::Num(*d),
                Cell::Text("monte_carlo"),
                Cell::Num(*p),
            ]);
        }
        series.push(Series {
            label: format!("Prop. 4, R_c = {rc} m, R_t = {rt} m"),
            points: line,
            mark: Mark::Line,
            color: k,
        });
        series.push(Series {
            label: format!("Monte Carlo ({MC_SAMPLES} samples)"),
            points: mc,
            mark: Mark::Crosses,
            color: k,
        });
    }
    let chart = LineChart {
        title: "fig08: coverage probability vs UAV-target distance (Prop. 4)".into(),
        x_desc: "distance d_0 between FOV centre and target (m)".into(),
        y_desc: "coverage probability".into(),
        series,
        y_range: Some((0.0, 1.3)),
        legend: Legend::UpperRight,
    };
    Ok(FigureOutput {
        files: vec![
            (
                "fig08.svg".into(),
                render_charts_svg(&[chart], 1, 900, 600)?,
            ),
            ("fig08.csv".into(), csv.finish()),
        ],
        notes: vec![],
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_abs_diff_eq;

    #[test]
    fn monte_carlo_edges() {
        assert_abs_diff_eq!(monte_carlo(40.0, 20.0, 0.0, 1), 1.0, epsilon = 1e-12);
        assert_abs_diff_eq!(monte_carlo(40.0, 20.0, 61.0, 1), 0.0, epsilon = 1e-12);
        // Concentric, R_c < R_t: area ratio (20/40)^2 = 0.25, within 4 standard errors.
        let se = (0.25f64 * 0.75 / MC_SAMPLES as f64).sqrt();
        assert_abs_diff_eq!(monte_carlo(20.0, 40.0, 0.0, 7), 0.25, epsilon = 4.0 * se);
    }

    #[test]
    fn monte_carlo_is_seeded() {
        assert_eq!(
            monte_carlo(30.0, 30.0, 20.0, 3),
            monte_carlo(30.0, 30.0, 20.0, 3)
        );
    }
}
