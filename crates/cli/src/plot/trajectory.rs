//! Trajectory plots: UAV and target paths, standoff circles, roads and obstacles, in metres
//! with equal aspect ratio (one or several panels per SVG).

use glam::DVec2;
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use standoff_sim::{PlotData, UavPath};

use super::labels::law_key_label;
use super::{Bounds, FONT, PlotError, circle_points, color, equal_aspect_ranges, plot_err};

/// One trajectory panel: a run's plot data (paths, circles, roads, obstacles, straight from
/// [`standoff_sim::PlotData`]) under a title.
#[derive(Debug, Clone, Copy)]
pub struct Panel<'a> {
    /// Panel title.
    pub title: &'a str,
    /// What the panel shows.
    pub data: &'a PlotData,
}

impl Panel<'_> {
    /// Box holding everything drawn (roads only where they are near the flight, so a large
    /// map does not shrink the tracks to a dot).
    pub fn bounds(&self) -> Bounds {
        let d = self.data;
        let mut b = Bounds::new();
        for u in &d.uav_paths {
            u.points.iter().for_each(|p| b.add(*p));
            u.estimate_points.iter().for_each(|p| b.add(*p));
            if let Some(end) = d.target_path.last() {
                b.add_disc(*end, u.standoff_circle.radius);
            }
        }
        d.target_path.iter().for_each(|p| b.add(*p));
        for o in &d.obstacles {
            o.outline.iter().for_each(|p| b.add(*p));
            b.add_disc(o.bounding_circle.center, o.bounding_circle.radius);
        }
        if b.is_empty() {
            for (a, c) in &d.roads {
                b.add(*a);
                b.add(*c);
            }
        }
        super::legend_headroom(&mut b, 2 + d.uav_paths.len());
        b
    }
}

/// A UAV's legend label: its name and the paper's name of its law, e.g. `uav0 (T+LVFG)`.
fn uav_label(u: &UavPath) -> String {
    format!("{} ({})", u.name, law_key_label(&u.law))
}

/// The finite points of `path` as plotters coordinates (non-finite samples are skipped).
fn finite_xy(path: &[DVec2]) -> Vec<(f64, f64)> {
    path.iter()
        .filter(|p| p.is_finite())
        .map(|p| (p.x, p.y))
        .collect()
}

/// Pixel sizes of a panel's frame.
const MARGIN_PX: u32 = 12;
const X_LABEL_PX: u32 = 42;
const Y_LABEL_PX: u32 = 58;

