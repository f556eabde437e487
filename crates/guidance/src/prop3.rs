//! Proposition 3: closed-form average steady-state bias (ASB) of T+LVFG and LVFG, and
//! the turn-limit feasibility of an orbit.
//!
//! The derivation is documented on [`asb_bound_tlvfg`].

use crate::UavLimits;
use crate::math::{acos, cbrt, cos, hypot, sqrt};
use crate::uav::non_negative;

/// Inputs of Prop. 3 made safe: NaN and negatives count as 0, and so does
/// `L = V dt` when one factor is 0 and the other infinite.
fn sanitize(radius_m: f64, speed_m_s: f64, dt_s: f64) -> (f64, f64) {
    let r = non_negative(radius_m);
    let l = non_negative(speed_m_s) * non_negative(dt_s);
    (r, if l.is_nan() { 0.0 } else { l })
}

/// Prop. 3(i): `sqrt(R^2 + V^2 dt^2 / 4) - R`, the T+LVFG average steady-state bias when
/// each sampled chord of length `L = V dt` is tangent to the standoff circle at its
/// midpoint (m).
///
/// The paper calls this a bound; for the paper's T+LVFG it is the *least* ASB over the
/// approach phase (derivation below). Computed as
/// `(L^2/4) / (sqrt(R^2 + L^2/4) + R)` (no cancellation for large `R`).
///
/// Edges: NaN or negative inputs count as 0; `R = 0` gives `L/2`; an infinite `L`
/// gives `+inf`, an infinite `R` with finite `L` gives 0 (the limit).
///
/// ```
/// let b = standoff_guidance::asb_bound_tlvfg(40.0, 14.0, 1.0);
/// assert!((b - 0.6079).abs() < 1e-4);
/// ```
///
/// # The sampled model behind Prop. 3
/// With the heading-then-move step ([`crate::UavState::step`]) a UAV following a field
/// moves, per sample, along a chord of length `L = V * dt` in the field direction taken
/// at the start of the chord. Both formulas assume the turn-rate limit does not bind in
/// the steady state: the heading turns by `2 asin(L / (2 r))` per sample on the LVFG
/// orbit of radius `r` and by `2 atan(L / (2 R))` on the T+LVFG polygon, and neither may
/// exceed `w_lim dt`. The T+LVFG condition holds whenever [`orbit_feasible`] does
/// (`2 atan(L / 2R) < L / R <= w_lim dt`); on the grid of issue 2 the largest turns are
/// 38.7 deg (LVFG) and 50 deg (T+LVFG) per sample against 60 deg, at R = 30 m, dt = 2 s.
///
/// * **LVFG (ii).** A chord of length `L` starting and ending at radius `r` makes the
///   angle `asin(L / (2 r))` inward with the tangent. LVFG's field (eq. 3-4) points
///   inward at `asin((r^2 - R^2) / (r^2 + R^2))`. The steady state is the radius where
///   both agree: `2 r (r^2 - R^2) = L (r^2 + R^2)`, i.e. the cubic
///   `r^3 - (L/2) r^2 - R^2 r - (L/2) R^2 = 0`. With `r = t + L/6` it becomes
///   `t^3 + 3 p t + 2 q = 0` with exactly the paper's `p = -L^2/36 - R^2/3` and
///   `q = -L^3/216 - L R^2/3`, so Prop. 3(ii) is Cardano's formula for this cubic and
///   the paper's coefficients are right. Its discriminant `q^2 + p^3` is negative (three
///   real roots) whenever `R > sqrt((11 + 5 sqrt 5) / 8) L ~ 1.665 L`, i.e. for all
///   realistic orbits (R = 40 m, L = 14 m: `q^2 + p^3 ~ -1.0e8`), and the printed formula
///   then takes the square root of a negative number, so it cannot be evaluated in real
///   arithmetic. [`asb_lvfg`] uses the trigonometric form of the largest root there and
///   the printed real Cardano form only where the discriminant is non-negative.
/// * **T+LVFG (i).** Outside the circle T+LVFG aims at the tangent point (eq. 5-7). If
///   each chord touches the circle at its midpoint, the samples sit on the circle of
///   radius `sqrt(R^2 + L^2/4)`, the paper's expression. But with the tangent point
///   `d` ahead of the UAV (`0 < d < L`) the chord passes it and the next tangent point
///   is `L - d` ahead: the sampled orbit is a two-cycle of tangent distances `d, L - d`
///   whose phase `d` comes from the approach, with mean bias
///   `(sqrt(R^2 + d^2) + sqrt(R^2 + (L - d)^2)) / 2 - R >= sqrt(R^2 + L^2/4) - R`
///   (cycles whose turn `2 atan(max(d, L - d) / R)` exceeds `w_lim dt` cannot persist, so
///   the turn limit trims the upper end; `(sqrt(R^2 + L^2) - R) / 2` bounds it). So, unlike the paper's
///   "bounded by", [`asb_bound_tlvfg`] is the *smallest* steady-state ASB of the paper's
///   T+LVFG, reached only for a symmetric phase. See [`crate::TangentAim`] for the
///   sample-aware aim that always reaches it.
pub fn asb_bound_tlvfg(radius_m: f64, speed_m_s: f64, dt_s: f64) -> f64 {
    let (r, l) = sanitize(radius_m, speed_m_s, dt_s);
    if l == 0.0 {
        return 0.0;
    }
    if l.is_infinite() {
        return f64::INFINITY;
    }
    if r.is_infinite() {
        return 0.0;
    }
    let h = 0.5 * l;
    let hyp = hypot(r, h);
    if hyp.is_infinite() {
        // r huge and finite: sqrt(r^2 + h^2) - r ~ h^2 / (2 r), h^2 may overflow.
        return h / 2.0 * (h / r);
    }
    h * (h / (hyp + r))
}

