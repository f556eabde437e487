//! Feasibility of the relative standoff orbit (eq. P2-P8 of [`crate::plus`]): the airspeed
//! schedule along the orbit, the heading rate it needs, and the plan (fly the orbit,
//! adapt its radius, hold station or minimise the drift).

use crate::math::sqrt;
use core::f64::consts::TAU;

use glam::DVec2;
use standoff_geometry::{angle_of, wrap_angle};

use crate::{GuidanceMode, OrbitDirection, UavLimits};

use super::phase_table::{PHASE_TANGENTS_CCW, PHASE_TANGENTS_CW, PHASES};
/// Downwind airspeeds tried by [`plan_orbit`] across the speed band.
const SPEED_STEPS: usize = 16;

/// Airspeed band `[lo, hi]` of the limits (`lo <= hi`, both finite and non-negative).
pub(crate) fn speed_band(limits: &UavLimits) -> (f64, f64) {
    let hi = limits.clamp_speed(f64::MAX);
    let lo = limits.clamp_speed(0.0).min(hi);
    (lo, hi)
}

/// Airspeed and relative speed at one phase of the orbit (eq. P7).
///
/// `t_hat` is the unit orbit tangent (direction of the relative velocity), `drift_vel`
/// the drift `d = wind - target_vel`, `rel_speed_m_s` the nominal relative speed `s0`.
/// The airspeed is `V = clamp(|s0 t_hat - d|, lo, hi)` and the relative speed the forward
/// root `s = d_t + sqrt(V^2 - d_n^2)` of `|s t_hat - d| = V`. `None` when the tangent
/// cannot be flown at that airspeed (`V < |d_n|`, or `s <= 0`).
pub(crate) fn schedule_at(
    t_hat: DVec2,
    drift_vel: DVec2,
    rel_speed_m_s: f64,
    lo: f64,
    hi: f64,
) -> Option<(f64, f64)> {
    let v = (rel_speed_m_s * t_hat - drift_vel).length().clamp(lo, hi);
    let d_t = drift_vel.dot(t_hat);
    let d_n = drift_vel.perp_dot(t_hat);
    let disc = (v - d_n.abs()) * (v + d_n.abs());
    if disc < 0.0 {
        return None;
    }
    let s = d_t + sqrt(disc);
    (s > 0.0 && s.is_finite()).then_some((v, s))
}

/// Heading rate needed on the relative orbit (eq. P5):
/// `theta_dot = sigma [ (s^2 / R) (s - d_t) - s_dot d_n ] / ((s - d_t)^2 + d_n^2)`,
/// at the point `p = R e_r` whose orbit tangent is `t_hat = sigma e_r^perp`, for relative
/// speed `s`, its rate `s_dot` and constant drift `d` (`d_t = d . t_hat`, `d_n = d . e_r`).
///
/// Edges: zero when the air velocity `s t_hat - d` is zero (no heading defined) or the
/// radius is not positive; non-finite input gives 0.
#[cfg(test)]
pub fn heading_rate_rad_s(
    radius_m: f64,
    rel_pos_dir: DVec2,
    rel_speed_m_s: f64,
    rel_accel_m_s2: f64,
    drift_vel: DVec2,
    direction: OrbitDirection,
) -> f64 {
    let sigma = direction.sign();
    let e_r = rel_pos_dir.normalize_or_zero();
    let t_hat = sigma * e_r.perp();
    let (s, s_dot, d) = (rel_speed_m_s, rel_accel_m_s2, drift_vel);
    let d_t = d.dot(t_hat);
    let d_n = d.dot(e_r);
    let den = (s - d_t) * (s - d_t) + d_n * d_n;
    let w = sigma * ((s * s / radius_m) * (s - d_t) - s_dot * d_n) / den;
    if radius_m > 0.0 && den > 0.0 && w.is_finite() {
        w
    } else {
        0.0
    }
}

/// Feasibility ratio of the relative orbit of radius 1 m (eq. P8): the largest, over the
/// orbit, of the heading rate the orbit needs (eq. P4-P5, by central differences over
/// 240 phases, one of them exactly downwind) divided by the turn-rate limit at the
/// airspeed flown there ([`UavLimits::turn_rate_limit_rad_s`]).
///
/// The heading rate scales as `1 / R` for a fixed schedule, so an orbit of radius `R`
/// needs `orbit_turn_ratio / R` of the turn limit and can be flown iff
/// `R >= orbit_turn_ratio`: the returned value is the smallest feasible radius (m).
///
/// Edges: `+inf` when some phase cannot be flown at all (eq. P7 gives no airspeed) or the
/// turn-rate limit is zero; a non-finite drift counts as zero.
#[cfg(test)]
pub fn orbit_turn_ratio(
    drift_vel: DVec2,
    rel_speed_m_s: f64,
    direction: OrbitDirection,
    limits: &UavLimits,
) -> f64 {
    OrbitSamples::new(drift_vel, rel_speed_m_s, direction, limits).exact_ratio()
}