/// Draws one trajectory panel into `area` (title, axes in metres with equal aspect ratio,
/// paths, start markers, final standoff circles, legend). Empty paths draw an empty frame.
pub fn draw_panel<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    panel: &Panel<'_>,
) -> Result<(), PlotError> {
    let area = area.titled(panel.title, (FONT, 18)).map_err(plot_err)?;
    let (w, h) = area.dim_in_pixel();
    let px_w = w.saturating_sub(2 * MARGIN_PX + Y_LABEL_PX);
    let px_h = h.saturating_sub(2 * MARGIN_PX + X_LABEL_PX);
    let (xr, yr) = equal_aspect_ranges(&panel.bounds(), px_w, px_h);
    let plot = panel.data;
    let (x_lo, x_hi) = (xr.start, xr.end);
    let (y_lo, y_hi) = (yr.start, yr.end);
    let mut chart = ChartBuilder::on(&area)
        .margin(MARGIN_PX)
        .x_label_area_size(X_LABEL_PX)
        .y_label_area_size(Y_LABEL_PX)
        .build_cartesian_2d(xr, yr)
        .map_err(plot_err)?;
    chart
        .configure_mesh()
        .x_desc("east x (m)")
        .y_desc("north y (m)")
        .x_label_formatter(&|v| super::fmt_tick(*v))
        .y_label_formatter(&|v| super::fmt_tick(*v))
        .label_style((FONT, 12))
        .axis_desc_style((FONT, 14))
        .light_line_style(RGBColor(235, 235, 235))
        .draw()
        .map_err(plot_err)?;

    let inside = |p: &DVec2| p.x >= x_lo && p.x <= x_hi && p.y >= y_lo && p.y <= y_hi;
    let grey = RGBColor(190, 190, 190);
    let roads: Vec<_> = plot
        .roads
        .iter()
        .filter(|(a, b)| inside(a) || inside(b))
        .map(|(a, b)| PathElement::new(vec![(a.x, a.y), (b.x, b.y)], grey.stroke_width(2)))
        .collect();
    if !roads.is_empty() {
        chart
            .draw_series(roads)
            .map_err(plot_err)?
            .label("road")
            .legend(move |(x, y)| {
                PathElement::new(vec![(x, y), (x + 18, y)], grey.stroke_width(2))
            });
    }
    if !plot.obstacles.is_empty() {
        let fill = RGBColor(120, 120, 120).mix(0.35);
        let edge = RGBColor(90, 90, 90);
        chart
            .draw_series(
                plot.obstacles
                    .iter()
                    .map(|o| Polygon::new(finite_xy(&o.outline), fill.filled())),
            )
            .map_err(plot_err)?
            .label("obstacle")
            .legend(move |(x, y)| Rectangle::new([(x, y - 5), (x + 18, y + 5)], fill.filled()));
        for (k, o) in plot.obstacles.iter().enumerate() {
            let (c, r) = (o.bounding_circle.center, o.bounding_circle.radius);
            if !(c.is_finite() && r.is_finite() && r > 0.0) {
                continue;
            }
            let series = chart
                .draw_series(DashedLineSeries::new(
                    circle_points(c, r, 120),
                    4,
                    4,
                    edge.stroke_width(1),
                ))
                .map_err(plot_err)?;
            if k == 0 {
                series
                    .label("obstacle bounding circle")
                    .legend(move |(x, y)| {
                        EmptyElement::at((x, y))
                            + PathElement::new(vec![(0, 0), (5, 0)], edge.stroke_width(1))
                            + PathElement::new(vec![(9, 0), (14, 0)], edge.stroke_width(1))
                    });
            }
            if o.appears_at_s > 0.0 && o.appears_at_s.is_finite() {
                chart
                    .draw_series(std::iter::once(Text::new(
                        format!("appears at {} s", super::fmt_tick(o.appears_at_s)),
                        (c.x, c.y),
                        (FONT, 12)
                            .into_font()
                            .color(&edge)
                            .pos(Pos::new(HPos::Center, VPos::Center)),
                    )))
                    .map_err(plot_err)?;
            }
        }
    }
    if !plot.target_path.is_empty() {
        chart
            .draw_series(LineSeries::new(
                finite_xy(&plot.target_path),
                BLACK.stroke_width(2),
            ))
            .map_err(plot_err)?
            .label("target")
            .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 18, y)], BLACK.stroke_width(2)));
        if let Some(s) = plot.target_path.first().filter(|p| p.is_finite()) {
            chart
                .draw_series(std::iter::once(Cross::new(
                    (s.x, s.y),
                    6,
                    BLACK.stroke_width(2),
                )))
                .map_err(plot_err)?;
        }
    }
    for (i, u) in plot.uav_paths.iter().enumerate() {
        let c = color(i);
        let label = uav_label(u);
        chart
            .draw_series(LineSeries::new(finite_xy(&u.points), c.stroke_width(2)))
            .map_err(plot_err)?
            .label(label.clone())
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 18, y)], c.stroke_width(2)));
        if let Some(s) = u.points.first().filter(|p| p.is_finite()) {
            chart
                .draw_series(std::iter::once(Circle::new((s.x, s.y), 5, c.filled())))
                .map_err(plot_err)?;
        }
        if !u.estimate_points.is_empty() {
            let est = c.mix(0.8);
            chart
                .draw_series(DashedLineSeries::new(
                    finite_xy(&u.estimate_points),
                    4,
                    3,
                    est.stroke_width(1),
                ))
                .map_err(plot_err)?
                .label(format!("target estimate of {label}"))
                .legend(move |(x, y)| {
                    EmptyElement::at((x, y))
                        + PathElement::new(vec![(0, 0), (5, 0)], est.stroke_width(1))
                        + PathElement::new(vec![(9, 0), (14, 0)], est.stroke_width(1))
                });
        }
    }
    // Standoff circles about the target's final position, one per distinct radius.
    if let Some(end) = plot.target_path.last().filter(|p| p.is_finite()) {
        let mut radii: Vec<f64> = plot
            .uav_paths
            .iter()
            .map(|u| u.standoff_circle.radius)
            .filter(|r| r.is_finite() && *r > 0.0)
            .collect();
        radii.sort_by(f64::total_cmp);
        radii.dedup();
        for (k, r) in radii.iter().enumerate() {
            let series = chart
                .draw_series(DashedLineSeries::new(
                    circle_points(*end, *r, 180),
                    6,
                    4,
                    BLACK.stroke_width(1),
                ))
                .map_err(plot_err)?;
            if k == 0 {
                series.label("standoff circle (at end)").legend(|(x, y)| {
                    EmptyElement::at((x, y))
                        + PathElement::new(vec![(0, 0), (6, 0)], BLACK.stroke_width(1))
                        + PathElement::new(vec![(10, 0), (16, 0)], BLACK.stroke_width(1))
                });
            }
        }
    }
    chart
        .configure_series_labels()
        .position(SeriesLabelPosition::UpperRight)
        .label_font((FONT, 12))
        .background_style(WHITE.mix(0.85))
        .border_style(RGBColor(150, 150, 150))
        .draw()
        .map_err(plot_err)?;
    Ok(())
}

