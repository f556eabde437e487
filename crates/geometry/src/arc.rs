//! Turning direction and arcs along a circle: swept angle and arc length between two points.

use crate::math::hypot;
use crate::{Circle, angle_of, wrap_angle_positive};
use glam::DVec2;

/// Direction of travel around a circle: counter-clockwise (left turn) or clockwise (right turn).
///
/// Travelling around a circle counter-clockwise keeps its centre on the left.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum TurnDirection {
    /// Counter-clockwise about the centre: a left turn, angle increasing.
    Ccw,
    /// Clockwise about the centre: a right turn, angle decreasing.
    Cw,
}

impl TurnDirection {
    /// `+1.0` for [`TurnDirection::Ccw`], `-1.0` for [`TurnDirection::Cw`]: the sign of the
    /// angular rate of travel.
    ///
    /// ```
    /// use standoff_geometry::TurnDirection;
    /// assert_eq!(TurnDirection::Cw.sign(), -1.0);
    /// ```
    pub fn sign(self) -> f64 {
        match self {
            Self::Ccw => 1.0,
            Self::Cw => -1.0,
        }
    }

    /// The opposite direction (travelling a path backwards reverses every arc).
    ///
    /// ```
    /// use standoff_geometry::TurnDirection;
    /// assert_eq!(TurnDirection::Ccw.reversed(), TurnDirection::Cw);
    /// ```
    pub fn reversed(self) -> Self {
        match self {
            Self::Ccw => Self::Cw,
            Self::Cw => Self::Ccw,
        }
    }
}

/// Angle swept (radians, in [0, 2 pi)) travelling around `center` in direction `turn` from the
/// bearing of `from` to the bearing of `to`.
///
/// Only the bearings of the points about `center` matter, not their distances, so points off
/// the circle are projected radially onto it.
///
/// Edge cases:
/// - Equal bearings give `0`, never `2 pi`. The result is exact in the sense of bearings:
///   two points that should coincide but differ by rounding to the "wrong" side give nearly
///   `2 pi`; snap such points first if a full turn is not meant.
/// - A point equal to `center` has no bearing: the sweep is `0`.
/// - Non-finite input gives `0`.
///
/// ```
/// use standoff_geometry::{sweep_angle, TurnDirection};
/// use glam::DVec2;
/// use std::f64::consts::FRAC_PI_2;
/// let (east, north) = (DVec2::X, DVec2::Y);
/// assert!((sweep_angle(DVec2::ZERO, east, north, TurnDirection::Ccw) - FRAC_PI_2).abs() < 1e-12);
/// assert!((sweep_angle(DVec2::ZERO, east, north, TurnDirection::Cw) - 3.0 * FRAC_PI_2).abs() < 1e-12);
/// ```
pub fn sweep_angle(center: DVec2, from: DVec2, to: DVec2, turn: TurnDirection) -> f64 {
    if !(center.is_finite() && from.is_finite() && to.is_finite()) {
        return 0.0;
    }
    let u = unit_or_zero(from - center);
    let v = unit_or_zero(to - center);
    // Signed angle from u to v in (-pi, pi], from cross and dot (accurate for small angles).
    let ccw = angle_of(DVec2::new(u.dot(v), u.perp_dot(v)));
    let swept = match turn {
        TurnDirection::Ccw => ccw,
        TurnDirection::Cw => -ccw,
    };
    wrap_angle_positive(swept)
}

/// `v / |v|` (computed with `hypot`, so no overflow), or zero for a zero or overflowing `v`.
fn unit_or_zero(v: DVec2) -> DVec2 {
    let n = hypot(v.x, v.y);
    if n > 0.0 && n.is_finite() {
        v / n
    } else {
        DVec2::ZERO
    }
}

