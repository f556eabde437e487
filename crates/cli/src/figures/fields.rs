//! fig02 / fig03: the LVFG (eq. 3-4) and TVFG (eq. 5-7) vector fields, CW and CCW, about a
//! target at the origin with R = 30 m, sampled from `GuidanceLaw::field`.

use glam::DVec2;
use standoff_guidance::{GuidanceLaw, Lvfg, OrbitDirection, Tvfg};

use super::csv::{Cell, Csv};
use super::{Ctx, FigureOutput};
use crate::error::CliError;
use crate::plot::field::{FieldPlot, render_fields_svg};

/// Standoff radius of both field figures (m).
const RADIUS_M: f64 = 30.0;
/// Grid half-width (m) and spacing (m).
const HALF_M: f64 = 90.0;
const STEP_M: f64 = 10.0;

/// Grid points from -HALF_M to HALF_M in both axes.
fn grid() -> Vec<DVec2> {
    let n = (2.0 * HALF_M / STEP_M).round() as i32;
    (0..=n)
        .flat_map(|j| {
            (0..=n).map(move |i| {
                DVec2::new(
                    -HALF_M + f64::from(i) * STEP_M,
                    -HALF_M + f64::from(j) * STEP_M,
                )
            })
        })
        .collect()
}

/// Samples `law` over the grid, one CSV row per point and a plot panel.
fn panel(id: &str, law_name: &str, law: &dyn GuidanceLaw, dir: &str, csv: &mut Csv) -> FieldPlot {
    let arrows: Vec<(DVec2, DVec2)> = grid().into_iter().map(|p| (p, law.field(p))).collect();
    for (p, d) in &arrows {
        csv.row(&[
            Cell::Text(law_name),
            Cell::Text(dir),
            Cell::Num(p.x),
            Cell::Num(p.y),
            Cell::Num(d.x),
            Cell::Num(d.y),
        ]);
    }
    FieldPlot {
        title: format!("{id}: {law_name} {dir}, R = {RADIUS_M} m"),
        arrows,
        arrow_len_m: 0.75 * STEP_M,
        radius_m: law.radius_m(),
    }
}

/// Builds one field figure from a constructor per direction.
fn field_figure(
    id: &str,
    law_name: &str,
    make: fn(f64, OrbitDirection) -> Box<dyn GuidanceLaw>,
) -> Result<FigureOutput, CliError> {
    let mut csv = Csv::new(&["law", "direction", "rel_x_m", "rel_y_m", "dir_x", "dir_y"]);
    let panels: Vec<FieldPlot> = [(OrbitDirection::Cw, "CW"), (OrbitDirection::Ccw, "CCW")]
        .into_iter()
        .map(|(d, name)| panel(id, law_name, make(RADIUS_M, d).as_ref(), name, &mut csv))
        .collect();
    let svg = render_fields_svg(&panels, 620)?;
    Ok(FigureOutput {
        files: vec![
            (format!("{id}.svg"), svg),
            (format!("{id}.csv"), csv.finish()),
        ],
        notes: vec![],
    })
}

/// fig02: LVFG fields (eq. 4 CW, eq. 3 CCW).
pub fn fig02(_: &Ctx) -> Result<FigureOutput, CliError> {
    field_figure("fig02", "LVFG", |r, d| Box::new(Lvfg::new(r, d)))
}

/// fig03: TVFG fields (eq. 5-7); inside the circle TVFG has no tangent and no direction.
pub fn fig03(_: &Ctx) -> Result<FigureOutput, CliError> {
    field_figure("fig03", "TVFG", |r, d| Box::new(Tvfg::new(r, d)))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn grid_is_square_and_covers_the_circle() {
        let g = grid();
        assert_eq!(g.len(), 19 * 19);
        assert!(g.iter().any(|p| p.length() > RADIUS_M) && g.iter().any(|p| p.length() < RADIUS_M));
    }
}