/// Phase step of the samples (rad).
const DPHI: f64 = TAU / PHASES as f64;

/// Unit orbit tangents at the sampled phases relative to the drift axis,
/// `from_angle(sigma dphi j)`, for `j` in `0..PHASES` (240 phases sampled by
/// [`orbit_turn_ratio`]): constants ([`super::phase_table`]) equal, bit for bit, to that
/// expression evaluated at run time.
fn phase_tangents(direction: OrbitDirection) -> &'static [DVec2; PHASES] {
    match direction {
        OrbitDirection::Ccw => &PHASE_TANGENTS_CCW,
        OrbitDirection::Cw => &PHASE_TANGENTS_CW,
    }
}

/// One sampled phase of the orbit: air velocity `s t_hat - d` (m/s), airspeed (m/s),
/// relative speed `s` (m/s) and `1 / s`.
#[derive(Clone, Copy, Default)]
struct PhasePoint {
    air_vel: DVec2,
    airspeed_m_s: f64,
    rel_speed_m_s: f64,
    inv_rel_speed: f64,
}

/// A [`PhasePoint`] and the heading of its air velocity, computed when first needed.
#[derive(Clone, Copy)]
struct Phase {
    point: PhasePoint,
    heading: Option<f64>,
}

impl Phase {
    fn new(point: PhasePoint) -> Self {
        Self {
            point,
            heading: None,
        }
    }

    /// `angle_of(air_vel)` (rad).
    fn heading(&mut self) -> f64 {
        *self
            .heading
            .get_or_insert_with(|| angle_of(self.point.air_vel))
    }
}

/// The sampled relative orbit of one schedule (drift `d`, nominal relative speed `s0`):
/// what [`orbit_turn_ratio`] evaluates ([`Self::exact_ratio`]), and a cheap lower bound of
/// it ([`Self::downwind_ratio`]).
struct OrbitSamples<'a> {
    drift_vel: DVec2,
    rel_speed_m_s: f64,
    band: (f64, f64),
    axis: DVec2,
    tangents: &'static [DVec2; PHASES],
    limits: &'a UavLimits,
}

impl<'a> OrbitSamples<'a> {
    /// The samples for drift `drift_vel` (a non-finite drift counts as zero).
    fn new(
        drift_vel: DVec2,
        rel_speed_m_s: f64,
        direction: OrbitDirection,
        limits: &'a UavLimits,
    ) -> Self {
        let d = if drift_vel.is_finite() {
            drift_vel
        } else {
            DVec2::ZERO
        };
        Self {
            drift_vel: d,
            rel_speed_m_s,
            band: speed_band(limits),
            axis: d.try_normalize().unwrap_or(DVec2::X),
            tangents: phase_tangents(direction),
            limits,
        }
    }

    /// Phase `j` (`j = 0` downwind), or `None` when it cannot be flown ([`schedule_at`]).
    fn point(&self, j: usize) -> Option<PhasePoint> {
        let t_hat = self.tangents[j].rotate(self.axis);
        let d = self.drift_vel;
        let (lo, hi) = self.band;
        schedule_at(t_hat, d, self.rel_speed_m_s, lo, hi).map(|(v, s)| PhasePoint {
            air_vel: s * t_hat - d,
            airspeed_m_s: v,
            rel_speed_m_s: s,
            inv_rel_speed: 1.0 / s,
        })
    }

    /// Needed heading rate over the turn-rate limit at `cur`, by central differences of
    /// the air-velocity headings of its neighbours (may be non-finite).
    fn ratio(&self, prev: (f64, &PhasePoint), cur: &PhasePoint, next: (f64, &PhasePoint)) -> f64 {
        let ((th_prev, prev), (th_next, next)) = (prev, next);
        // Time over the two half-intervals at radius 1 (mean of 1/s over each interval).
        let dt = 0.5 * DPHI * (prev.inv_rel_speed + 2.0 / cur.rel_speed_m_s + next.inv_rel_speed);
        let rate = wrap_angle(th_next - th_prev).abs() / dt;
        let limit = self.limits.turn_rate_limit_rad_s(cur.airspeed_m_s);
        if rate == 0.0 { 0.0 } else { rate / limit }
    }

