//! SVG plotting with plotters (SVG backend only, no system fonts): shared helpers.
//!
//! Text goes into the SVG as `<text>` elements; plotters' built-in "naive" font metrics
//! (no `ttf` feature) estimate label sizes, so nothing here needs fontconfig or freetype.

pub mod field;
pub mod heat;
pub mod labels;
pub mod trajectory;
pub mod xy;

use std::fmt;
use std::ops::Range;

use glam::DVec2;
use plotters::style::RGBColor;

/// Failure while drawing a figure (a plotters backend error, as text).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct PlotError(pub String);

impl fmt::Display for PlotError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "plotting failed: {}", self.0)
    }
}

impl std::error::Error for PlotError {}

/// Maps any displayable plotters error into a [`PlotError`].
pub fn plot_err<E: fmt::Display>(e: E) -> PlotError {
    PlotError(e.to_string())
}

/// Font family used for every label (the SVG viewer picks the actual face).
pub const FONT: &str = "sans-serif";

/// Series colours (colour-blind friendly, Tableau 10 order).
pub const PALETTE: [RGBColor; 8] = [
    RGBColor(31, 119, 180),
    RGBColor(214, 39, 40),
    RGBColor(44, 160, 44),
    RGBColor(255, 127, 14),
    RGBColor(148, 103, 189),
    RGBColor(140, 86, 75),
    RGBColor(227, 119, 194),
    RGBColor(23, 190, 207),
];

/// Colour of series `i` (cycles through [`PALETTE`]).
pub fn color(i: usize) -> RGBColor {
    PALETTE[i % PALETTE.len()]
}

/// Axis-aligned bounding box accumulated over points; empty until the first finite point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Bounds {
    /// Lower-left corner.
    pub min: DVec2,
    /// Upper-right corner.
    pub max: DVec2,
}

impl Default for Bounds {
    fn default() -> Self {
        Self::new()
    }
}

impl Bounds {
    /// An empty box (min = +inf, max = -inf).
    pub fn new() -> Self {
        Self {
            min: DVec2::splat(f64::INFINITY),
            max: DVec2::splat(f64::NEG_INFINITY),
        }
    }

    /// Grows the box to hold `p`; non-finite points are ignored.
    pub fn add(&mut self, p: DVec2) {
        if p.is_finite() {
            self.min = self.min.min(p);
            self.max = self.max.max(p);
        }
    }

    /// Grows the box to hold the disc of `radius` about `center` (ignored if not finite).
    pub fn add_disc(&mut self, center: DVec2, radius: f64) {
        if radius.is_finite() {
            let r = DVec2::splat(radius.abs());
            self.add(center - r);
            self.add(center + r);
        }
    }

    /// True when no finite point was added.
    pub fn is_empty(&self) -> bool {
        !(self.min.x <= self.max.x && self.min.y <= self.max.y)
    }
}

/// Axis ranges that hold `bounds` plus a 5 % pad and give both axes the same metres per
/// pixel on a plotting area of `px_w` x `px_h` pixels (equal aspect ratio). An empty box
/// gives -1..1 m about the origin; a zero-size box is widened to 1 m.
pub fn equal_aspect_ranges(bounds: &Bounds, px_w: u32, px_h: u32) -> (Range<f64>, Range<f64>) {
    let (min, max) = if bounds.is_empty() {
        (DVec2::splat(-1.0), DVec2::splat(1.0))
    } else {
        (bounds.min, bounds.max)
    };
    let center = 0.5 * (min + max);
    let span = (max - min).max(DVec2::splat(1.0)) * 1.1;
    let px_w = f64::from(px_w.max(1));
    let px_h = f64::from(px_h.max(1));
    let m_per_px = (span.x / px_w).max(span.y / px_h);
    let half = 0.5 * DVec2::new(m_per_px * px_w, m_per_px * px_h);
    (
        (center.x - half.x)..(center.x + half.x),
        (center.y - half.y)..(center.y + half.y),
    )
}

/// Extends the box upward so that a legend of `rows` entries in the upper corner does not
/// cover the data (about 4 % of the height per row). An empty box is left empty.
pub fn legend_headroom(bounds: &mut Bounds, rows: usize) {
    if !bounds.is_empty() {
        let span = (bounds.max - bounds.min).max_element().max(1.0);
        bounds.max.y += span * 0.045 * rows as f64;
    }
}

/// An axis tick label: whole numbers without decimals, others with up to 3 significant
/// decimals (`-0` printed as `0`).
pub fn fmt_tick(v: f64) -> String {
    let t = if (v - v.round()).abs() < 1e-9 {
        format!("{:.0}", v.round())
    } else {
        let t = format!("{v:.3}");
        t.trim_end_matches('0').trim_end_matches('.').to_owned()
    };
    if t == "-0" { "0".into() } else { t }
}

/// `n + 1` points on the circle of `radius` about `center`, closed (first = last).
pub fn circle_points(center: DVec2, radius: f64, n: usize) -> Vec<(f64, f64)> {
    let n = n.max(3);
    (0..=n)
        .map(|i| {
            let a = std::f64::consts::TAU * i as f64 / n as f64;
            let p = center + radius * DVec2::new(a.cos(), a.sin());
            (p.x, p.y)
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn equal_aspect_gives_same_metres_per_pixel() {
        let mut b = Bounds::new();
        b.add(DVec2::new(-100.0, 0.0));
        b.add(DVec2::new(300.0, 50.0));
        let (x, y) = equal_aspect_ranges(&b, 600, 400);
        assert_relative_eq!(
            (x.end - x.start) / 600.0,
            (y.end - y.start) / 400.0,
            epsilon = 1e-12
        );
        assert!(x.start <= -100.0 && x.end >= 300.0 && y.start <= 0.0 && y.end >= 50.0);
    }

    #[test]
    fn empty_and_degenerate_bounds_give_finite_ranges() {
        let (x, y) = equal_aspect_ranges(&Bounds::new(), 0, 0);
        assert!(x.start < x.end && y.start < y.end);
        let mut b = Bounds::new();
        b.add(DVec2::new(5.0, 5.0));
        b.add(DVec2::new(f64::NAN, 1.0));
        let (x, y) = equal_aspect_ranges(&b, 100, 100);
        assert!(x.start < 5.0 && x.end > 5.0 && y.start < 5.0 && y.end > 5.0);
    }

    #[test]
    fn tick_labels() {
        assert_eq!(fmt_tick(100.0), "100");
        assert_eq!(fmt_tick(-0.0), "0");
        assert_eq!(fmt_tick(0.25), "0.25");
        assert_eq!(fmt_tick(-1e-12), "0");
    }

    #[test]
    fn headroom_grows_the_top_only() {
        let mut b = Bounds::new();
        b.add(DVec2::ZERO);
        b.add(DVec2::new(100.0, 100.0));
        legend_headroom(&mut b, 2);
        assert_relative_eq!(b.max.y, 109.0, epsilon = 1e-12);
        assert_relative_eq!(b.min.y, 0.0, epsilon = 1e-12);
        let mut e = Bounds::new();
        legend_headroom(&mut e, 3);
        assert!(e.is_empty());
    }

    #[test]
    fn circle_points_lie_on_circle() {
        let pts = circle_points(DVec2::new(1.0, 2.0), 3.0, 16);
        assert_eq!(pts.len(), 17);
        for (x, y) in pts {
            assert_relative_eq!(DVec2::new(x - 1.0, y - 2.0).length(), 3.0, epsilon = 1e-12);
        }
    }
}
