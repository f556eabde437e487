//! Lyapunov vector field guidance, LVFG (eq. 3 counter-clockwise, eq. 4 clockwise).

use glam::DVec2;

use crate::uav::non_negative;
use crate::wind::follow_course;
use crate::{GuidanceCommand, GuidanceInput, GuidanceLaw, OrbitDirection};

/// Lyapunov vector field guidance (eq. 3-4) toward a standoff circle of radius `R_t`.
///
/// The field is eq. 3 (CCW) or eq. 4 (CW) with the normalisation
/// `lambda = 1 / (r (r^2 + R_t^2))`, which makes it a unit vector: the matrix of eq. 3-4
/// applied to `p` has length `r (r^2 + R_t^2)`. Along the outward radial unit vector
/// `e_r` and the orbit-direction tangent `e_t` it is
///
/// `f = -(r^2 - R_t^2) / (r^2 + R_t^2) e_r + 2 r R_t / (r^2 + R_t^2) e_t`,
///
/// so it points inward outside the circle, outward inside, and along the orbit on it,
/// and the Lyapunov function `Gamma = (r^2 - R_t^2)^2` never increases along it
/// (`dGamma/dt = 4 (r^2 - R_t^2) p . f <= 0`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Lvfg {
    radius_m: f64,
    direction: OrbitDirection,
}

impl Lvfg {
    /// LVFG for standoff radius `radius_m` orbiting in `direction`. A NaN or negative
    /// radius counts as 0 (the field then points straight at the target).
    pub fn new(radius_m: f64, direction: OrbitDirection) -> Self {
        Self {
            radius_m: non_negative(radius_m),
            direction,
        }
    }

    /// Orbit direction.
    pub fn direction(&self) -> OrbitDirection {
        self.direction
    }
}

/// Unit LVFG field (eq. 3 / eq. 4 with `lambda = 1 / (r (r^2 + R^2))`) at `rel_pos`.
///
/// Computed in a scaled form (`R / r` outside, `r / R` inside) so that it is unit and
/// finite for every finite `rel_pos`, including huge and tiny distances.
/// Edges: at `rel_pos = 0` (eq. 3-4 give the zero vector there) the field is defined as
/// east, `(1, 0)`: every direction leads out of the target toward the circle; for a
/// non-finite `rel_pos` it is zero.
pub(crate) fn lvfg_field(rel_pos: DVec2, radius_m: f64, direction: OrbitDirection) -> DVec2 {
    if !rel_pos.is_finite() {
        return DVec2::ZERO;
    }
    // Pre-scale so that huge and subnormal positions keep their direction.
    let m = rel_pos.x.abs().max(rel_pos.y.abs());
    if m == 0.0 {
        return DVec2::X;
    }
    let unit_ish = rel_pos / m;
    let e_r = unit_ish.normalize();
    let r = m * unit_ish.length(); // may round to +inf: then R / r = 0, fine
    let e_t = direction.sign() * e_r.perp();
    // radial = -(r^2 - R^2) / (r^2 + R^2), tangential = 2 r R / (r^2 + R^2).
    let (radial, tangential) = if r >= radius_m {
        // r == R also covers r = R = +inf (R / r would be NaN).
        let k = if r == radius_m { 1.0 } else { radius_m / r };
        let d = 1.0 + k * k;
        (-(1.0 - k * k) / d, 2.0 * k / d)
    } else {
        let k = r / radius_m;
        let d = 1.0 + k * k;
        ((1.0 - k * k) / d, 2.0 * k / d)
    };
    radial * e_r + tangential * e_t
}

impl GuidanceLaw for Lvfg {
    /// The unit LVFG field of eq. 3 (CCW) / eq. 4 (CW). At the target (`rel_pos = 0`) it
    /// is east; for non-finite `rel_pos` zero.
    ///
    /// ```
    /// use glam::DVec2;
    /// use standoff_guidance::{GuidanceLaw, Lvfg, OrbitDirection};
    /// let law = Lvfg::new(30.0, OrbitDirection::Ccw);
    /// // On the circle the field is the counter-clockwise tangent.
    /// assert!((law.field(DVec2::new(30.0, 0.0)) - DVec2::Y).length() < 1e-15);
    /// ```
    fn field(&self, rel_pos: DVec2) -> DVec2 {
        lvfg_field(rel_pos, self.radius_m, self.direction)
    }