    /// Whether [`Self::ratio`] at `cur` is certainly at most `worst`, decided without the
    /// headings (no `atan2`). The ratio is the turn between the neighbours' air velocities
    /// `a`, `b` over `dt limit`, and that turn is at most its tangent `|a x b| / (a . b)`;
    /// the test `|a x b| (1 + 1e-6) + 1e-12 (a . b) <= worst dt limit (a . b) (1 - 1e-6)`
    /// leaves margins far above every rounding involved (the headings' `atan2` and wrap,
    /// `dt` from `2 (1 / s)` here, these products: all below 1e-13). That holds in the
    /// range checked, every quantity within 1e-50..1e50 and a turn under 60 degrees;
    /// outside it the answer is `false` (the phase is evaluated).
    fn ratio_at_most(
        &self,
        prev: &PhasePoint,
        cur: &PhasePoint,
        next: &PhasePoint,
        worst: f64,
    ) -> bool {
        let (a, b) = (prev.air_vel, next.air_vel);
        let cross = a.perp_dot(b).abs();
        let dot = a.dot(b);
        // At least |a| |b|; with dot >= scale / 2 the turn is under 60 degrees.
        let scale = 0.5 * (a.length_squared() + b.length_squared());
        let dt = 0.5 * DPHI * (prev.inv_rel_speed + 2.0 * cur.inv_rel_speed + next.inv_rel_speed);
        let limit = self.limits.turn_rate_limit_rad_s(cur.airspeed_m_s);
        let sane = |x: f64| (1e-50..=1e50).contains(&x);
        sane(scale)
            && sane(dt)
            && sane(limit)
            && sane(worst)
            && dot >= 0.5 * scale
            && cross * (1.0 + 1e-6) + 1e-12 * dot <= worst * dt * limit * dot * (1.0 - 1e-6)
    }

    /// [`orbit_turn_ratio`]: the largest ratio over all phases, `+inf` when a phase
    /// cannot be flown or a ratio is not finite. The phases that [`Self::ratio_at_most`]
    /// shows cannot raise the maximum so far are skipped (downwind, phase 0, where the
    /// heading rate usually peaks, comes first): the result is the same, bit for bit.
    fn exact_ratio(&self) -> f64 {
        // Phases in a window of three (previous, current, next), each computed once; the
        // first and last are kept for the wrap-around. A phase that cannot be flown gives
        // `+inf` whenever it is met, as a non-finite ratio does: the same result as
        // computing every phase first, with 0.3 KB of stack instead of 13 KB.
        let (Some(last), Some(first)) = (self.point(PHASES - 1), self.point(0)) else {
            return f64::INFINITY;
        };
        let Some(second) = self.point(1) else {
            return f64::INFINITY;
        };
        let (mut prev, mut cur, mut next) =
            (Phase::new(last), Phase::new(first), Phase::new(second));
        let mut worst: f64 = 0.0;
        for j in 0..PHASES {
            if !self.ratio_at_most(&prev.point, &cur.point, &next.point, worst) {
                let (th_prev, th_next) = (prev.heading(), next.heading());
                let ratio = self.ratio((th_prev, &prev.point), &cur.point, (th_next, &next.point));
                if !ratio.is_finite() {
                    return f64::INFINITY;
                }
                worst = worst.max(ratio);
            }
            if j + 1 < PHASES {
                let after = match (j + 2) % PHASES {
                    0 => first,
                    k if k == PHASES - 1 => last,
                    k => match self.point(k) {
                        Some(point) => point,
                        None => return f64::INFINITY,
                    },
                };
                (prev, cur, next) = (cur, next, Phase::new(after));
            }
        }
        worst
    }

    /// The ratio at the downwind phase alone (phase 0, where the heading rate usually
    /// peaks): a lower bound of [`Self::exact_ratio`], and equal to it when `+inf` (a
    /// neighbour cannot be flown or the ratio is not finite).
    fn downwind_ratio(&self) -> f64 {
        let (Some(prev), Some(cur), Some(next)) =
            (self.point(PHASES - 1), self.point(0), self.point(1))
        else {
            return f64::INFINITY;
        };
        let ratio = self.ratio(
            (angle_of(prev.air_vel), &prev),
            &cur,
            (angle_of(next.air_vel), &next),
        );
        if ratio.is_finite() {
            ratio
        } else {
            f64::INFINITY
        }
    }
}

