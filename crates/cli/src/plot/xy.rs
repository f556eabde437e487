//! Line/marker charts of y against x (efficiency curves, Prop. 3 bias, coverage probability).

use plotters::coord::Shift;
use plotters::prelude::*;

use super::{FONT, PlotError, color, plot_err};

/// How a series is drawn.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Mark {
    /// Solid line through the points.
    Line,
    /// Filled circle markers only.
    Dots,
    /// Cross markers only.
    Crosses,
}

/// One series of a line chart.
#[derive(Debug, Clone, PartialEq)]
pub struct Series {
    /// Legend label.
    pub label: String,
    /// (x, y) points; non-finite ones are skipped.
    pub points: Vec<(f64, f64)>,
    /// Line or markers.
    pub mark: Mark,
    /// Colour index into the palette (series sharing a colour belong together).
    pub color: usize,
}

/// A chart of several series with labelled axes.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct LineChart {
    /// Title above the chart.
    pub title: String,
    /// x axis description with unit.
    pub x_desc: String,
    /// y axis description with unit.
    pub y_desc: String,
    /// The series.
    pub series: Vec<Series>,
    /// Fixed y range; `None` fits the data.
    pub y_range: Option<(f64, f64)>,
    /// Where the legend goes (pick a corner the data leave free).
    pub legend: Legend,
}

/// Legend placement inside the plotting area.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Legend {
    /// Upper right corner.
    #[default]
    UpperRight,
    /// Upper left corner.
    UpperLeft,
    /// Middle of the right edge.
    MiddleRight,
}

impl Legend {
    /// The plotters position.
    fn position(self) -> SeriesLabelPosition {
        match self {
            Legend::UpperRight => SeriesLabelPosition::UpperRight,
            Legend::UpperLeft => SeriesLabelPosition::UpperLeft,
            Legend::MiddleRight => SeriesLabelPosition::MiddleRight,
        }
    }
}

impl LineChart {
    /// Data ranges over every finite point (padded 5 %; a flat or empty set gets width 1).
    fn ranges(&self) -> ((f64, f64), (f64, f64)) {
        let pts = self.series.iter().flat_map(|s| s.points.iter());
        let (mut x0, mut x1, mut y0, mut y1) = (
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::INFINITY,
            f64::NEG_INFINITY,
        );
        for &(x, y) in pts.filter(|(x, y)| x.is_finite() && y.is_finite()) {
            x0 = x0.min(x);
            x1 = x1.max(x);
            y0 = y0.min(y);
            y1 = y1.max(y);
        }
        let fix = |lo: f64, hi: f64, pad: f64| {
            if lo.partial_cmp(&hi).is_none_or(|o| o.is_gt()) {
                (0.0, 1.0)
            } else if hi - lo < 1e-12 {
                (lo - 0.5, hi + 0.5)
            } else {
                let d = (hi - lo) * pad;
                (lo - d, hi + d)
            }
        };
        let xr = fix(x0, x1, 0.0);
        let yr = self.y_range.unwrap_or_else(|| fix(y0, y1, 0.05));
        (xr, yr)
    }
}

/// Draws `chart` into `area`.
pub fn draw_chart<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    chart: &LineChart,
) -> Result<(), PlotError> {
    let ((x0, x1), (y0, y1)) = chart.ranges();
    let mut ctx = ChartBuilder::on(area)
        .caption(&chart.title, (FONT, 18))
        .margin(14)
        .x_label_area_size(44)
        .y_label_area_size(62)
        .build_cartesian_2d(x0..x1, y0..y1)
        .map_err(plot_err)?;
    ctx.configure_mesh()
        .x_desc(chart.x_desc.as_str())
        .y_desc(chart.y_desc.as_str())
        .x_label_formatter(&|v| super::fmt_tick(*v))
        .y_label_formatter(&|v| super::fmt_tick(*v))
        .label_style((FONT, 12))
        .axis_desc_style((FONT, 14))
        .light_line_style(RGBColor(235, 235, 235))
        .draw()
        .map_err(plot_err)?;
    for s in &chart.series {
        let c = color(s.color);
        let pts: Vec<(f64, f64)> = s
            .points
            .iter()
            .copied()
            .filter(|(x, y)| x.is_finite() && y.is_finite())
            .collect();
        let anno = match s.mark {
            Mark::Line => ctx
                .draw_series(LineSeries::new(pts, c.stroke_width(2)))
                .map_err(plot_err)?,
            Mark::Dots => ctx
                .draw_series(pts.into_iter().map(|p| Circle::new(p, 4, c.filled())))
                .map_err(plot_err)?,
            Mark::Crosses => ctx
                .draw_series(pts.into_iter().map(|p| Cross::new(p, 5, c.stroke_width(2))))
                .map_err(plot_err)?,
        };
        let anno = anno.label(s.label.clone());
        match s.mark {
            Mark::Line => {
                anno.legend(move |(x, y)| {
                    PathElement::new(vec![(x, y), (x + 18, y)], c.stroke_width(2))
                });
            }
            Mark::Dots => {
                anno.legend(move |(x, y)| Circle::new((x + 9, y), 4, c.filled()));
            }
            Mark::Crosses => {
                anno.legend(move |(x, y)| Cross::new((x + 9, y), 5, c.stroke_width(2)));
            }
        }
    }
    ctx.configure_series_labels()
        .position(chart.legend.position())
        .label_font((FONT, 12))
        .background_style(WHITE.mix(0.85))
        .border_style(RGBColor(150, 150, 150))
        .draw()
        .map_err(plot_err)?;
    Ok(())
}

/// Renders charts side by side (`cols` per row), each `w` x `h` px, into one SVG string.
pub fn render_charts_svg(
    charts: &[LineChart],
    cols: usize,
    w: u32,
    h: u32,
) -> Result<String, PlotError> {
    let cols = cols.clamp(1, charts.len().max(1));
    let rows = charts.len().div_ceil(cols).max(1);
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (w * cols as u32, h * rows as u32))
            .into_drawing_area();
        root.fill(&WHITE).map_err(plot_err)?;
        for (area, chart) in root.split_evenly((rows, cols)).iter().zip(charts) {
            draw_chart(area, chart)?;
        }
        root.present().map_err(plot_err)?;
    }
    Ok(svg)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn chart_svg_has_labels_and_survives_nan() {
        let chart = LineChart {
            title: "bias".into(),
            x_desc: "standoff radius R (m)".into(),
            y_desc: "ASB (m)".into(),
            series: vec![
                Series {
                    label: "line".into(),
                    points: vec![(0.0, 1.0), (1.0, f64::NAN), (2.0, 3.0)],
                    mark: Mark::Line,
                    color: 0,
                },
                Series {
                    label: "sim".into(),
                    points: vec![(1.0, 2.0)],
                    mark: Mark::Dots,
                    color: 0,
                },
            ],
            y_range: None,
            legend: Legend::UpperLeft,
        };
        let svg = render_charts_svg(&[chart], 1, 600, 400).unwrap();
        for t in ["bias", "standoff radius R (m)", "ASB (m)", "line", "sim"] {
            assert!(svg.contains(t), "missing {t}");
        }
        assert!(render_charts_svg(&[LineChart::default()], 1, 300, 200).is_ok());
    }
}