/// Length (m) of the arc of `circle` travelled in direction `turn` from the bearing of `from`
/// to the bearing of `to`: `radius * sweep_angle(..)`, in [0, 2 pi r).
///
/// Edge cases are those of [`sweep_angle`]; a zero-radius circle gives `0`, an infinite radius
/// with a non-zero sweep gives `+inf`, with a zero sweep `0`.
///
/// ```
/// use standoff_geometry::{arc_length, Circle, TurnDirection};
/// use glam::DVec2;
/// let c = Circle::new(DVec2::ZERO, 10.0);
/// let half = arc_length(&c, DVec2::new(10.0, 0.0), DVec2::new(-10.0, 0.0), TurnDirection::Cw);
/// assert!((half - 10.0 * std::f64::consts::PI).abs() < 1e-9);
/// ```
pub fn arc_length(circle: &Circle, from: DVec2, to: DVec2, turn: TurnDirection) -> f64 {
    let sweep = sweep_angle(circle.center, from, to, turn);
    if sweep == 0.0 {
        return 0.0;
    }
    circle.effective_radius() * sweep
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_abs_diff_eq;
    use std::f64::consts::{FRAC_PI_2, PI, TAU};

    #[test]
    fn ccw_and_cw_sweeps_add_to_full_turn() {
        let c = DVec2::new(3.0, -2.0);
        for k in 1..12 {
            let from = c + crate::heading_vec(0.3) * 5.0;
            let to = c + crate::heading_vec(0.3 + k as f64 * 0.5) * 2.0;
            let a = sweep_angle(c, from, to, TurnDirection::Ccw);
            let b = sweep_angle(c, from, to, TurnDirection::Cw);
            assert_abs_diff_eq!(a + b, TAU, epsilon = 1e-12);
            assert_abs_diff_eq!(a, wrap_angle_positive(k as f64 * 0.5), epsilon = 1e-12);
        }
    }

    #[test]
    fn equal_bearings_sweep_zero() {
        let p = DVec2::new(1.0, 1.0);
        assert_eq!(
            sweep_angle(DVec2::ZERO, p, p * 3.0, TurnDirection::Ccw),
            0.0
        );
        assert_eq!(sweep_angle(DVec2::ZERO, p, p, TurnDirection::Cw), 0.0);
    }

    #[test]
    fn degenerate_sweeps() {
        // A point at the centre has no bearing.
        assert_eq!(
            sweep_angle(DVec2::ZERO, DVec2::ZERO, DVec2::Y, TurnDirection::Ccw),
            0.0
        );
        // Large coordinates: no overflow in the dot and cross products.
        assert_abs_diff_eq!(
            sweep_angle(
                DVec2::ZERO,
                DVec2::X * 1e300,
                DVec2::Y * 1e300,
                TurnDirection::Ccw
            ),
            FRAC_PI_2,
            epsilon = 1e-15
        );
        assert_eq!(
            sweep_angle(DVec2::ZERO, DVec2::NAN, DVec2::Y, TurnDirection::Ccw),
            0.0
        );
    }

    #[test]
    fn arc_length_values() {
        let c = Circle::new(DVec2::ZERO, 2.0);
        assert_abs_diff_eq!(
            arc_length(&c, DVec2::X, DVec2::Y, TurnDirection::Ccw),
            PI,
            epsilon = 1e-12
        );
        assert_abs_diff_eq!(
            arc_length(&c, DVec2::X, DVec2::Y, TurnDirection::Cw),
            3.0 * PI,
            epsilon = 1e-12
        );
        assert_eq!(
            arc_length(
                &Circle::point(DVec2::ZERO),
                DVec2::X,
                DVec2::Y,
                TurnDirection::Cw
            ),
            0.0
        );
        let plane = Circle::new(DVec2::ZERO, f64::INFINITY);
        assert_eq!(
            arc_length(&plane, DVec2::X, DVec2::X, TurnDirection::Cw),
            0.0
        );
    }

    #[test]
    fn turn_direction_helpers() {
        assert_eq!(TurnDirection::Ccw.sign(), 1.0);
        assert_eq!(TurnDirection::Cw.reversed().reversed(), TurnDirection::Cw);
    }
}