    /// Heading that makes the relative velocity follow the field (wind triangle,
    /// [`follow_course`]), at the current speed.
    fn command(&self, input: &GuidanceInput) -> GuidanceCommand {
        follow_course(self.field(input.rel_pos), input)
    }

    fn radius_m(&self) -> f64 {
        self.radius_m
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_abs_diff_eq;

    /// Eq. 3 / eq. 4 exactly as printed, with lambda = 1.
    fn eq3_eq4(p: DVec2, r_t: f64, dir: OrbitDirection) -> DVec2 {
        let r = p.length();
        let a = r * r - r_t * r_t;
        let b = 2.0 * r * r_t * dir.sign();
        -DVec2::new(a * p.x + b * p.y, -b * p.x + a * p.y)
    }

    #[test]
    fn matches_printed_equations_up_to_normalisation() {
        for dir in [OrbitDirection::Ccw, OrbitDirection::Cw] {
            let law = Lvfg::new(30.0, dir);
            for p in [
                DVec2::new(100.0, 100.0),
                DVec2::new(-5.0, 2.0),
                DVec2::new(0.0, 30.0),
                DVec2::new(29.0, -8.0),
            ] {
                let raw = eq3_eq4(p, 30.0, dir);
                let lambda = 1.0 / (p.length() * (p.length_squared() + 900.0));
                let f = law.field(p);
                assert_abs_diff_eq!(f.x, lambda * raw.x, epsilon = 1e-12);
                assert_abs_diff_eq!(f.y, lambda * raw.y, epsilon = 1e-12);
                assert_abs_diff_eq!(f.length(), 1.0, epsilon = 1e-12);
            }
        }
    }

    #[test]
    fn eq4_is_clockwise_on_the_circle() {
        let f = Lvfg::new(30.0, OrbitDirection::Cw).field(DVec2::new(30.0, 0.0));
        assert_abs_diff_eq!(f.x, 0.0, epsilon = 1e-15);
        assert_abs_diff_eq!(f.y, -1.0, epsilon = 1e-15);
    }

    #[test]
    fn degenerate_positions() {
        let law = Lvfg::new(30.0, OrbitDirection::Ccw);
        assert_eq!(law.field(DVec2::ZERO), DVec2::X);
        assert_eq!(law.field(DVec2::NAN), DVec2::ZERO);
        assert_eq!(law.field(DVec2::new(f64::INFINITY, 0.0)), DVec2::ZERO);
        let far = law.field(DVec2::new(1e300, 1e300));
        assert_abs_diff_eq!(far.length(), 1.0, epsilon = 1e-12);
        let farthest = law.field(DVec2::new(f64::MAX, 0.0));
        assert_abs_diff_eq!(farthest.x, -1.0, epsilon = 1e-12);
        let both_infinite =
            Lvfg::new(f64::INFINITY, OrbitDirection::Ccw).field(DVec2::splat(f64::MAX));
        assert_abs_diff_eq!(both_infinite.length(), 1.0, epsilon = 1e-12);
        let tiny = law.field(DVec2::new(1e-310, 0.0));
        assert_abs_diff_eq!(tiny.x, 1.0, epsilon = 1e-12);
        let zero_radius = Lvfg::new(f64::NAN, OrbitDirection::Cw);
        assert_eq!(zero_radius.radius_m(), 0.0);
        let f = zero_radius.field(DVec2::new(3.0, 4.0));
        assert_abs_diff_eq!(f.x, -0.6, epsilon = 1e-15);
        assert_abs_diff_eq!(f.y, -0.8, epsilon = 1e-15);
    }
}