/// Lower bound (m) on the radius of any orbit about a target drifting at `drift_m_s`
/// relative to the air (`|wind - target velocity|`), whatever the airspeed schedule: no
/// smaller circle can be flown exactly.
///
/// Derivation (eq. P9 of [`crate::TangentLyapunovPlus`]): at the downwind
/// point the air velocity is `(s - D) t_hat` with `s - D >= speed_min` and the heading rate
/// is `s^2 / (R (s - D))`, so `R >= min_{s >= D + v_min} s^2 / ((s - D) w_max)`; for
/// `D <= v_min` this is `(D + v_min)^2 / (v_min w_max)`.
///
/// `w_max` is the turn-rate limit at `v_min` (the slowest airspeed; with a minimum turn
/// radius it is the binding one). Edges: `+inf` for a zero turn rate or `v_min = D = 0`.
///
/// ```
/// use standoff_guidance::UavLimits;
/// use standoff_guidance::forward_orbit_radius_bound_m;
/// let limits = UavLimits { speed_min_m_s: 10.0, speed_max_m_s: 20.0,
///     turn_rate_max_rad_s: 30f64.to_radians(), min_turn_radius_m: None };
/// // A target at 5 m/s in calm air: no forward orbit below 42.97 m.
/// let r = forward_orbit_radius_bound_m(5.0, &limits);
/// assert!((r - 225.0 / (10.0 * 30f64.to_radians())).abs() < 1e-9);
/// ```
pub fn forward_orbit_radius_bound_m(drift_m_s: f64, limits: &UavLimits) -> f64 {
    let (lo, _) = speed_band(limits);
    let dd = if drift_m_s.is_finite() {
        drift_m_s.abs()
    } else {
        0.0
    };
    // s^2 / (s - D) is smallest at s = 2 D; the constraint is s >= D + lo.
    let s = (dd + lo).max(2.0 * dd);
    let v = s - dd;
    let w = limits.turn_rate_limit_rad_s(v);
    let r = s * s / (v * w);
    if r.is_finite() { r } else { f64::INFINITY }
}

/// What [`plan_orbit`] decided for the current drift.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct OrbitPlan {
    /// What the law does ([`GuidanceMode`]).
    pub mode: GuidanceMode,
    /// Radius of the orbit flown (m): the requested one, or the adapted one.
    pub radius_m: f64,
    /// Nominal relative speed `s0` along the orbit (m/s, eq. P7).
    pub rel_speed_m_s: f64,
    /// Smallest feasible radius with that schedule (m, [`orbit_turn_ratio`]); `+inf`
    /// when no forward orbit can be flown.
    pub min_radius_m: f64,
    /// Estimated excursion of a station hold (m, eq. P10): 0 when the drift is within the
    /// airspeed band, `(v_min - |d|) pi / w_lim(v_min)` below it, `+inf` when not
    /// computed (nominal orbit, or drift above the band).
    pub hold_excursion_m: f64,
}