/// Height (px) of panels `panel_px` wide: square for square-ish data, lower for wide data
/// (the median width/height ratio of the panels' boxes, clamped to [1, 2.5], plus room for
/// the title and the x axis), so long tracks are not drawn as a thin line in a square.
pub fn panel_height_px(panels: &[Panel<'_>], panel_px: u32) -> u32 {
    let mut ratios: Vec<f64> = panels
        .iter()
        .map(|p| p.bounds())
        .filter(|b| !b.is_empty())
        .map(|b| {
            let span = (b.max - b.min).max(DVec2::splat(1.0));
            span.x / span.y
        })
        .collect();
    ratios.sort_by(f64::total_cmp);
    let ratio = ratios
        .get(ratios.len() / 2)
        .copied()
        .unwrap_or(1.0)
        .clamp(1.0, 2.5);
    let overhead = 2 * MARGIN_PX + X_LABEL_PX + 30;
    let plot_w = f64::from(panel_px.saturating_sub(2 * MARGIN_PX + Y_LABEL_PX));
    ((plot_w / ratio) as u32 + overhead).min(panel_px)
}

/// Renders panels into one SVG string laid out on a grid of `cols` columns, each panel
/// `panel_px` pixels wide and [`panel_height_px`] high. An empty panel list gives a blank SVG of one panel.
pub fn render_panels_svg(
    panels: &[Panel<'_>],
    cols: usize,
    panel_px: u32,
) -> Result<String, PlotError> {
    let cols = cols.clamp(1, panels.len().max(1));
    let rows = panels.len().div_ceil(cols).max(1);
    let panel_h = panel_height_px(panels, panel_px);
    let size = (panel_px * cols as u32, panel_h * rows as u32);
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, size).into_drawing_area();
        root.fill(&WHITE).map_err(plot_err)?;
        let areas = root.split_evenly((rows, cols));
        for (area, panel) in areas.iter().zip(panels) {
            draw_panel(area, panel)?;
        }
        root.present().map_err(plot_err)?;
    }
    Ok(svg)
}

/// Renders one trajectory panel as a 900 x 900 px SVG string (what `run --out` writes).
pub fn render_svg(panel: &Panel<'_>) -> Result<String, PlotError> {
    render_panels_svg(std::slice::from_ref(panel), 1, 900)
}