/// Prop. 3(ii): the LVFG average steady-state bias `r* - R` (m), where `r*` is the largest
/// real root of `2 r (r^2 - R^2) = L (r^2 + R^2)`, `L = V dt` (the paper's Cardano
/// expression with `p = -L^2/36 - R^2/3`, `q = -L^3/216 - L R^2/3`).
///
/// Solved, for `q^2 + p^3 < 0` (three real roots, `R > 1.665 L`), with the
/// trigonometric form `t = 2 sqrt(-p) cos(acos(-q / (-p)^(3/2)) / 3)`, else with the
/// printed real Cardano form; `r* = t + L/6`, then polished by Newton steps on the bias itself, so it is accurate
/// for large `R` too. The bias lies in `(0, L/2)` and tends to `L/2` as `R / L` grows.
///
/// Edges: NaN or negative inputs count as 0; `L = 0` gives 0; `R = 0` gives `L/2`; an
/// infinite `L` gives `+inf`; an infinite `R` with finite `L` gives `L/2` (the limit).
///
/// ```
/// // The paper's example: R = 40 m, V = 14 m/s, dt = 1 s gives 6.5 m.
/// let b = standoff_guidance::asb_lvfg(40.0, 14.0, 1.0);
/// assert!((b - 6.5451).abs() < 1e-4);
/// ```
pub fn asb_lvfg(radius_m: f64, speed_m_s: f64, dt_s: f64) -> f64 {
    let (r, l) = sanitize(radius_m, speed_m_s, dt_s);
    if l == 0.0 {
        return 0.0;
    }
    if l.is_infinite() {
        return f64::INFINITY;
    }
    if r.is_infinite() || r > 1e100 * l {
        return 0.5 * l;
    }
    if r < 1e-100 * l {
        return 0.5 * l;
    }
    // Scale to L = 1 so that the cubic's coefficients stay in range.
    let rs = r / l;
    let p = -1.0 / 36.0 - rs * rs / 3.0;
    let q = -1.0 / 216.0 - rs * rs / 3.0;
    let disc = q * q + p * p * p;
    let t = if disc < 0.0 {
        let m = -p; // > 0 here
        let arg = (-q / (m * sqrt(m))).clamp(-1.0, 1.0);
        2.0 * sqrt(m) * cos(acos(arg) / 3.0)
    } else {
        let s = sqrt(disc);
        cbrt(-q + s) + cbrt(-q - s)
    };
    let mut e = (t + 1.0 / 6.0 - rs).clamp(0.0, 0.5);
    // Newton on g(e) = 2 (R + e) e (2R + e) - ((R + e)^2 + R^2), in units of L.
    for _ in 0..3 {
        let g = 2.0 * (rs + e) * e * (2.0 * rs + e) - ((rs + e) * (rs + e) + rs * rs);
        let dg =
            2.0 * (e * (2.0 * rs + e) + (rs + e) * (2.0 * rs + e) + (rs + e) * e) - 2.0 * (rs + e);
        if dg > 0.0 {
            e = (e - g / dg).clamp(0.0, 0.5);
        }
    }
    e * l
}