/// Plans the orbit for drift `drift_vel = wind - target_vel` (eq. P8, P10-P11):
///
/// - `|d| > speed_max`: [`GuidanceMode::MinimumDrift`] (no orbit, no station).
/// - Otherwise the downwind airspeeds `v_min + k (v_max - v_min) / 15` are tried in turn
///   (relative speed `s0 = |d| + v_dw`, eq. P7): the first, i.e. slowest, that flies the
///   requested radius gives [`GuidanceMode::Nominal`]. For a stationary target in calm
///   air that is `v_min`, the paper's desired speed for a target slower than the UAV.
/// - If none does and `|d| >= v_min`: [`GuidanceMode::StationKeeping`] (an upwind station
///   on the circle can be held with airspeed `|d|`). Also when `|d| < v_min` but the
///   hold's excursion `(v_min - |d|) pi / w_lim(v_min)` (eq. P10: relative speed at least
///   `v_min - |d|` over a half-turn) is smaller than the adapted orbit's excess radius.
/// - Else [`GuidanceMode::RadiusAdapted`] with the smallest feasible radius over the
///   schedules tried (if none is finite: [`GuidanceMode::MinimumDrift`]).
///
/// Each schedule is first bounded by its downwind ratio; only the schedules that can
/// decide the plan are evaluated over all phases, so the plan is the one a full
/// evaluation of every schedule gives, bit for bit, at a fraction of the cost.
///
/// Edges: a non-finite drift counts as zero; a NaN or negative radius as 0.
pub fn plan_orbit(
    radius_m: f64,
    direction: OrbitDirection,
    drift_vel: DVec2,
    limits: &UavLimits,
) -> OrbitPlan {
    let d = if drift_vel.is_finite() {
        drift_vel
    } else {
        DVec2::ZERO
    };
    let radius = if radius_m > 0.0 { radius_m } else { 0.0 };
    let dd = d.length();
    let (lo, hi) = speed_band(limits);
    let no_orbit = |mode| OrbitPlan {
        mode,
        radius_m: radius,
        rel_speed_m_s: 0.0,
        min_radius_m: f64::INFINITY,
        hold_excursion_m: f64::INFINITY,
    };
    if dd > hi || hi == 0.0 {
        return no_orbit(GuidanceMode::MinimumDrift);
    }
    // Pass 1, slowest schedule first: the first that flies the requested radius is the
    // nominal orbit. A schedule whose downwind ratio alone exceeds the radius cannot, and
    // is kept with that lower bound of its ratio for pass 2 (usually it is the ratio).
    let steps = if lo == hi { 1 } else { SPEED_STEPS };
    let mut tried = [(f64::INFINITY, 0.0); SPEED_STEPS]; // (lower bound of min radius, s0)
    let mut n_tried = 0;
    for k in 0..steps {
        let v_dw = lo + (hi - lo) * k as f64 / (SPEED_STEPS - 1) as f64;
        let s0 = dd + v_dw;
        if s0 <= 0.0 {
            continue;
        }
        let samples = OrbitSamples::new(d, s0, direction, limits);
        let mut r_min = samples.downwind_ratio();
        if r_min <= radius {
            r_min = samples.exact_ratio();
            if r_min <= radius {
                return OrbitPlan {
                    mode: GuidanceMode::Nominal,
                    radius_m: radius,
                    rel_speed_m_s: s0,
                    min_radius_m: r_min,
                    hold_excursion_m: f64::INFINITY,
                };
            }
        }
        tried[n_tried] = (r_min, s0);
        n_tried += 1;
    }
    let best = best_schedule(&tried[..n_tried], direction, d, limits);
    let (best_r, best_s0) = best.unwrap_or((f64::INFINITY, 0.0));
    let hold = |hold_excursion_m| OrbitPlan {
        mode: GuidanceMode::StationKeeping,
        radius_m: radius,
        rel_speed_m_s: best_s0,
        min_radius_m: best_r,
        hold_excursion_m,
    };
    if dd >= lo {
        return hold(0.0);
    }
    // Below v_min the hold cannot be exact: the relative speed is at least v_min - D, and
    // each turn-around (half a turn, pi / w) carries the UAV about (v_min - D) pi / w off
    // station. Hold station when that is less than the adapted orbit's excess radius.
    let w_lo = limits.turn_rate_limit_rad_s(lo);
    let hold_excursion = (lo - dd) * core::f64::consts::PI / w_lo;
    let adapted_excess = best.map_or(f64::INFINITY, |(r, _)| r - radius);
    if hold_excursion.is_finite() && hold_excursion < adapted_excess {
        return hold(hold_excursion);
    }
    match best {
        Some((r_min, s0)) if r_min.is_finite() => OrbitPlan {
            mode: GuidanceMode::RadiusAdapted { radius_m: r_min },
            radius_m: r_min,
            rel_speed_m_s: s0,
            min_radius_m: r_min,
            hold_excursion_m: hold_excursion,
        },
        _ => no_orbit(GuidanceMode::MinimumDrift),
    }
}

