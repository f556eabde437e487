//! Heat maps (the `baselines` figure): a grid of coloured cells with a number in each,
//! row and column labels, and a colour key.

use plotters::prelude::*;

use super::{FONT, PlotError, plot_err};

/// One heat map: `values[row][col]` sets the colour (on a log scale from 1 to `max`),
/// `texts[row][col]` is written in the cell.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct HeatMap {
    /// Title (top).
    pub title: String,
    /// Row labels (left), top to bottom.
    pub rows: Vec<String>,
    /// Column labels (top), left to right.
    pub cols: Vec<String>,
    /// Colour values, at least 1 where finite (NaN: grey).
    pub values: Vec<Vec<f64>>,
    /// Cell texts.
    pub texts: Vec<Vec<String>>,
    /// The value of the reddest colour (values above it are as red).
    pub max: f64,
    /// What the colours mean (under the key).
    pub key: String,
    /// Rows after which a separating line is drawn.
    pub separators: Vec<usize>,
}

/// Colour of `value`: green at 1, yellow at `sqrt(max)`, red at `max` and above (log
/// scale); grey for NaN.
pub fn heat_color(value: f64, max: f64) -> RGBColor {
    if !value.is_finite() {
        return RGBColor(200, 200, 200);
    }
    let t = if max > 1.0 {
        (value.max(1.0).ln() / max.ln()).clamp(0.0, 1.0)
    } else {
        0.0
    };
    let mix = |a: (u8, u8, u8), b: (u8, u8, u8), s: f64| {
        let f = |x: u8, y: u8| (f64::from(x) + s * (f64::from(y) - f64::from(x))).round() as u8;
        RGBColor(f(a.0, b.0), f(a.1, b.1), f(a.2, b.2))
    };
    let (green, yellow, red) = ((120, 198, 121), (255, 230, 120), (222, 85, 70));
    if t < 0.5 {
        mix(green, yellow, 2.0 * t)
    } else {
        mix(yellow, red, 2.0 * t - 1.0)
    }
}

/// The heat map as an SVG document.
pub fn render_heat_svg(map: &HeatMap) -> Result<String, PlotError> {
    let (label_w, cell_w, cell_h, top, bottom) = (190i32, 150i32, 20i32, 90i32, 70i32);
    let n_rows = i32::try_from(map.rows.len()).map_err(plot_err)?;
    let n_cols = i32::try_from(map.cols.len()).map_err(plot_err)?;
    let width = u32::try_from(label_w + n_cols * cell_w + 20).map_err(plot_err)?;
    let height = u32::try_from(top + n_rows * cell_h + bottom).map_err(plot_err)?;
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (width, height)).into_drawing_area();
        root.fill(&WHITE).map_err(plot_err)?;
        let text = |size: u32| TextStyle::from((FONT, size)).color(&BLACK);
        root.draw_text(&map.title, &text(16), (10, 10))
            .map_err(plot_err)?;
        for (c, label) in map.cols.iter().enumerate() {
            let x = label_w + i32::try_from(c).map_err(plot_err)? * cell_w + 4;
            root.draw_text(label, &text(11), (x, top - 18))
                .map_err(plot_err)?;
        }
        for (r, label) in map.rows.iter().enumerate() {
            let y = top + i32::try_from(r).map_err(plot_err)? * cell_h;
            root.draw_text(label, &text(11), (6, y + 5))
                .map_err(plot_err)?;
            for c in 0..map.cols.len() {
                let x = label_w + i32::try_from(c).map_err(plot_err)? * cell_w;
                let v = map.values[r].get(c).copied().unwrap_or(f64::NAN);
                root.draw(&Rectangle::new(
                    [(x, y), (x + cell_w - 1, y + cell_h - 1)],
                    heat_color(v, map.max).filled(),
                ))
                .map_err(plot_err)?;
                if let Some(t) = map.texts[r].get(c) {
                    root.draw_text(t, &text(11), (x + 6, y + 5))
                        .map_err(plot_err)?;
                }
            }
            if map.separators.contains(&(r + 1)) {
                let y = y + cell_h - 1;
                root.draw(&PathElement::new(
                    vec![(0, y), (label_w + n_cols * cell_w, y)],
                    BLACK.stroke_width(1),
                ))
                .map_err(plot_err)?;
            }
        }
        // Colour key: 1, sqrt(max), max.
        let y = top + n_rows * cell_h + 16;
        for (k, v) in [1.0, map.max.sqrt(), map.max].into_iter().enumerate() {
            let x = label_w + i32::try_from(k).map_err(plot_err)? * cell_w;
            root.draw(&Rectangle::new(
                [(x, y), (x + 30, y + 14)],
                heat_color(v, map.max).filled(),
            ))
            .map_err(plot_err)?;
            let label = if k == 2 {
                format!(">= {v:.0} x")
            } else {
                format!("{v:.2} x")
            };
            root.draw_text(&label, &text(11), (x + 36, y + 2))
                .map_err(plot_err)?;
        }
        root.draw_text(&map.key, &text(11), (6, y + 26))
            .map_err(plot_err)?;
        root.present().map_err(plot_err)?;
    }
    Ok(svg)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn colours_run_green_yellow_red_and_grey_for_nan() {
        assert_eq!(heat_color(1.0, 10.0), RGBColor(120, 198, 121));
        assert_eq!(heat_color(0.5, 10.0), RGBColor(120, 198, 121));
        assert_eq!(heat_color(10f64.sqrt(), 10.0), RGBColor(255, 230, 120));
        assert_eq!(heat_color(50.0, 10.0), RGBColor(222, 85, 70));
        assert_eq!(heat_color(f64::NAN, 10.0), RGBColor(200, 200, 200));
    }
}
