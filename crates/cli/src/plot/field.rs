//! Vector-field plots (fig02/fig03): unit arrows on a grid with the standoff circle.

use glam::DVec2;
use plotters::coord::Shift;
use plotters::prelude::*;

use super::{Bounds, FONT, PlotError, circle_points, color, equal_aspect_ranges, plot_err};

/// One vector-field panel: arrows at grid points, the standoff circle about the origin.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct FieldPlot {
    /// Panel title.
    pub title: String,
    /// (grid point, direction) pairs in metres; zero directions are drawn as dots.
    pub arrows: Vec<(DVec2, DVec2)>,
    /// Arrow length in metres.
    pub arrow_len_m: f64,
    /// Standoff radius (m) about the origin.
    pub radius_m: f64,
}

/// Draws one field panel into `area` with equal aspect ratio.
pub fn draw_field<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    plot: &FieldPlot,
) -> Result<(), PlotError> {
    let area = area.titled(&plot.title, (FONT, 18)).map_err(plot_err)?;
    let (w, h) = area.dim_in_pixel();
    let mut b = Bounds::new();
    plot.arrows.iter().for_each(|(p, _)| b.add(*p));
    b.add_disc(DVec2::ZERO, plot.radius_m);
    super::legend_headroom(&mut b, 3);
    let (xr, yr) = equal_aspect_ranges(&b, w.saturating_sub(24 + 58), h.saturating_sub(24 + 42));
    let mut chart = ChartBuilder::on(&area)
        .margin(12)
        .x_label_area_size(42)
        .y_label_area_size(58)
        .build_cartesian_2d(xr, yr)
        .map_err(plot_err)?;
    chart
        .configure_mesh()
        .disable_mesh()
        .x_desc("relative east x_r (m)")
        .y_desc("relative north y_r (m)")
        .x_label_formatter(&|v| super::fmt_tick(*v))
        .y_label_formatter(&|v| super::fmt_tick(*v))
        .label_style((FONT, 12))
        .axis_desc_style((FONT, 14))
        .draw()
        .map_err(plot_err)?;
    let c = color(0);
    let len = plot.arrow_len_m;
    chart
        .draw_series(plot.arrows.iter().map(|(p, d)| {
            let d = if d.is_finite() {
                d.normalize_or_zero()
            } else {
                DVec2::ZERO
            };
            let tip = *p + len * d;
            let back = -0.35 * len * d;
            let side = 0.2 * len * d.perp();
            let pts = if d == DVec2::ZERO {
                vec![(p.x, p.y)]
            } else {
                let l = tip + back + side;
                let r = tip + back - side;
                vec![
                    (p.x, p.y),
                    (tip.x, tip.y),
                    (l.x, l.y),
                    (tip.x, tip.y),
                    (r.x, r.y),
                ]
            };
            PathElement::new(pts, c.stroke_width(1))
        }))
        .map_err(plot_err)?
        .label("desired relative velocity direction")
        .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 18, y)], c.stroke_width(1)));
    chart
        .draw_series(LineSeries::new(
            circle_points(DVec2::ZERO, plot.radius_m, 180),
            BLACK.stroke_width(2),
        ))
        .map_err(plot_err)?
        .label(format!("standoff circle R = {} m", plot.radius_m))
        .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 18, y)], BLACK.stroke_width(2)));
    chart
        .draw_series(std::iter::once(Cross::new(
            (0.0, 0.0),
            6,
            BLACK.stroke_width(2),
        )))
        .map_err(plot_err)?
        .label("target")
        .legend(|(x, y)| Cross::new((x + 9, y), 5, BLACK.stroke_width(2)));
    chart
        .configure_series_labels()
        .position(SeriesLabelPosition::UpperRight)
        .label_font((FONT, 12))
        .background_style(WHITE.mix(0.9))
        .border_style(RGBColor(150, 150, 150))
        .draw()
        .map_err(plot_err)?;
    Ok(())
}

/// Renders field panels side by side, each `panel_px` square, into one SVG string.
pub fn render_fields_svg(panels: &[FieldPlot], panel_px: u32) -> Result<String, PlotError> {
    let n = panels.len().max(1);
    let mut svg = String::new();
    {
        let root =
            SVGBackend::with_string(&mut svg, (panel_px * n as u32, panel_px)).into_drawing_area();
        root.fill(&WHITE).map_err(plot_err)?;
        for (area, p) in root.split_evenly((1, n)).iter().zip(panels) {
            draw_field(area, p)?;
        }
        root.present().map_err(plot_err)?;
    }
    Ok(svg)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn field_svg_renders_arrows_and_labels() {
        let p = FieldPlot {
            title: "LVFG CCW".into(),
            arrows: vec![
                (DVec2::new(50.0, 0.0), DVec2::Y),
                (DVec2::ZERO, DVec2::ZERO),
                (DVec2::X, DVec2::NAN),
            ],
            arrow_len_m: 5.0,
            radius_m: 30.0,
        };
        let svg = render_fields_svg(&[p.clone(), p], 500).unwrap();
        assert!(svg.contains("LVFG CCW") && svg.contains("relative east x_r (m)"));
    }
}
