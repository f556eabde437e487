//! Errors of obstacle construction and planning.

/// Why an obstacle could not be built.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ObstacleError {
    /// A coordinate, size or time is NaN or infinite where a finite number is needed.
    #[error("obstacle {what} must be finite, got {value}")]
    NonFinite {
        /// Which value (e.g. "center.x", "radius_m").
        what: &'static str,
        /// The offending value.
        value: f64,
    },
    /// A radius, half extent or similar size is not positive.
    #[error("obstacle {what} must be > 0, got {value}")]
    NonPositive {
        /// Which size.
        what: &'static str,
        /// The offending value.
        value: f64,
    },
    /// The points of a convex polygon have no 2-D convex hull (fewer than 3 points, or all on
    /// one line).
    #[error("convex polygon needs at least 3 points not all on one line, got {count} point(s)")]
    DegeneratePolygon {
        /// Number of points given.
        count: usize,
    },
    /// `appears_at_s` is NaN.
    #[error("obstacle appears_at_s must not be NaN")]
    NanAppearanceTime,
}

/// Why a plan could not be computed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum PlanError {
    /// The start or goal has a NaN or infinite coordinate.
    #[error("{what} must be finite, got ({x}, {y})")]
    NonFinitePoint {
        /// "start" or "goal".
        what: &'static str,
        /// x coordinate given.
        x: f64,
        /// y coordinate given.
        y: f64,
    },
    /// An obstacle circle has a non-finite centre or radius.
    #[error(
        "obstacle circle {index} must have a finite centre and radius, got centre ({x}, {y}) radius {radius}"
    )]
    NonFiniteCircle {
        /// Index of the circle in the input slice.
        index: usize,
        /// Centre x.
        x: f64,
        /// Centre y.
        y: f64,
        /// Radius.
        radius: f64,
    },
}
