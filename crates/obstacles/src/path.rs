//! Planned paths: a chain of straight legs and arcs along obstacle circles, with its length.

use crate::tangents::arc_angle;
use glam::DVec2;
use standoff_geometry::Circle;

/// One piece of a [`Path`]: a straight leg or an arc along an obstacle circle.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum PathPiece {
    /// A straight leg from `from` to `to`.
    Line {
        /// Start of the leg.
        from: DVec2,
        /// End of the leg.
        to: DVec2,
    },
    /// An arc of `circle` from `from` to `to` (both on the circle), counter-clockwise about
    /// the centre if `ccw`, clockwise otherwise; the turning angle is in `[0, 2 pi)`.
    Arc {
        /// The (inflated) obstacle circle the arc runs along.
        circle: Circle,
        /// Start of the arc.
        from: DVec2,
        /// End of the arc.
        to: DVec2,
        /// Direction of travel about the centre.
        ccw: bool,
    },
}

impl PathPiece {
    /// Start point of the piece.
    pub fn start(&self) -> DVec2 {
        match *self {
            PathPiece::Line { from, .. } | PathPiece::Arc { from, .. } => from,
        }
    }

    /// End point of the piece.
    pub fn end(&self) -> DVec2 {
        match *self {
            PathPiece::Line { to, .. } | PathPiece::Arc { to, .. } => to,
        }
    }

    /// Length of the piece (m): the chord for a line, `r * angle` for an arc. `+inf` (never
    /// NaN) for finite endpoints only when the true length exceeds `f64::MAX`.
    ///
    /// ```
    /// use standoff_obstacles::PathPiece;
    /// use standoff_geometry::Circle;
    /// use glam::DVec2;
    /// let arc = PathPiece::Arc {
    ///     circle: Circle::new(DVec2::ZERO, 2.0),
    ///     from: DVec2::new(2.0, 0.0),
    ///     to: DVec2::new(0.0, 2.0),
    ///     ccw: true,
    /// };
    /// assert!((arc.length_m() - std::f64::consts::PI).abs() < 1e-12);
    /// ```
    pub fn length_m(&self) -> f64 {
        match *self {
            PathPiece::Line { from, to } => {
                let d = to - from;
                d.x.hypot(d.y) // no overflow of the squares: inf only if the chord is
            }
            PathPiece::Arc {
                circle,
                from,
                to,
                ccw,
            } => circle.radius * arc_angle(circle.center, from, to, dir(ccw)),
        }
    }

    /// Point at arc length `s_m` from the start (clamped to `[0, length]`; a NaN `s_m` is the
    /// start). A line is interpolated as a convex combination of its ends, which cannot
    /// overflow; on a line longer than `f64::MAX` (or with an infinite end, which a plan
    /// whose true points exceed `f64::MAX` can have) a point that would be NaN is the start.
    pub fn point_at(&self, s_m: f64) -> DVec2 {
        let len = self.length_m();
        let s = if s_m.is_nan() {
            0.0
        } else {
            s_m.clamp(0.0, len)
        };
        match *self {
            PathPiece::Line { from, to } => {
                if s >= len {
                    to
                } else if s > 0.0 {
                    let u = s / len;
                    let p = from * (1.0 - u) + to * u;
                    // An infinite end (a plan beyond f64::MAX) times u = 0 or inf - inf.
                    if p.is_nan() { from } else { p }
                } else {
                    from
                }
            }
            PathPiece::Arc {
                circle, from, ccw, ..
            } => {
                if circle.radius > 0.0 {
                    let a = dir(ccw) * s / circle.radius;
                    circle.center + DVec2::from_angle(a).rotate(from - circle.center)
                } else {
                    from
                }
            }
        }
    }

    /// Unit direction of travel at the start of the piece; `None` for a zero-length piece.
    /// Overflow- and underflow-safe for lines (very long or very short ones have a
    /// direction too).
    pub fn direction_at_start(&self) -> Option<DVec2> {
        match *self {
            PathPiece::Line { from, to } => {
                let d = to - from;
                let d = if d.is_finite() {
                    d
                } else {
                    to * 0.5 - from * 0.5
                };
                let m = d.abs().max_element();
                if m > 0.0 && m.is_finite() {
                    (d / m).try_normalize()
                } else {
                    None
                }
            }
            PathPiece::Arc {
                circle, from, ccw, ..
            } => {
                if self.length_m() <= 0.0 {
                    return None;
                }
                ((from - circle.center).perp() * dir(ccw)).try_normalize()
            }
        }
    }
}

fn dir(ccw: bool) -> f64 {
    if ccw { 1.0 } else { -1.0 }
}