/// The schedule with the smallest min radius among `tried` (`(lower bound of its min
/// radius, s0)`, slowest first, as left by [`plan_orbit`]'s first pass), the slowest among
/// equals, as `(exact min radius, s0)`; `None` when nothing was tried.
///
/// The schedule with the smallest bound is evaluated exactly first; any other can only
/// beat the best so far if its bound is not above it, and only those are evaluated.
fn best_schedule(
    tried: &[(f64, f64)],
    direction: OrbitDirection,
    d: DVec2,
    limits: &UavLimits,
) -> Option<(f64, f64)> {
    let exact = |s0| OrbitSamples::new(d, s0, direction, limits).exact_ratio();
    let mut start = 0;
    for (i, &(bound, _)) in tried.iter().enumerate() {
        if bound < tried[start].0 {
            start = i;
        }
    }
    let &(_, start_s0) = tried.get(start)?;
    let (mut best_i, mut best_r) = (start, exact(start_s0));
    for (i, &(bound, s0)) in tried.iter().enumerate() {
        if i == start || bound > best_r {
            continue;
        }
        let r = exact(s0);
        if r < best_r || (r == best_r && i < best_i) {
            (best_i, best_r) = (i, r);
        }
    }
    Some((best_r, tried[best_i].1))
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_abs_diff_eq;

    use crate::plus::tests::band_limits;

    #[test]
    fn phase_table_is_from_angle() {
        // The constants are what the table built at first use held: the expression
        // evaluated at run time, bit for bit, in both directions.
        for dir in [OrbitDirection::Ccw, OrbitDirection::Cw] {
            let sigma = dir.sign();
            for (j, t) in phase_tangents(dir).iter().enumerate() {
                let runtime = DVec2::from_angle(sigma * DPHI * j as f64);
                assert_eq!(
                    (t.x.to_bits(), t.y.to_bits()),
                    (runtime.x.to_bits(), runtime.y.to_bits()),
                    "{dir:?} phase {j}"
                );
            }
        }
    }

    #[test]
    fn p5_matches_the_heading_of_a_flown_relative_circle() {
        // s(phi) = 14 + 3 sin(phi), drift (2, -4), R = 40: integrate phi and compare the
        // closed form with the numerical derivative of the air-velocity heading.
        let (r, d) = (40.0, DVec2::new(2.0, -4.0));
        for dir in [OrbitDirection::Ccw, OrbitDirection::Cw] {
            let sigma = dir.sign();
            let speed = |phi: f64| 14.0 + 3.0 * phi.sin();
            let heading = |phi: f64| {
                let t_hat = sigma * DVec2::from_angle(phi).perp();
                angle_of(speed(phi) * t_hat - d)
            };
            for k in 0..12 {
                let phi = 0.5 * k as f64;
                let s = speed(phi);
                let phi_dot = sigma * s / r;
                let s_dot = 3.0 * phi.cos() * phi_dot;
                let h = 1e-6;
                let numeric = wrap_angle(heading(phi + h) - heading(phi - h)) / (2.0 * h) * phi_dot;
                let closed = heading_rate_rad_s(r, DVec2::from_angle(phi), s, s_dot, d, dir);
                assert_abs_diff_eq!(closed, numeric, epsilon = 1e-6);
            }
        }
    }

    #[test]
    fn constant_relative_speed_matches_closed_form_p6() {
        // |d| = 5, s0 = 15: airspeed 10..20, inside the band, so s is constant and the
        // worst heading rate is s^2 / (R (s - D)) at the downwind point (eq. P6).
        let w = 30f64.to_radians();
        for dir in [OrbitDirection::Ccw, OrbitDirection::Cw] {
            for d in [DVec2::new(-5.0, 0.0), DVec2::new(3.0, 4.0)] {
                let r = orbit_turn_ratio(d, 15.0, dir, &band_limits());
                assert_abs_diff_eq!(r, 225.0 / (10.0 * w), epsilon = 1e-3 * r);
            }
        }
    }

    #[test]
    fn constant_airspeed_matches_the_ground_speed_formula() {
        // Constant airspeed V in drift D: heading rate s chi_dot / (a . t) is largest
        // downwind, (V + D)^2 / (R V).
        let limits = UavLimits::constant_speed(14.0, 30f64.to_radians());
        let r = orbit_turn_ratio(DVec2::new(0.0, 2.0), 16.0, OrbitDirection::Ccw, &limits);
        assert_abs_diff_eq!(r, 256.0 / (14.0 * 30f64.to_radians()), epsilon = 1e-3 * r);
    }

    #[test]
    fn bound_p9_is_a_lower_bound_of_every_schedule() {
        let limits = band_limits();
        for dd in [0.0, 2.0, 5.0, 7.0, 9.5] {
            let bound = forward_orbit_radius_bound_m(dd, &limits);
            for k in 0..20 {
                let s0 = dd + 10.0 + k as f64;
                let r = orbit_turn_ratio(DVec2::new(dd, 0.0), s0, OrbitDirection::Ccw, &limits);
                assert!(r >= bound * (1.0 - 1e-3), "D {dd} s0 {s0}: {r} < {bound}");
            }
        }
    }

    #[test]
    fn plan_picks_the_mode_by_drift() {
        let l = band_limits();
        let ccw = OrbitDirection::Ccw;
        // Calm: orbit at the minimum speed (paper's desired speed rule).
        let p = plan_orbit(30.0, ccw, DVec2::ZERO, &l);
        assert_eq!(p.mode, GuidanceMode::Nominal);
        assert_abs_diff_eq!(p.rel_speed_m_s, 10.0, epsilon = 1e-12);
        // Target at 5 m/s: 30 m cannot be flown, the adapted radius is the P9 bound.
        let p = plan_orbit(30.0, ccw, DVec2::new(-5.0, 0.0), &l);
        let GuidanceMode::RadiusAdapted { radius_m } = p.mode else {
            panic!("{p:?}")
        };
        assert_abs_diff_eq!(radius_m, 225.0 / (10.0 * 30f64.to_radians()), epsilon = 0.1);
        // Wind 13 m/s: station keeping; 22 m/s: minimum drift.
        let p = plan_orbit(30.0, ccw, DVec2::new(13.0, 0.0), &l);
        assert_eq!(p.mode, GuidanceMode::StationKeeping);
        let p = plan_orbit(30.0, ccw, DVec2::new(0.0, -22.0), &l);
        assert_eq!(p.mode, GuidanceMode::MinimumDrift);
    }

    /// The per-call evaluation `orbit_turn_ratio` had before the tangent table and the
    /// early exit: every phase, `from_angle` each time, all points before any ratio.
    fn reference_turn_ratio(d: DVec2, s0: f64, direction: OrbitDirection, l: &UavLimits) -> f64 {
        let (lo, hi) = speed_band(l);
        let axis = d.try_normalize().unwrap_or(DVec2::X);
        let dphi = TAU / PHASES as f64;
        let mut pts = Vec::new();
        for j in 0..PHASES {
            let t_hat = DVec2::from_angle(direction.sign() * dphi * j as f64).rotate(axis);
            let Some((v, s)) = schedule_at(t_hat, d, s0, lo, hi) else {
                return f64::INFINITY;
            };
            pts.push((angle_of(s * t_hat - d), v, s));
        }
        let mut worst: f64 = 0.0;
        for j in 0..PHASES {
            let (th_prev, _, s_prev) = pts[(j + PHASES - 1) % PHASES];
            let (_, v, s) = pts[j];
            let (th_next, _, s_next) = pts[(j + 1) % PHASES];
            let dt = 0.5 * dphi * (1.0 / s_prev + 2.0 / s + 1.0 / s_next);
            let rate = wrap_angle(th_next - th_prev).abs() / dt;
            let limit = l.turn_rate_limit_rad_s(v);
            let ratio = if rate == 0.0 { 0.0 } else { rate / limit };
            if !ratio.is_finite() {
                return f64::INFINITY;
            }
            worst = worst.max(ratio);
        }
        worst
    }

    fn some_limits() -> [UavLimits; 3] {
        let mut min_radius = band_limits();
        min_radius.min_turn_radius_m = Some(40.0);
        [
            band_limits(),
            min_radius,
            UavLimits::constant_speed(14.0, 30f64.to_radians()),
        ]
    }

    fn some_drifts() -> Vec<DVec2> {
        let mut drifts = vec![DVec2::ZERO];
        for (i, dd) in [0.5, 3.0, 5.0, 9.0, 9.999, 10.0, 11.0, 13.0, 16.0, 19.9]
            .iter()
            .enumerate()
        {
            drifts.push(*dd * DVec2::from_angle(0.7 * i as f64 - 2.0));
        }
        drifts
    }

    #[test]
    fn skipping_phases_keeps_the_ratio_bit_for_bit() {
        // A dense grid of drifts and schedules, some infeasible, some clamped, for limits
        // with a speed band, a minimum turn radius, a band down to 0 and one speed.
        let mut limits = some_limits().to_vec();
        limits.push(UavLimits {
            speed_min_m_s: 0.0,
            ..band_limits()
        });
        for l in &limits {
            for m in 0..30 {
                for i in 0..12 {
                    let d = 0.7 * m as f64 * DVec2::from_angle(0.55 * i as f64 + 0.1);
                    for ds in [0.0, 5.0, 10.0, 15.0, 20.0, 25.0] {
                        let s0 = d.length() + ds;
                        for dir in [OrbitDirection::Ccw, OrbitDirection::Cw] {
                            let exact = reference_turn_ratio(d, s0, dir, l);
                            let r = orbit_turn_ratio(d, s0, dir, l);
                            assert_eq!(r.to_bits(), exact.to_bits(), "{d} {s0} {dir:?} {l:?}");
                        }
                    }
                }
            }
        }
    }

    #[test]
    fn downwind_ratio_is_a_lower_bound_exact_when_infinite() {
        for l in some_limits() {
            for d in some_drifts() {
                for dir in [OrbitDirection::Ccw, OrbitDirection::Cw] {
                    for s0 in [d.length() + 10.0, d.length() + 14.0, 21.0] {
                        let exact = reference_turn_ratio(d, s0, dir, &l);
                        let r = OrbitSamples::new(d, s0, dir, &l).downwind_ratio();
                        assert!(r <= exact, "{d} {s0} {dir:?}: {r} > {exact}");
                        if r == f64::INFINITY {
                            assert_eq!(exact, f64::INFINITY);
                        }
                    }
                }
            }
        }
    }

    #[test]
    fn plan_matches_a_brute_force_scan_of_every_schedule() {
        for l in some_limits() {
            let (lo, hi) = speed_band(&l);
            for d in some_drifts() {
                for dir in [OrbitDirection::Ccw, OrbitDirection::Cw] {
                    for radius in [0.0, 30.0, 45.0, 60.0, 250.0] {
                        // Every schedule in full: the first (slowest) that flies the radius,
                        // else the smallest min radius (the slowest among equals).
                        let mut nominal = None;
                        let mut best: Option<(f64, f64)> = None;
                        let steps = if lo == hi { 1 } else { SPEED_STEPS };
                        for k in 0..steps {
                            let v_dw = lo + (hi - lo) * k as f64 / (SPEED_STEPS - 1) as f64;
                            let s0 = d.length() + v_dw;
                            let r = reference_turn_ratio(d, s0, dir, &l);
                            if r <= radius && nominal.is_none() {
                                nominal = Some((r, s0));
                            }
                            if best.is_none_or(|(b, _)| r < b) {
                                best = Some((r, s0));
                            }
                        }
                        let p = plan_orbit(radius, dir, d, &l);
                        let got = (p.min_radius_m.to_bits(), p.rel_speed_m_s.to_bits());
                        let bits = |(r, s0): (f64, f64)| (r.to_bits(), s0.to_bits());
                        let case = format!("{d} {dir:?} R {radius} {l:?}: {p:?}");
                        match (p.mode, nominal) {
                            (GuidanceMode::Nominal, Some(n)) => assert_eq!(got, bits(n), "{case}"),
                            (GuidanceMode::MinimumDrift, None) => {
                                assert!(best.is_none_or(|(b, _)| b == f64::INFINITY), "{case}")
                            }
                            (_, None) => assert_eq!(got, bits(best.unwrap()), "{case}"),
                            _ => panic!("{case}: nominal {nominal:?}"),
                        }
                    }
                }
            }
        }
    }

    #[test]
    fn degenerate_limits_and_drift() {
        let mut l = band_limits();
        l.turn_rate_max_rad_s = 0.0;
        let p = plan_orbit(30.0, OrbitDirection::Cw, DVec2::new(1.0, 0.0), &l);
        assert_eq!(p.mode, GuidanceMode::MinimumDrift);
        let p = plan_orbit(f64::NAN, OrbitDirection::Cw, DVec2::NAN, &band_limits());
        assert!(p.radius_m.is_finite());
        assert!(
            orbit_turn_ratio(DVec2::NAN, 10.0, OrbitDirection::Ccw, &band_limits()).is_finite()
        );
        assert_eq!(
            forward_orbit_radius_bound_m(0.0, &UavLimits::constant_speed(0.0, 1.0)),
            f64::INFINITY
        );
    }

    #[test]
    fn turn_ratio_in_calm_air_is_the_turn_radius() {
        // Calm air, stationary target, 14 m/s: the turn-limit radius V / w.
        let limits = UavLimits::constant_speed(14.0, 30f64.to_radians());
        let r_min = orbit_turn_ratio(DVec2::ZERO, 14.0, OrbitDirection::Ccw, &limits);
        assert!((r_min - 14.0 / 30f64.to_radians()).abs() < 1e-9);
    }

    #[test]
    fn heading_rate_in_calm_air_follows_the_orbit() {
        // Calm air: the heading turns with the orbit, s / R.
        let w = heading_rate_rad_s(30.0, DVec2::X, 15.0, 0.0, DVec2::ZERO, OrbitDirection::Ccw);
        assert!((w - 0.5).abs() < 1e-12);
    }
}
