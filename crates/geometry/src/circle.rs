//! The [`Circle`] type: a centre and a radius, with containment and signed distance.

use crate::math::hypot;
use core::f64::consts::PI;
use glam::DVec2;

/// A circle (or the closed disc it bounds) in the plane: `center` in metres, `radius` in metres.
///
/// The fields are public, so a `Circle` may hold any `f64`. Every function of this crate reads
/// the radius through [`Circle::effective_radius`]: a negative or NaN radius is treated as `0`
/// (the circle is the single point `center`). A radius of `+inf` is the whole plane.
/// [`Circle::new`] stores the effective radius directly.
///
/// A zero-radius circle is a point and is valid input everywhere: tangent and bitangent
/// functions treat it as that point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Circle {
    /// Centre of the circle.
    pub center: DVec2,
    /// Radius of the circle, metres; meaningful values are `>= 0`.
    pub radius: f64,
}

impl Circle {
    /// A circle of `radius` about `center`.
    ///
    /// Degenerate input: a negative or NaN `radius` is stored as `0.0` (a point circle).
    ///
    /// ```
    /// use standoff_geometry::Circle;
    /// use glam::DVec2;
    /// let c = Circle::new(DVec2::new(1.0, 2.0), 3.0);
    /// assert_eq!(c.radius, 3.0);
    /// assert_eq!(Circle::new(DVec2::ZERO, -1.0).radius, 0.0);
    /// assert_eq!(Circle::new(DVec2::ZERO, f64::NAN).radius, 0.0);
    /// ```
    pub fn new(center: DVec2, radius: f64) -> Self {
        Self {
            center,
            radius: sanitize_radius(radius),
        }
    }

    /// A zero-radius circle at `p`: a point, usable wherever a circle is expected.
    ///
    /// ```
    /// use standoff_geometry::Circle;
    /// use glam::DVec2;
    /// assert_eq!(Circle::point(DVec2::X).radius, 0.0);
    /// ```
    pub fn point(p: DVec2) -> Self {
        Self {
            center: p,
            radius: 0.0,
        }
    }

    /// The radius every function of the crate uses: `radius` if it is `>= 0`, else `0.0`
    /// (negative and NaN radii are points).
    ///
    /// ```
    /// use standoff_geometry::Circle;
    /// use glam::DVec2;
    /// let c = Circle { center: DVec2::ZERO, radius: -2.0 };
    /// assert_eq!(c.effective_radius(), 0.0);
    /// ```
    pub fn effective_radius(&self) -> f64 {
        sanitize_radius(self.radius)
    }

    /// The same centre with the radius grown by `margin_m` (shrunk if negative, never below 0).
    ///
    /// Degenerate input: a NaN margin leaves the circle unchanged.
    ///
    /// ```
    /// use standoff_geometry::Circle;
    /// use glam::DVec2;
    /// let c = Circle::new(DVec2::ZERO, 10.0);
    /// assert_eq!(c.inflated(5.0).radius, 15.0);
    /// assert_eq!(c.inflated(-20.0).radius, 0.0);
    /// ```
    pub fn inflated(&self, margin_m: f64) -> Self {
        let r = self.effective_radius();
        if margin_m.is_nan() {
            return Self::new(self.center, r);
        }
        Self::new(self.center, r + margin_m)
    }

    /// Whether `p` lies in the closed disc: `|p - center| <= radius`.
    ///
    /// Points exactly on the circle are contained. A zero-radius circle contains only its
    /// centre. Degenerate input: a non-finite `p` or centre is never contained.
    ///
    /// ```
    /// use standoff_geometry::Circle;
    /// use glam::DVec2;
    /// let c = Circle::new(DVec2::ZERO, 1.0);
    /// assert!(c.contains(DVec2::new(1.0, 0.0)));
    /// assert!(!c.contains(DVec2::new(1.0, 0.1)));
    /// ```
    pub fn contains(&self, p: DVec2) -> bool {
        self.signed_distance(p) <= 0.0
    }

    /// Signed distance from `p` to the circle: `|p - center| - radius`; negative inside,
    /// zero on the circle, positive outside.
    ///
    /// Computed with `hypot`, so it does not overflow before the result does.
    /// Degenerate input: if `p` or the centre has a non-finite component the result is
    /// `+inf` (such a point is nowhere); with an infinite radius and finite points it is `-inf`.
    ///
    /// ```
    /// use standoff_geometry::Circle;
    /// use glam::DVec2;
    /// let c = Circle::new(DVec2::new(1.0, 1.0), 2.0);
    /// assert_eq!(c.signed_distance(DVec2::new(4.0, 5.0)), 3.0);
    /// assert_eq!(c.signed_distance(DVec2::new(1.0, 1.0)), -2.0);
    /// ```
    pub fn signed_distance(&self, p: DVec2) -> f64 {
        if !(p.is_finite() && self.center.is_finite()) {
            return f64::INFINITY;
        }
        let d = p - self.center;
        let s = hypot(d.x, d.y) - self.effective_radius();
        // The only NaN is inf - inf (overflowed difference, infinite radius): call it outside.
        if s.is_nan() { f64::INFINITY } else { s }
    }