/// A planned path: consecutive [`PathPiece`]s (each starts where the previous ends) and the
/// total length.
///
/// An empty path (no pieces, length 0) means "already there" or "no path": the [`crate::Plan`]
/// that holds it says which.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Path {
    /// The pieces, in flight order.
    pub pieces: Vec<PathPiece>,
    /// Total length (m), the sum of the pieces' lengths.
    pub length_m: f64,
}

impl Path {
    /// A path from its pieces; zero-length pieces are dropped and the length is summed.
    ///
    /// ```
    /// use standoff_obstacles::{Path, PathPiece};
    /// use glam::DVec2;
    /// let p = Path::from_pieces(vec![
    ///     PathPiece::Line { from: DVec2::ZERO, to: DVec2::new(3.0, 4.0) },
    ///     PathPiece::Line { from: DVec2::new(3.0, 4.0), to: DVec2::new(3.0, 4.0) },
    /// ]);
    /// assert_eq!(p.pieces.len(), 1);
    /// assert_eq!(p.length_m, 5.0);
    /// ```
    pub fn from_pieces(pieces: Vec<PathPiece>) -> Self {
        let pieces: Vec<PathPiece> = pieces.into_iter().filter(|p| p.length_m() > 0.0).collect();
        let length_m = pieces.iter().map(PathPiece::length_m).sum();
        Self { pieces, length_m }
    }

    /// Whether the path has no piece.
    pub fn is_empty(&self) -> bool {
        self.pieces.is_empty()
    }

    /// Start point; `None` for an empty path.
    pub fn start(&self) -> Option<DVec2> {
        self.pieces.first().map(PathPiece::start)
    }

    /// End point; `None` for an empty path.
    pub fn end(&self) -> Option<DVec2> {
        self.pieces.last().map(PathPiece::end)
    }

    /// The point the UAV heads for: the end of the first piece (for a first straight leg, the
    /// tangent point on the first obstacle, or the goal); `None` for an empty path.
    pub fn first_waypoint(&self) -> Option<DVec2> {
        self.pieces.first().map(PathPiece::end)
    }

    /// Unit direction of travel at the start of the path (along the first leg, or tangent to
    /// the first arc when the start is on an obstacle boundary): the course guidance should
    /// steer to. `None` for an empty path.
    ///
    /// ```
    /// use standoff_obstacles::{Path, PathPiece};
    /// use glam::DVec2;
    /// let p = Path::from_pieces(vec![PathPiece::Line { from: DVec2::ZERO, to: DVec2::new(0.0, 2.0) }]);
    /// assert_eq!(p.direction_at_start(), Some(DVec2::Y));
    /// assert_eq!(Path::default().direction_at_start(), None);
    /// ```
    pub fn direction_at_start(&self) -> Option<DVec2> {
        self.pieces.iter().find_map(PathPiece::direction_at_start)
    }

    /// Point at arc length `s_m` along the path (clamped to `[0, length]`); `None` for an empty
    /// path.
    pub fn point_at(&self, s_m: f64) -> Option<DVec2> {
        let mut rest = if s_m.is_nan() { 0.0 } else { s_m.max(0.0) };
        for piece in &self.pieces {
            let len = piece.length_m();
            if rest <= len {
                return Some(piece.point_at(rest));
            }
            rest -= len;
        }
        self.end()
    }

    /// The course for one sampled step of length `step_m` (`V dt`): the unit direction from
    /// the start to the point `step_m` ahead along the path (pure pursuit with a one-step
    /// look-ahead). Unlike [`Path::direction_at_start`] it turns onto the next leg when the
    /// first arc ends within the step, instead of overshooting along the arc's tangent
    /// (which, next to an overlapping circle, can fly into it). The chord cuts inside an arc
    /// of radius `r` by at most `step^2 / (8 r)`, well within the safety margin.
    ///
    /// Edge cases: `step_m` not positive or NaN: [`Path::direction_at_start`]; a path shorter
    /// than the step: the direction to its end; an empty path: `None`.
    ///
    /// ```
    /// use standoff_obstacles::{Path, PathPiece};
    /// use standoff_geometry::Circle;
    /// use glam::DVec2;
    /// let circle = Circle::new(DVec2::ZERO, 10.0);
    /// let p = Path::from_pieces(vec![
    ///     PathPiece::Arc { circle, from: DVec2::new(0.0, -10.0), to: DVec2::new(10.0, 0.0), ccw: true },
    ///     PathPiece::Line { from: DVec2::new(10.0, 0.0), to: DVec2::new(10.0, 50.0) },
    /// ]);
    /// assert_eq!(p.direction_at_start(), Some(DVec2::X));
    /// let c = p.course(1.0).unwrap(); // a metre ahead on the arc: nearly east, turning left
    /// assert!(c.x > 0.99 && c.y > 0.0);
    /// ```
    pub fn course(&self, step_m: f64) -> Option<DVec2> {
        if step_m.is_nan() || step_m <= 0.0 {
            return self.direction_at_start();
        }
        let start = self.start()?;
        let ahead = self.point_at(step_m)?;
        (ahead - start)
            .try_normalize()
            .or_else(|| self.direction_at_start())
    }

