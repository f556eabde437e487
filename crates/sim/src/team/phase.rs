//! The coordination laws on the standoff circle: the phase law (eq. T1-T4) and DCF (eq. T5).
//!
//! Angles are phases about the reference point (the target or its estimate), measured in
//! the direction of flight (`sign = +1` counter-clockwise, `-1` clockwise), in rad. A gap
//! is the phase from a member forward to the one ahead of it, in `[0, 2 pi)`.
//! `docs/equations.md` gives the equations and the argument why the spacing converges.

use core::f64::consts::TAU;

use glam::DVec2;
use standoff_guidance::UavLimits;

/// Phase of a UAV at `rel_pos` (UAV minus reference) in the direction of flight (eq. T1):
/// `sign * atan2(y, x)`, in (-pi, pi]; 0 at the reference itself.
pub(crate) fn phase_rad(rel_pos: DVec2, sign: f64) -> f64 {
    sign * rel_pos.y.atan2(rel_pos.x)
}

/// Angular rate about the reference in the direction of flight (rad/s, eq. T1):
/// `sign * (r x v) / |r|^2`; 0 at the reference.
pub(crate) fn phase_rate_rad_s(rel_pos: DVec2, rel_vel: DVec2, sign: f64) -> f64 {
    let r2 = rel_pos.length_squared();
    if r2 > 0.0 {
        sign * rel_pos.perp_dot(rel_vel) / r2
    } else {
        0.0
    }
}

/// `x.rem_euclid(2 pi)`, bit for bit, without its `fmod` when `|x| < 2 pi` (phases and their
/// differences nearly always are): there `x % 2 pi` is `x` exactly.
pub(crate) fn rem_tau(x: f64) -> f64 {
    if (0.0..TAU).contains(&x) {
        x
    } else if x < 0.0 && x > -TAU {
        x + TAU
    } else {
        x.rem_euclid(TAU)
    }
}

/// The gap from a member at phase `behind_rad` forward to one at `ahead_rad`, in `[0, 2 pi)`.
pub(crate) fn gap_rad(ahead_rad: f64, behind_rad: f64) -> f64 {
    let g = rem_tau(ahead_rad - behind_rad);
    if g.is_finite() { g } else { 0.0 }
}

/// `x` within `[lo, hi]` (`hi` wins when `lo > hi`); never panics, unlike `f64::clamp`.
pub(crate) fn clamp(x: f64, lo: f64, hi: f64) -> f64 {
    x.max(lo).min(hi)
}

/// What a coordination law asks of one UAV for the next command.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Shape {
    /// Airspeed (m/s), within the UAV's band; `None`: the law's own.
    pub airspeed_m_s: Option<f64>,
    /// Radius of the circle to fly (m).
    pub radius_m: f64,
}

/// The gap errors of one UAV: its gap ahead minus the wanted one, and the same for the
/// gap behind it (rad); `None` where that neighbour is not known.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub(crate) struct GapErrors {
    /// Error of the gap to the member ahead.
    pub ahead_rad: Option<f64>,
    /// Error of the gap from the member behind.
    pub behind_rad: Option<f64>,
}

impl GapErrors {
    /// `e_ahead - e_behind` (eq. T2), each missing side counted as 0; `None` when both are
    /// missing.
    fn difference_rad(self) -> Option<f64> {
        match (self.ahead_rad, self.behind_rad) {
            (None, None) => None,
            (a, b) => Some(a.unwrap_or(0.0) - b.unwrap_or(0.0)),
        }
    }
}

/// The range of speeds along the circle's tangent `t_hat` (m/s, relative to the
/// reference) that an airspeed in `[v_lo, v_hi]` gives when the relative velocity points
/// along `t_hat` (eq. T4, the wind triangle of eq. 9-10): the relative velocity is
/// `v_air + wind - target_vel`, so the airspeed for tangential speed `s` is
/// `|s t_hat + a|` with `a = target_vel - wind`.
///
/// Returns `(s_lo, s_hi)`, `s_lo <= s_hi`; both `-(t_hat . a)` (the slowest reachable)
/// when even `v_hi` cannot cancel the cross component of `a`.
pub(crate) fn tangential_speed_range(t_hat: DVec2, a: DVec2, v_lo: f64, v_hi: f64) -> (f64, f64) {
    let along = t_hat.dot(a);
    let cross2 = (a.length_squared() - along * along).max(0.0);
    let root = |v: f64| (v * v - cross2).max(0.0).sqrt();
    (-along + root(v_lo), -along + root(v_hi))
}

/// The airspeed for speed `s_m_s` along `t_hat` relative to the reference (eq. T4).
pub(crate) fn airspeed_for(t_hat: DVec2, a: DVec2, s_m_s: f64) -> f64 {
    (s_m_s * t_hat + a).length()
}