    /// Area of the disc, `pi r^2` (m^2); `0` for a point circle.
    ///
    /// ```
    /// use standoff_geometry::Circle;
    /// use glam::DVec2;
    /// assert!((Circle::new(DVec2::ZERO, 2.0).area() - 4.0 * std::f64::consts::PI).abs() < 1e-12);
    /// ```
    pub fn area(&self) -> f64 {
        let r = self.effective_radius();
        PI * r * r
    }

    /// Point of the circle at angle `theta` (radians CCW from east) about the centre.
    ///
    /// Degenerate input: a non-finite `theta` is taken as `0` (see [`crate::heading_vec`]).
    ///
    /// ```
    /// use standoff_geometry::Circle;
    /// use glam::DVec2;
    /// let p = Circle::new(DVec2::new(1.0, 0.0), 2.0).point_at(std::f64::consts::FRAC_PI_2);
    /// assert!((p - DVec2::new(1.0, 2.0)).length() < 1e-12);
    /// ```
    pub fn point_at(&self, theta: f64) -> DVec2 {
        self.center + crate::heading_vec(theta) * self.effective_radius()
    }
}

/// Negative and NaN radii become 0; `max` returns the non-NaN operand.
pub(crate) fn sanitize_radius(r: f64) -> f64 {
    r.max(0.0)
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_abs_diff_eq;

    #[test]
    fn new_sanitizes_radius() {
        assert_eq!(Circle::new(DVec2::ZERO, 2.5).radius, 2.5);
        assert_eq!(Circle::new(DVec2::ZERO, -2.5).radius, 0.0);
        assert_eq!(Circle::new(DVec2::ZERO, f64::NAN).radius, 0.0);
        assert_eq!(
            Circle::new(DVec2::ZERO, f64::INFINITY).radius,
            f64::INFINITY
        );
    }

    #[test]
    fn contains_is_closed_disc() {
        let c = Circle::new(DVec2::new(-3.0, 4.0), 5.0);
        assert!(c.contains(DVec2::ZERO)); // exactly on the circle
        assert!(c.contains(c.center));
        assert!(!c.contains(DVec2::new(0.0, -0.001)));
        assert!(!c.contains(DVec2::new(f64::NAN, 0.0)));
        let p = Circle::point(DVec2::new(1.0, 1.0));
        assert!(p.contains(DVec2::new(1.0, 1.0)));
        assert!(!p.contains(DVec2::new(1.0, 1.0 + 1e-12)));
    }

    #[test]
    fn signed_distance_values() {
        let c = Circle::new(DVec2::ZERO, 1.0);
        assert_abs_diff_eq!(
            c.signed_distance(DVec2::new(3.0, 4.0)),
            4.0,
            epsilon = 1e-15
        );
        assert_abs_diff_eq!(
            c.signed_distance(DVec2::new(0.5, 0.0)),
            -0.5,
            epsilon = 1e-15
        );
        let bad = Circle {
            center: DVec2::ZERO,
            radius: -4.0,
        };
        assert_abs_diff_eq!(
            bad.signed_distance(DVec2::new(3.0, 4.0)),
            5.0,
            epsilon = 1e-15
        );
        assert_eq!(c.signed_distance(DVec2::splat(f64::NAN)), f64::INFINITY);
        // No overflow from squaring large coordinates.
        let far = Circle::new(DVec2::ZERO, 0.0);
        assert_abs_diff_eq!(
            far.signed_distance(DVec2::new(3e200, 4e200)) / 5e200,
            1.0,
            epsilon = 1e-15
        );
        let plane = Circle::new(DVec2::ZERO, f64::INFINITY);
        assert_eq!(plane.signed_distance(DVec2::ONE), f64::NEG_INFINITY);
        let huge = Circle::new(DVec2::new(-f64::MAX, 0.0), f64::INFINITY);
        assert!(!huge.signed_distance(DVec2::new(f64::MAX, 0.0)).is_nan());
    }

    #[test]
    fn inflated_and_area() {
        let c = Circle::new(DVec2::ONE, 2.0);
        assert_eq!(c.inflated(1.0), Circle::new(DVec2::ONE, 3.0));
        assert_eq!(c.inflated(-5.0).radius, 0.0);
        assert_eq!(c.inflated(f64::NAN).radius, 2.0);
        assert_abs_diff_eq!(c.area(), 4.0 * PI, epsilon = 1e-12);
        assert_eq!(Circle::point(DVec2::ONE).area(), 0.0);
    }

    #[test]
    fn point_at_lies_on_circle() {
        let c = Circle::new(DVec2::new(2.0, -1.0), 3.0);
        for k in 0..8 {
            let p = c.point_at(k as f64);
            assert_abs_diff_eq!(c.signed_distance(p), 0.0, epsilon = 1e-12);
        }
    }
}