    /// Points along the path every `step_m` of arc length (for plotting and for checking),
    /// always including every piece's start and the path's end.
    ///
    /// Degenerate input: a `step_m` that is not a positive finite number gives only the
    /// piece endpoints; an empty path gives no point. At most 1 000 000 points are produced
    /// (the step is enlarged if needed).
    pub fn sample(&self, step_m: f64) -> Vec<DVec2> {
        const MAX_POINTS: f64 = 1.0e6;
        let mut out = Vec::new();
        let step = if step_m.is_finite() && step_m > 0.0 {
            step_m.max(self.length_m / MAX_POINTS)
        } else {
            f64::INFINITY
        };
        for piece in &self.pieces {
            let len = piece.length_m();
            out.push(piece.start());
            let mut s = step;
            while s < len {
                out.push(piece.point_at(s));
                s += step;
            }
        }
        if let Some(end) = self.end() {
            out.push(end);
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_abs_diff_eq;

    fn quarter_arc() -> PathPiece {
        PathPiece::Arc {
            circle: Circle::new(DVec2::ZERO, 10.0),
            from: DVec2::new(10.0, 0.0),
            to: DVec2::new(0.0, -10.0),
            ccw: false,
        }
    }

    #[test]
    fn arc_length_direction_and_points() {
        let arc = quarter_arc();
        assert_abs_diff_eq!(arc.length_m(), 5.0 * std::f64::consts::PI, epsilon = 1e-9);
        let d = arc.direction_at_start().unwrap();
        assert_abs_diff_eq!(d.x, 0.0, epsilon = 1e-12);
        assert_abs_diff_eq!(d.y, -1.0, epsilon = 1e-12);
        let end = arc.point_at(1e9);
        assert_abs_diff_eq!(end.x, 0.0, epsilon = 1e-9);
        assert_abs_diff_eq!(end.y, -10.0, epsilon = 1e-9);
    }

    #[test]
    fn sampling_stays_on_pieces_and_ends_at_the_end() {
        let path = Path::from_pieces(vec![
            PathPiece::Line {
                from: DVec2::new(10.0, 20.0),
                to: DVec2::new(10.0, 0.0),
            },
            quarter_arc(),
        ]);
        let pts = path.sample(1.0);
        assert!(pts.len() > 30);
        for p in &pts[21..] {
            assert_abs_diff_eq!(p.length(), 10.0, epsilon = 1e-9);
        }
        assert_eq!(*pts.last().unwrap(), DVec2::new(0.0, -10.0));
        assert_eq!(path.sample(f64::NAN).len(), 3);
        assert!(Path::default().sample(1.0).is_empty());
    }

    #[test]
    fn huge_and_tiny_lines_give_no_nan() {
        // 3.4e308 long: longer than f64::MAX (found by tests/it/no_nan.rs).
        let long = PathPiece::Line {
            from: DVec2::new(-1.7e308, 0.0),
            to: DVec2::new(1.7e308, 0.0),
        };
        assert_eq!(long.length_m(), f64::INFINITY);
        assert_eq!(long.point_at(0.0), DVec2::new(-1.7e308, 0.0));
        assert_eq!(long.point_at(1e300), DVec2::new(-1.7e308, 0.0));
        assert_eq!(long.point_at(f64::INFINITY), DVec2::new(1.7e308, 0.0));
        assert_eq!(long.direction_at_start(), Some(DVec2::X));
        let to_inf = PathPiece::Line {
            from: DVec2::new(0.0, f64::MAX),
            to: DVec2::new(f64::INFINITY, 0.0),
        };
        assert_eq!(to_inf.point_at(f64::MAX), DVec2::new(0.0, f64::MAX));
        // 1e200 long: representable, though its square is not.
        let big = PathPiece::Line {
            from: DVec2::ZERO,
            to: DVec2::new(6e199, 8e199),
        };
        assert_abs_diff_eq!(big.length_m() / 1e200, 1.0, epsilon = 1e-15);
        let mid = big.point_at(0.5e200);
        assert_abs_diff_eq!(mid.x / 3e199, 1.0, epsilon = 1e-12);
        assert_abs_diff_eq!(mid.y / 4e199, 1.0, epsilon = 1e-12);
        // Subnormal: still a direction.
        let tiny = PathPiece::Line {
            from: DVec2::ZERO,
            to: DVec2::new(0.0, 1e-310),
        };
        assert!(tiny.length_m() > 0.0);
        assert_eq!(tiny.direction_at_start(), Some(DVec2::Y));
    }
}