/// The speed along the circle that every member can fly at every phase (eq. T3):
/// `clamp(v_nom, v_min + |a|, v_max - |a|)`, the middle of the band when that interval is
/// empty (`|a| > (v_max - v_min) / 2`: no common angular rate exists and the radius
/// modulation takes up the difference).
pub(crate) fn common_speed_m_s(v_nom: f64, limits: &UavLimits, a: DVec2) -> f64 {
    let (lo, hi) = (
        limits.speed_min_m_s + a.length(),
        limits.speed_max_m_s - a.length(),
    );
    if lo <= hi {
        clamp(v_nom, lo, hi)
    } else {
        0.5 * (limits.speed_min_m_s + limits.speed_max_m_s)
    }
}

/// The radii a coordination law may ask for about a standoff radius `r_m` (m): from
/// `max(r / 2, 1.1 v_max / w_lim(v_max))` (a circle the UAV can turn at full speed) to
/// `1.5 r`; the standoff radius itself when that interval is empty.
pub(crate) fn radius_bounds_m(r_m: f64, limits: &UavLimits) -> (f64, f64) {
    let v = limits.speed_max_m_s;
    let w = limits.turn_rate_limit_rad_s(v);
    let turn = if w > 0.0 { 1.1 * v / w } else { f64::INFINITY };
    let lo = (0.5 * r_m).max(turn);
    let hi = 1.5 * r_m;
    if lo <= hi { (lo, hi) } else { (r_m, r_m) }
}

/// Inputs of one UAV's coordination at one sample.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Situation {
    /// UAV minus reference (m).
    pub rel_pos: DVec2,
    /// `target_vel - wind` (m/s) for the wind triangle (eq. T4).
    pub a: DVec2,
    /// The direction the UAV's law wants the relative velocity in (its field at
    /// `rel_pos`, a unit vector or zero).
    pub course: DVec2,
    /// Direction of flight: `+1` counter-clockwise, `-1` clockwise.
    pub sign: f64,
    /// Standoff radius (m).
    pub radius_m: f64,
    /// The UAV's nominal airspeed (m/s).
    pub v_nom_m_s: f64,
    /// Speed and turn limits.
    pub limits: UavLimits,
    /// The sample period (s).
    pub dt_s: f64,
}

/// The phase law (eq. T2-T4): the angular rate `w* = W + k/2 (e_ahead - e_behind)` about
/// the common rate `W = atan(s0 dt / R) / dt` (eq. T3; `s0 / R` as `dt -> 0`), flown as the
/// airspeed that sweeps `w* dt` in one sampled step from the UAV's range `|r|` (within
/// `[R/2, 3R/2]`) along the law's course, through the wind triangle (eq. T4). Where that
/// airspeed leaves the band, the saturated speed flies and the radius is scaled by the
/// share of the wanted speed it reaches (within [`radius_bounds_m`]). Without any
/// neighbour known: the common rate.
pub(crate) fn phase_law(s: &Situation, errors: GapErrors, gain_1_s: f64) -> Shape {
    let r = s.radius_m;
    let s0 = common_speed_m_s(s.v_nom_m_s, &s.limits, s.a);
    // The rate the common speed gives on the sampled circle: a chord of `s0 dt` along the
    // tangent at range R sweeps `atan(s0 dt / R)`.
    let w0 = if r > 0.0 && s.dt_s > 0.0 {
        (s0 * s.dt_s / r).atan() / s.dt_s
    } else {
        0.0
    };
    let w = w0 + 0.5 * gain_1_s * errors.difference_rad().unwrap_or(0.0);
    let t_hat = s.sign * s.rel_pos.normalize_or_zero().perp();
    if t_hat == DVec2::ZERO {
        return Shape {
            airspeed_m_s: None,
            radius_m: r,
        };
    }
    // The relative velocity flies along the law's course; its part along the tangent sets
    // the angular rate. A course mostly across the circle (the approach) counts as the
    // tangent.
    let along = s.course.dot(t_hat);
    let (dir, cos) = if along > MIN_COURSE_ALONG_TANGENT {
        (s.course, along)
    } else {
        (t_hat, 1.0)
    };
    let (q_lo, q_hi) =
        tangential_speed_range(dir, s.a, s.limits.speed_min_m_s, s.limits.speed_max_m_s);
    // The relative speed along `dir` that sweeps `w dt` about the reference in one sampled
    // step from the UAV's range `rho` (within half and one and a half radii: far out, the
    // approach sets the range, not the law): the step is a straight chord, so at
    // `r1 = r0 + q dt dir` the swept angle is `atan(q dt f_t / (rho + q dt f_r))`, with
    // `f_t`, `f_r` the tangential and radial parts of `dir`.
    let rho = clamp(s.rel_pos.length(), 0.5 * r, 1.5 * r);
    let f_r = dir.dot(s.rel_pos.normalize_or_zero());
    let swept = w * s.dt_s;
    let tan = swept.tan();
    let denom = s.dt_s * (cos - tan * f_r);
    let want = if swept > 0.0 && swept < 1.2 && denom > 1e-9 {
        rho * tan / denom
    } else {
        w * rho / cos
    };
    let q = clamp(want, q_lo.min(q_hi), q_hi);
    let (lo, hi) = radius_bounds_m(r, &s.limits);
    // Saturated: the circle on which the saturated speed gives the wanted rate.
    let radius_m = if (q - want).abs() <= 1e-9 {
        r
    } else if want > 0.0 && q > 0.0 {
        clamp(r * q / want, lo, hi)
    } else {
        hi
    };
    let v = s.limits.clamp_speed(airspeed_for(dir, s.a, q));
    Shape {
        airspeed_m_s: v.is_finite().then_some(v),
        radius_m,
    }
}