#[cfg(test)]
mod tests {
    use super::*;
    use standoff_geometry::Circle;
    use standoff_sim::ObstacleOutline;

    fn sample() -> PlotData {
        let mut d = PlotData::default();
        d.uav_paths = vec![UavPath::new(
            "uav0",
            "lvfg",
            vec![DVec2::new(100.0, 100.0), DVec2::new(50.0, 60.0)],
            Circle::new(DVec2::new(1.0, 0.0), 30.0),
            60.0,
            vec![DVec2::new(1.0, 1.0), DVec2::new(2.0, 0.0)],
        )];
        d.target_path = vec![DVec2::ZERO, DVec2::new(1.0, 0.0)];
        d
    }

    fn svg(data: &PlotData) -> String {
        render_svg(&Panel {
            title: "test",
            data,
        })
        .unwrap()
    }

    #[test]
    fn svg_has_title_axes_legend_and_circle() {
        let svg = svg(&sample());
        assert!(svg.starts_with("<svg"));
        for text in [
            "test",
            "east x (m)",
            "north y (m)",
            "uav0 (LVFG)",
            "target",
            "standoff circle",
            "target estimate of uav0 (LVFG)",
        ] {
            assert!(svg.contains(text), "missing {text}");
        }
    }

    #[test]
    fn plot_area_pixels_match_the_equal_aspect_assumption() {
        let mut svg = String::new();
        let root = SVGBackend::with_string(&mut svg, (900, 700)).into_drawing_area();
        let area = root.titled("t", (FONT, 18)).unwrap();
        let (w, h) = area.dim_in_pixel();
        let chart = ChartBuilder::on(&area)
            .margin(MARGIN_PX)
            .x_label_area_size(X_LABEL_PX)
            .y_label_area_size(Y_LABEL_PX)
            .build_cartesian_2d(0.0..1.0, 0.0..1.0)
            .unwrap();
        let (pw, ph) = chart.plotting_area().dim_in_pixel();
        assert_eq!(
            (pw, ph),
            (
                w - 2 * MARGIN_PX - Y_LABEL_PX,
                h - 2 * MARGIN_PX - X_LABEL_PX
            )
        );
    }

    #[test]
    fn obstacles_draw_outline_circle_and_appearance_time() {
        let mut p = sample();
        p.obstacles = vec![
            ObstacleOutline::new(
                vec![
                    DVec2::new(40.0, 40.0),
                    DVec2::new(60.0, 40.0),
                    DVec2::new(50.0, 60.0),
                ],
                Circle::new(DVec2::new(50.0, 46.0), 14.0),
                60.0,
            ),
            ObstacleOutline::new(vec![], Circle::new(DVec2::ZERO, f64::NAN), 0.0),
        ];
        let svg = svg(&p);
        assert!(svg.contains("obstacle bounding circle") && svg.contains("appears at 60 s"));
    }

    #[test]
    fn empty_and_nan_input_still_renders() {
        let mut p = sample();
        p.uav_paths[0].points.push(DVec2::new(f64::NAN, 1.0));
        p.uav_paths[0].standoff_circle.radius = f64::NAN;
        let _ = svg(&p);
        let _ = svg(&PlotData::default());
        assert!(render_panels_svg(&[], 2, 300).is_ok());
    }

    #[test]
    fn wide_data_gets_lower_panels() {
        let mut wide = sample();
        wide.uav_paths[0].points = vec![DVec2::ZERO, DVec2::new(3000.0, 10.0)];
        let plain = sample();
        let panel = |data| Panel { title: "t", data };
        assert_eq!(panel_height_px(&[panel(&plain)], 600), 600);
        let h = panel_height_px(&[panel(&wide)], 600);
        assert!(h < 400 && h > 200, "{h}");
        assert_eq!(panel_height_px(&[], 600), 600);
    }

    #[test]
    fn rendering_is_deterministic() {
        assert_eq!(svg(&sample()), svg(&sample()));
    }
}