/// Smallest standoff radius the UAV can hold at airspeed `speed_m_s` without wind: the
/// turn radius `V / w_lim` with `w_lim = limits.turn_rate_limit_rad_s(V)` (m).
///
/// Edges: zero speed gives 0; a zero turn-rate limit with positive speed gives `+inf`;
/// NaN or negative speed counts as 0.
///
/// ```
/// use standoff_guidance::{min_orbit_radius_m, UavLimits};
/// let limits = UavLimits::constant_speed(14.0, 30f64.to_radians());
/// assert!((min_orbit_radius_m(14.0, &limits) - 26.738).abs() < 1e-3);
/// ```
pub fn min_orbit_radius_m(speed_m_s: f64, limits: &UavLimits) -> f64 {
    let v = non_negative(speed_m_s);
    if v == 0.0 {
        return 0.0;
    }
    let w = limits.turn_rate_limit_rad_s(v);
    if w > 0.0 { v / w } else { f64::INFINITY }
}

/// Whether a standoff orbit of radius `radius_m` can be held at airspeed `speed_m_s`
/// under the turn limits (no wind, stationary target): `R >= V / w_lim`
/// ([`min_orbit_radius_m`]). No guidance law can hold a smaller circle.
///
/// Edges: a NaN radius is infeasible; a zero speed is feasible for any radius >= 0.
///
/// ```
/// use standoff_guidance::{orbit_feasible, UavLimits};
/// let limits = UavLimits::constant_speed(14.0, 30f64.to_radians());
/// assert!(!orbit_feasible(20.0, 14.0, &limits));
/// assert!(orbit_feasible(30.0, 14.0, &limits));
/// ```
pub fn orbit_feasible(radius_m: f64, speed_m_s: f64, limits: &UavLimits) -> bool {
    radius_m >= min_orbit_radius_m(speed_m_s, limits)
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    /// Residual of the steady-state condition 2 r (r^2 - R^2) - L (r^2 + R^2).
    fn residual(r_t: f64, l: f64, bias: f64) -> f64 {
        let r = r_t + bias;
        2.0 * r * (r * r - r_t * r_t) - l * (r * r + r_t * r_t)
    }

    /// The paper's Cardano form evaluated with complex cube roots (principal branch):
    /// independent check of the trigonometric solution.
    fn paper_cardano(r_t: f64, l: f64) -> f64 {
        let q = -l.powi(3) / 216.0 - l * r_t * r_t / 3.0;
        let p = -l * l / 36.0 - r_t * r_t / 3.0;
        let disc = q * q + p.powi(3);
        let (re, im) = if disc >= 0.0 {
            return (-q + disc.sqrt()).cbrt() + (-q - disc.sqrt()).cbrt() + l / 6.0 - r_t;
        } else {
            (-q, (-disc).sqrt())
        };
        // cbrt(a + ib) + cbrt(a - ib) = 2 Re cbrt(a + ib).
        let modulus = re.hypot(im).cbrt();
        let arg = im.atan2(re) / 3.0;
        2.0 * modulus * arg.cos() + l / 6.0 - r_t
    }

    #[test]
    fn paper_example_values() {
        assert_relative_eq!(asb_lvfg(40.0, 14.0, 1.0), 6.5451, epsilon = 1e-4);
        assert_relative_eq!(
            asb_bound_tlvfg(40.0, 14.0, 1.0),
            1649f64.sqrt() - 40.0,
            epsilon = 1e-12
        );
    }

    #[test]
    fn lvfg_root_solves_the_steady_state_cubic_and_matches_cardano() {
        for r_t in [1.0, 10.0, 30.0, 40.0, 60.0, 100.0, 1000.0] {
            for dt in [0.1, 0.25, 0.5, 1.0, 2.0, 5.0] {
                let l = 14.0 * dt;
                let b = asb_lvfg(r_t, 14.0, dt);
                assert!(b > 0.0 && b < l / 2.0);
                let scale = l * (r_t + b).powi(2);
                assert!(residual(r_t, l, b).abs() < 1e-12 * scale, "R {r_t} dt {dt}");
                assert_relative_eq!(b, paper_cardano(r_t, l), max_relative = 1e-9);
            }
        }
    }

    fn discriminant(r_t: f64, l: f64) -> f64 {
        let q = -l.powi(3) / 216.0 - l * r_t * r_t / 3.0;
        let p = -l * l / 36.0 - r_t * r_t / 3.0;
        q * q + p.powi(3)
    }

    #[test]
    fn discriminant_sign_changes_at_1_665_l() {
        assert!(discriminant(40.0, 14.0) < 0.0);
        let k = ((11.0 + 5.0 * 5f64.sqrt()) / 8.0).sqrt();
        assert!(discriminant(1.01 * k * 14.0, 14.0) < 0.0);
        assert!(discriminant(0.99 * k * 14.0, 14.0) > 0.0);
        // Both branches solve the cubic near the switch.
        for f in [0.9, 0.999, 1.0, 1.001, 1.1] {
            let r_t = f * k * 14.0;
            let b = asb_lvfg(r_t, 14.0, 1.0);
            assert!(residual(r_t, 14.0, b).abs() < 1e-10 * 14.0 * (r_t + b).powi(2));
        }
    }

    #[test]
    fn limits_and_edges() {
        assert_eq!(asb_lvfg(40.0, 0.0, 1.0), 0.0);
        assert_eq!(asb_lvfg(40.0, 14.0, f64::NAN), 0.0);
        assert_relative_eq!(asb_lvfg(0.0, 14.0, 1.0), 7.0, epsilon = 1e-12);
        assert_relative_eq!(asb_lvfg(1e9, 14.0, 1.0), 7.0, max_relative = 1e-6);
        assert_relative_eq!(asb_lvfg(f64::INFINITY, 14.0, 1.0), 7.0, epsilon = 1e-12);
        assert_eq!(asb_lvfg(40.0, f64::INFINITY, 1.0), f64::INFINITY);
        assert_eq!(asb_bound_tlvfg(40.0, 0.0, 1.0), 0.0);
        assert_relative_eq!(asb_bound_tlvfg(0.0, 14.0, 1.0), 7.0, epsilon = 1e-12);
        assert_eq!(asb_bound_tlvfg(f64::INFINITY, 14.0, 1.0), 0.0);
        assert_eq!(asb_bound_tlvfg(40.0, f64::INFINITY, 1.0), f64::INFINITY);
        assert_relative_eq!(
            asb_bound_tlvfg(1e200, 1e200, 1.0),
            1e200 * (1.25f64.sqrt() - 1.0),
            max_relative = 1e-12
        );
        // V dt overflows: the bias is beyond f64 range.
        assert_eq!(asb_bound_tlvfg(1e300, 1e300, 1e10), f64::INFINITY);
        for x in [f64::NAN, -1.0, 0.0, 1e-300, 1e300, f64::INFINITY] {
            for y in [f64::NAN, -1.0, 0.0, 1e-300, 1.0, 1e300, f64::INFINITY] {
                assert!(!asb_lvfg(x, y, 1.0).is_nan(), "{x} {y}");
                assert!(!asb_bound_tlvfg(x, y, 1.0).is_nan(), "{x} {y}");
            }
        }
    }

    #[test]
    fn orbit_feasibility_from_turn_limits() {
        let mut limits = UavLimits::constant_speed(14.0, 30f64.to_radians());
        let r_min = 14.0 / 30f64.to_radians();
        assert_relative_eq!(min_orbit_radius_m(14.0, &limits), r_min, epsilon = 1e-12);
        assert!(!orbit_feasible(20.0, 14.0, &limits));
        assert!(orbit_feasible(r_min, 14.0, &limits));
        limits.min_turn_radius_m = Some(50.0);
        assert!(!orbit_feasible(40.0, 14.0, &limits));
        assert!(!orbit_feasible(f64::NAN, 14.0, &limits));
        limits.turn_rate_max_rad_s = 0.0;
        assert_eq!(min_orbit_radius_m(14.0, &limits), f64::INFINITY);
        assert_eq!(min_orbit_radius_m(0.0, &limits), 0.0);
    }
}