/// Below this cosine between the law's course and the circle's tangent (an approach across
/// the circle) the phase law plans along the tangent.
const MIN_COURSE_ALONG_TANGENT: f64 = 0.3;

/// Paparazzi's distributed circular formation (eq. T5, de Marina et al. 2017): the circle of
/// radius `R + u`, `u = -k (e_ahead - e_behind)` (m; `k` in m/rad), within
/// [`radius_bounds_m`], at the law's own airspeed. Without any neighbour known: `R`.
pub(crate) fn dcf(s: &Situation, errors: GapErrors, gain_m_rad: f64) -> Shape {
    let (lo, hi) = radius_bounds_m(s.radius_m, &s.limits);
    let u = -gain_m_rad * errors.difference_rad().unwrap_or(0.0);
    let radius_m = clamp(s.radius_m + u, lo, hi);
    Shape {
        airspeed_m_s: None,
        radius_m: if radius_m.is_finite() {
            radius_m
        } else {
            s.radius_m
        },
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;
    use core::f64::consts::{FRAC_PI_2, PI};

    use crate::team::tests::band_10_20 as limits;

    fn situation(rel_pos: DVec2, a: DVec2) -> Situation {
        Situation {
            rel_pos,
            a,
            course: rel_pos.normalize_or_zero().perp(),
            sign: 1.0,
            radius_m: 60.0,
            v_nom_m_s: 14.0,
            limits: limits(),
            dt_s: 1e-3,
        }
    }

    #[test]
    fn phases_and_gaps_run_in_the_direction_of_flight() {
        assert_relative_eq!(
            phase_rad(DVec2::new(0.0, 5.0), 1.0),
            FRAC_PI_2,
            epsilon = 1e-12
        );
        assert_relative_eq!(
            phase_rad(DVec2::new(0.0, 5.0), -1.0),
            -FRAC_PI_2,
            epsilon = 1e-12
        );
        assert_relative_eq!(gap_rad(0.1, -0.1), 0.2, epsilon = 1e-12);
        assert_relative_eq!(gap_rad(-0.1, 0.1), TAU - 0.2, epsilon = 1e-12);
        assert_eq!(gap_rad(f64::NAN, 0.0), 0.0);
        // Counter-clockwise on a 60 m circle at 15 m/s: 0.25 rad/s.
        let rate = phase_rate_rad_s(DVec2::new(60.0, 0.0), DVec2::new(0.0, 15.0), 1.0);
        assert_relative_eq!(rate, 0.25, epsilon = 1e-12);
        assert_eq!(phase_rate_rad_s(DVec2::ZERO, DVec2::X, 1.0), 0.0);
    }

    #[test]
    fn tangential_speeds_follow_the_wind_triangle() {
        // Calm, target at rest: the tangential speed is the airspeed.
        let (lo, hi) = tangential_speed_range(DVec2::Y, DVec2::ZERO, 10.0, 20.0);
        assert_relative_eq!(lo, 10.0, epsilon = 1e-12);
        assert_relative_eq!(hi, 20.0, epsilon = 1e-12);
        // Wind 5 m/s along the tangent (a = -wind): 5 m/s faster over the ground.
        let (lo, hi) = tangential_speed_range(DVec2::Y, DVec2::new(0.0, -5.0), 10.0, 20.0);
        assert_relative_eq!(lo, 15.0, epsilon = 1e-12);
        assert_relative_eq!(hi, 25.0, epsilon = 1e-12);
        // Cross wind 6 m/s: sqrt(V^2 - 36).
        let (lo, hi) = tangential_speed_range(DVec2::Y, DVec2::new(6.0, 0.0), 10.0, 20.0);
        assert_relative_eq!(lo, 8.0, epsilon = 1e-12);
        assert_relative_eq!(hi, 364f64.sqrt(), epsilon = 1e-12);
        // Every speed in the range is flown by an airspeed in the band.
        for s in [8.0, 12.0, 19.0] {
            let v = airspeed_for(DVec2::Y, DVec2::new(6.0, 0.0), s);
            assert!((10.0 - 1e-9..=20.0 + 1e-9).contains(&v), "{s} -> {v}");
        }
    }

    #[test]
    fn the_common_speed_is_feasible_on_the_whole_circle() {
        let l = limits();
        assert_relative_eq!(
            common_speed_m_s(14.0, &l, DVec2::ZERO),
            14.0,
            epsilon = 1e-12
        );
        // A 5 m/s target in a 10-20 m/s band: exactly 15 m/s is flyable at every phase.
        let a = DVec2::new(5.0, 0.0);
        assert_relative_eq!(common_speed_m_s(14.0, &l, a), 15.0, epsilon = 1e-12);
        for k in 0..64 {
            let t_hat = DVec2::from_angle(k as f64 * TAU / 64.0);
            let (lo, hi) = tangential_speed_range(t_hat, a, 10.0, 20.0);
            assert!(lo <= 15.0 + 1e-9 && 15.0 <= hi + 1e-9, "{k}: {lo} {hi}");
        }
        // No common rate: the band's middle.
        let fast = DVec2::new(7.0, 0.0);
        assert_relative_eq!(common_speed_m_s(14.0, &l, fast), 15.0, epsilon = 1e-12);
    }

    #[test]
    fn the_phase_law_speeds_up_a_uav_whose_gap_ahead_is_too_large() {
        let s = situation(DVec2::new(60.0, 0.0), DVec2::ZERO);
        let nominal = phase_law(&s, GapErrors::default(), 0.2);
        assert_eq!(nominal.radius_m, 60.0);
        assert_relative_eq!(nominal.airspeed_m_s.unwrap(), 14.0, epsilon = 1e-9);
        let small = GapErrors {
            ahead_rad: Some(0.1),
            behind_rad: Some(-0.1),
        };
        let faster = phase_law(&s, small, 0.2);
        // w* = 14/60 + 0.1 * 0.2 = 0.25333 rad/s: 15.2 m/s on the 60 m circle.
        assert_relative_eq!(faster.airspeed_m_s.unwrap(), 15.2, epsilon = 1e-4);
        assert_eq!(faster.radius_m, 60.0);
        // Saturated: maximum airspeed and a tighter circle for the rest of the rate.
        let large = GapErrors {
            ahead_rad: Some(PI),
            behind_rad: Some(-1.0),
        };
        let sat = phase_law(&s, large, 0.2);
        assert_relative_eq!(sat.airspeed_m_s.unwrap(), 20.0, epsilon = 1e-9);
        let (lo, _) = radius_bounds_m(60.0, &s.limits);
        assert!(
            sat.radius_m < 60.0 && sat.radius_m >= lo,
            "{}",
            sat.radius_m
        );
        // The other way: minimum airspeed and a wider circle.
        let slow = phase_law(
            &s,
            GapErrors {
                ahead_rad: Some(-2.0),
                behind_rad: None,
            },
            0.2,
        );
        assert_relative_eq!(slow.airspeed_m_s.unwrap(), 10.0, epsilon = 1e-9);
        assert!(slow.radius_m > 60.0);
    }

    #[test]
    fn dcf_flies_a_smaller_circle_to_catch_up() {
        let s = situation(DVec2::new(60.0, 0.0), DVec2::ZERO);
        let shape = dcf(
            &s,
            GapErrors {
                ahead_rad: Some(0.2),
                behind_rad: Some(-0.2),
            },
            10.0,
        );
        assert_relative_eq!(shape.radius_m, 56.0, epsilon = 1e-12);
        assert_eq!(shape.airspeed_m_s, None);
        assert_eq!(dcf(&s, GapErrors::default(), 10.0).radius_m, 60.0);
    }

    #[test]
    fn rem_tau_is_rem_euclid_bit_for_bit() {
        let mut x = -20.0f64;
        while x < 20.0 {
            for v in [x, -x, x.next_up(), x.next_down()] {
                assert_eq!(rem_tau(v).to_bits(), v.rem_euclid(TAU).to_bits(), "{v}");
            }
            x += 0.01;
        }
        for v in [
            0.0,
            -0.0,
            TAU,
            -TAU,
            PI,
            -PI,
            1e-300,
            -1e-300,
            f64::INFINITY,
            1e300,
        ] {
            assert_eq!(rem_tau(v).to_bits(), v.rem_euclid(TAU).to_bits(), "{v}");
        }
        assert!(rem_tau(f64::NAN).is_nan());
    }
}
