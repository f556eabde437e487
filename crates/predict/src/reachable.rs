//! The UAV's reachable region in one planning cycle and candidate destinations sampled
//! uniformly over its area (eq. 11, section 3.3.2).
//!
//! Two models of the end points after a horizon `T` (the planning cycle), for every speed
//! `V` in `[speed_min, speed_max]` and turn rate `|w| <= w(V) = min(turn_rate_max,
//! V / min_turn_radius)`:
//!
//! - [`ReachableModel::HeadingThenMove`]: turn by `delta = w T` first, then fly straight for
//!   `T`: `p + V T (cos(theta + delta), sin(theta + delta))`, eq. 11. The region is an
//!   annular sector. It is *exact* for the simulator's heading-then-move Euler step when the
//!   planning cycle is one sample (`planning_cycle_s == dt_s`, as in the paper).
//! - [`ReachableModel::ConstantTurnRate`]: fly an arc at constant `V` and `w` for `T`: the
//!   end point is at distance `V T sinc(w T / 2)` in the direction `theta + w T / 2`.
//!   Turning is capped at one full revolution (`|w| T <= 2 pi`) per cycle.
//!
//! In wind, [`ReachableRegion::with_wind`] shifts the region by the wind times the horizon.
//!
//! # Sampling
//!
//! Both regions are star-shaped about the UAV, described in polar coordinates `(rho, psi)`
//! about it. Candidates are drawn uniformly in area by rejection: `psi` uniform over the
//! widest turn, `V^2` uniform between the squared limits (which makes `rho` proportional to
//! `V` have the area density `rho drho`), rejected when the turn is not allowed at that
//! speed, and for the arcs accepted with probability `sinc(psi)^2` (the area of the slice at
//! `psi` scales with the square of its radial extent). When the region has no area it is
//! sampled uniformly by length instead: along the radial segment when no turn is possible,
//! along the end-point curve when the speed is fixed (arc length), or the single point.

use std::f64::consts::{PI, TAU};

use glam::DVec2;
use rand::Rng;
use rand_pcg::Pcg64;

use crate::error::{PredictError, finite, non_negative, range};

/// Which manoeuvres define the reachable region (see the [module docs](self)).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum ReachableModel {
    /// Turn first, then straight flight (eq. 11): an annular sector.
    #[default]
    HeadingThenMove,
    /// Constant speed and turn rate over the whole cycle: circular arcs.
    ConstantTurnRate,
}

/// The UAV's speed and turn limits, as in `standoff_guidance::UavLimits`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ReachLimits {
    /// Lowest airspeed, m/s.
    pub speed_min_m_s: f64,
    /// Highest airspeed, m/s.
    pub speed_max_m_s: f64,
    /// Highest turn rate, rad/s.
    pub turn_rate_max_rad_s: f64,
    /// Smallest turn radius, m, if it limits the turn rate (`w <= V / R`).
    pub min_turn_radius_m: Option<f64>,
}

impl ReachLimits {
    /// Turn-rate limit at speed `V`: `min(turn_rate_max, V / min_turn_radius)` (eq. 2's
    /// `|w| <= V / R`). A zero minimum turn radius does not limit.
    pub fn turn_rate_limit_rad_s(&self, speed_m_s: f64) -> f64 {
        match self.min_turn_radius_m {
            Some(r) if r > 0.0 => self.turn_rate_max_rad_s.min(speed_m_s / r),
            _ => self.turn_rate_max_rad_s,
        }
    }
}

/// The set of positions the UAV can reach in one planning cycle of `horizon_s`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ReachableRegion {
    uav_pos: DVec2,
    /// Ground displacement of the air mass over the horizon (wind times horizon), m.
    drift: DVec2,
    heading_rad: f64,
    limits: ReachLimits,
    horizon_s: f64,
    model: ReachableModel,
}

/// Upper bound of proposals per sample before the sampler gives up and returns the
/// straight-ahead point at a random admissible speed (never reached in practice: the worst
/// acceptance rate is above 10 %).
const MAX_PROPOSALS: usize = 10_000;

/// `sin(x) / x`, with its limit 1 at 0.
fn sinc(x: f64) -> f64 {
    if x.abs() < 1e-8 { 1.0 } else { x.sin() / x }
}

/// Derivative of [`sinc`].
fn sinc_prime(x: f64) -> f64 {
    if x.abs() < 1e-4 {
        -x / 3.0
    } else {
        (x * x.cos() - x.sin()) / (x * x)
    }
}

impl ReachableRegion {
    /// A validated reachable region for a UAV at `uav_pos` heading `heading_rad`.
    ///
    /// # Errors
    /// [`PredictError`] when the position or heading is not finite, a speed or the turn rate
    /// is negative or not finite, `speed_min > speed_max`, the minimum turn radius is
    /// negative, or `horizon_s` is negative or not finite.
    ///
    /// ```
    /// use glam::DVec2;
    /// use standoff_predict::reachable::{ReachLimits, ReachableModel, ReachableRegion};
    /// let limits = ReachLimits {
    ///     speed_min_m_s: 10.0, speed_max_m_s: 14.0,
    ///     turn_rate_max_rad_s: 30f64.to_radians(), min_turn_radius_m: None,
    /// };
    /// let region = ReachableRegion::new(DVec2::ZERO, 0.0, limits, 1.0, ReachableModel::HeadingThenMove)?;
    /// let mut rng = <rand_pcg::Pcg64 as rand::SeedableRng>::seed_from_u64(1);
    /// let candidates = region.sample(50, &mut rng);
    /// assert_eq!(candidates.len(), 50);
    /// assert!(candidates.iter().all(|&c| region.contains(c, 1e-9)));
    /// # Ok::<(), standoff_predict::PredictError>(())
    /// ```
    pub fn new(
        uav_pos: DVec2,
        heading_rad: f64,
        limits: ReachLimits,
        horizon_s: f64,
        model: ReachableModel,
    ) -> Result<Self, PredictError> {
        finite("uav_pos", uav_pos)?;
        finite("heading_rad", DVec2::new(heading_rad, 0.0))?;
        non_negative("speed_min_m_s", limits.speed_min_m_s)?;
        non_negative("speed_max_m_s", limits.speed_max_m_s)?;
        range("speed_m_s", limits.speed_min_m_s, limits.speed_max_m_s)?;
        non_negative("turn_rate_max_rad_s", limits.turn_rate_max_rad_s)?;
        if let Some(r) = limits.min_turn_radius_m {
            non_negative("min_turn_radius_m", r)?;
        }
        non_negative("horizon_s", horizon_s)?;
        Ok(Self {
            uav_pos,
            drift: DVec2::ZERO,
            heading_rad,
            limits,
            horizon_s,
            model,
        })
    }

    /// The UAV position the region is about.
    pub fn uav_pos(&self) -> DVec2 {
        self.uav_pos
    }

    /// The same region in a constant wind `wind_vel` (m/s): speeds are airspeeds, and the
    /// air mass carries every end point by `wind_vel * horizon_s` (exact for both models,
    /// as for the simulator's step `p += dt (V e(theta) + wind)`). A non-finite wind is
    /// ignored.
    ///
    /// ```
    /// use glam::DVec2;
    /// use standoff_predict::reachable::{ReachLimits, ReachableModel, ReachableRegion};
    /// let limits = ReachLimits {
    ///     speed_min_m_s: 14.0, speed_max_m_s: 14.0, turn_rate_max_rad_s: 0.0, min_turn_radius_m: None,
    /// };
    /// let calm = ReachableRegion::new(DVec2::ZERO, 0.0, limits, 2.0, ReachableModel::HeadingThenMove)?;
    /// let windy = calm.with_wind(DVec2::new(0.0, 5.0));
    /// let mut rng = <rand_pcg::Pcg64 as rand::SeedableRng>::seed_from_u64(1);
    /// assert_eq!(windy.sample(1, &mut rng), vec![DVec2::new(28.0, 10.0)]);
    /// assert_eq!(windy.uav_pos(), DVec2::ZERO);
    /// # Ok::<(), standoff_predict::PredictError>(())
    /// ```
    pub fn with_wind(mut self, wind_vel: DVec2) -> Self {
        self.drift = if wind_vel.is_finite() {
            wind_vel * self.horizon_s
        } else {
            DVec2::ZERO
        };
        self
    }

    /// Largest turn angle (rad, before capping) at speed `V` over the horizon.
    fn turn_angle(&self, speed_m_s: f64) -> f64 {
        let cap = match self.model {
            ReachableModel::HeadingThenMove => PI,
            ReachableModel::ConstantTurnRate => TAU,
        };
        (self.limits.turn_rate_limit_rad_s(speed_m_s) * self.horizon_s).min(cap)
    }

    /// Polar angle limit of the region at speed `V`: `delta` for eq. 11, `w T / 2` for arcs.
    fn psi_limit(&self, speed_m_s: f64) -> f64 {
        match self.model {
            ReachableModel::HeadingThenMove => self.turn_angle(speed_m_s),
            ReachableModel::ConstantTurnRate => 0.5 * self.turn_angle(speed_m_s),
        }
    }

    /// Radial profile: distance of the end point at polar angle `psi` per unit `V T`.
    fn profile(&self, psi: f64) -> f64 {
        match self.model {
            ReachableModel::HeadingThenMove => 1.0,
            ReachableModel::ConstantTurnRate => sinc(psi),
        }
    }

    /// End point for speed `V` and polar angle `psi` (relative to the heading).
    fn point(&self, speed_m_s: f64, psi: f64) -> DVec2 {
        let rho = speed_m_s * self.horizon_s * self.profile(psi);
        let a = self.heading_rad + psi;
        self.uav_pos + self.drift + rho * DVec2::new(a.cos(), a.sin())
    }

    /// Whether `p` is in the region, up to `tol_m` (m) radially and `tol_m / rho` in angle.
    pub fn contains(&self, p: DVec2, tol_m: f64) -> bool {
        let rel = p - self.uav_pos - self.drift;
        let rho = rel.length();
        let t = self.horizon_s;
        let (v_min, v_max) = (self.limits.speed_min_m_s, self.limits.speed_max_m_s);
        if rho <= tol_m {
            return v_min * t <= tol_m;
        }
        let rel_heading = rel.y.atan2(rel.x) - self.heading_rad;
        let psi = (rel_heading + PI).rem_euclid(TAU) - PI;
        let ang_tol = tol_m / rho;
        let profile = self.profile(psi).max(0.0);
        if profile * t <= 0.0 {
            return false;
        }
        // Speed that ends at this distance in this direction.
        let v = rho / (profile * t);
        let v_tol = tol_m / (profile * t);
        if v < v_min - v_tol || v > v_max + v_tol {
            return false;
        }
        let v_c = v.clamp(v_min, v_max);
        psi.abs() <= self.psi_limit(v_c) + ang_tol
    }

    /// `count` candidate destinations drawn uniformly over the region's area (by length
    /// when it has none; see the [module docs](self)). Deterministic for a given `rng` state.
    pub fn sample(&self, count: usize, rng: &mut Pcg64) -> Vec<DVec2> {
        let mut out = Vec::with_capacity(count);
        self.sample_into(count, rng, &mut out);
        out
    }

    /// [`ReachableRegion::sample`] appending into `out` (cleared first).
    pub fn sample_into(&self, count: usize, rng: &mut Pcg64, out: &mut Vec<DVec2>) {
        out.clear();
        let (v_min, v_max) = (self.limits.speed_min_m_s, self.limits.speed_max_m_s);
        let psi_max = self.psi_limit(v_max);
        let no_area_speed = v_max - v_min <= 1e-12 * v_max.max(1.0);
        let no_area_turn = psi_max <= 0.0;
        for _ in 0..count {
            let p = if self.horizon_s == 0.0 || v_max == 0.0 {
                self.uav_pos + self.drift
            } else if no_area_turn {
                // Radial segment: uniform in length, i.e. in speed.
                self.point(rng.random_range(v_min..=v_max), 0.0)
            } else if no_area_speed {
                self.sample_curve(v_max, psi_max, rng)
            } else {
                self.sample_area(v_min, v_max, psi_max, rng)
            };
            out.push(p);
        }
    }

    /// Uniform in area over the region with `V` in `[v_min, v_max]`.
    fn sample_area(&self, v_min: f64, v_max: f64, psi_max: f64, rng: &mut Pcg64) -> DVec2 {
        let (v2_min, v2_max) = (v_min * v_min, v_max * v_max);
        let mut speed = v_max;
        for _ in 0..MAX_PROPOSALS {
            let psi = rng.random_range(-psi_max..=psi_max);
            speed = rng.random_range(v2_min..=v2_max).sqrt();
            if psi.abs() > self.psi_limit(speed) {
                continue;
            }
            let accept = match self.model {
                ReachableModel::HeadingThenMove => true,
                ReachableModel::ConstantTurnRate => {
                    let s = sinc(psi);
                    rng.random::<f64>() < s * s
                }
            };
            if accept {
                return self.point(speed, psi);
            }
        }
        self.point(speed, 0.0)
    }

    /// Uniform in length along the end-point curve of speed `speed`.
    fn sample_curve(&self, speed: f64, psi_max: f64, rng: &mut Pcg64) -> DVec2 {
        for _ in 0..MAX_PROPOSALS {
            let psi = rng.random_range(-psi_max..=psi_max);
            let accept = match self.model {
                ReachableModel::HeadingThenMove => true,
                ReachableModel::ConstantTurnRate => {
                    // Arc-length density |d(rho e_psi)/d psi| / (V T) = sqrt(s^2 + s'^2) <= 1.
                    let (s, ds) = (sinc(psi), sinc_prime(psi));
                    rng.random::<f64>() < (s * s + ds * ds).sqrt()
                }
            };
            if accept {
                return self.point(speed, psi);
            }
        }
        self.point(speed, 0.0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_abs_diff_eq;
    use rand::SeedableRng;

    fn limits(v_min: f64, v_max: f64, w_deg: f64, r_min: Option<f64>) -> ReachLimits {
        ReachLimits {
            speed_min_m_s: v_min,
            speed_max_m_s: v_max,
            turn_rate_max_rad_s: w_deg.to_radians(),
            min_turn_radius_m: r_min,
        }
    }

    #[test]
    fn annular_sector_samples_are_uniform_in_area() {
        // Sector between radii 5 and 15 over +-90 deg: the share of samples with radius
        // below r must be (r^2 - 25) / (225 - 25); the share left of the heading 1/2.
        let region = ReachableRegion::new(
            DVec2::new(3.0, -2.0),
            0.3,
            limits(5.0, 15.0, 90.0, None),
            1.0,
            ReachableModel::HeadingThenMove,
        )
        .unwrap();
        let mut rng = Pcg64::seed_from_u64(4);
        let n = 40_000;
        let pts = region.sample(n, &mut rng);
        assert!(pts.iter().all(|&p| region.contains(p, 1e-9)));
        let below_10 = pts
            .iter()
            .filter(|&&p| (p - region.uav_pos()).length() < 10.0)
            .count() as f64
            / n as f64;
        let expected = (100.0 - 25.0) / (225.0 - 25.0);
        let se = (expected * (1.0 - expected) / n as f64).sqrt();
        assert!(
            (below_10 - expected).abs() < 4.0 * se,
            "{below_10} vs {expected}"
        );
    }

    #[test]
    fn arc_region_samples_are_uniform_in_area() {
        // Compare the share of samples in a test disc with its area share, both measured by
        // an independent uniform sampling of the bounding box filtered by `contains`.
        let region = ReachableRegion::new(
            DVec2::ZERO,
            0.0,
            limits(8.0, 14.0, 60.0, None),
            3.0,
            ReachableModel::ConstantTurnRate,
        )
        .unwrap();
        let mut rng = Pcg64::seed_from_u64(5);
        let n = 40_000;
        let pts = region.sample(n, &mut rng);
        assert!(pts.iter().all(|&p| region.contains(p, 1e-6)));
        let probe_c = DVec2::new(30.0, 15.0);
        let in_probe = |p: DVec2| (p - probe_c).length() < 8.0;
        let share = pts.iter().filter(|&&p| in_probe(p)).count() as f64 / n as f64;
        let (mut inside, mut inside_probe) = (0usize, 0usize);
        for _ in 0..400_000 {
            let p = DVec2::new(rng.random_range(-5.0..45.0), rng.random_range(-45.0..45.0));
            if region.contains(p, 0.0) {
                inside += 1;
                inside_probe += usize::from(in_probe(p));
            }
        }
        let expected = inside_probe as f64 / inside as f64;
        assert!(expected > 0.02, "probe must overlap the region: {expected}");
        let se = (expected * (1.0 - expected) / n as f64).sqrt()
            + (expected * (1.0 - expected) / inside as f64).sqrt();
        assert!((share - expected).abs() < 4.0 * se, "{share} vs {expected}");
    }

    #[test]
    fn min_turn_radius_narrows_slow_turns() {
        // With R = 20 m, at 10 m/s the turn rate is 0.5 rad/s, at 20 m/s 1 rad/s (cap).
        let l = limits(10.0, 20.0, 1.0f64.to_degrees(), Some(20.0));
        assert_abs_diff_eq!(l.turn_rate_limit_rad_s(10.0), 0.5, epsilon = 1e-12);
        assert_abs_diff_eq!(l.turn_rate_limit_rad_s(20.0), 1.0, epsilon = 1e-12);
        let region =
            ReachableRegion::new(DVec2::ZERO, 0.0, l, 1.0, ReachableModel::HeadingThenMove)
                .unwrap();
        let mut rng = Pcg64::seed_from_u64(6);
        for p in region.sample(5000, &mut rng) {
            let psi = p.y.atan2(p.x).abs();
            let v = p.length();
            assert!(psi <= (v / 20.0).min(1.0) + 1e-9, "psi {psi} at v {v}");
        }
        assert!(!region.contains(DVec2::new(10.0 * 0.7f64.cos(), 10.0 * 0.7f64.sin()), 1e-9));
    }

    #[test]
    fn zero_area_regions_sample_by_length() {
        let mut rng = Pcg64::seed_from_u64(7);
        // Fixed speed: an arc of radius 14 m about the UAV, uniform in angle.
        let arc = ReachableRegion::new(
            DVec2::ZERO,
            0.0,
            limits(14.0, 14.0, 30.0, None),
            1.0,
            ReachableModel::HeadingThenMove,
        )
        .unwrap();
        let pts = arc.sample(20_000, &mut rng);
        assert!(pts.iter().all(|p| (p.length() - 14.0).abs() < 1e-9));
        let left = pts.iter().filter(|p| p.y > 0.0).count() as f64 / 20_000.0;
        assert!((left - 0.5).abs() < 0.02);
        // No turn: a segment, uniform in speed.
        let seg = ReachableRegion::new(
            DVec2::ZERO,
            PI / 2.0,
            limits(0.0, 10.0, 0.0, None),
            1.0,
            ReachableModel::ConstantTurnRate,
        )
        .unwrap();
        let pts = seg.sample(20_000, &mut rng);
        assert!(
            pts.iter()
                .all(|p| p.x.abs() < 1e-9 && (0.0..=10.0).contains(&p.y))
        );
        let low = pts.iter().filter(|p| p.y < 5.0).count() as f64 / 20_000.0;
        assert!((low - 0.5).abs() < 0.02);
        // Zero horizon: the UAV position.
        let still = ReachableRegion::new(
            DVec2::new(1.0, 2.0),
            0.0,
            limits(10.0, 14.0, 30.0, None),
            0.0,
            ReachableModel::ConstantTurnRate,
        )
        .unwrap();
        assert!(
            still
                .sample(3, &mut rng)
                .iter()
                .all(|&p| p == DVec2::new(1.0, 2.0))
        );
    }

    #[test]
    fn wind_shifts_the_region() {
        let calm = ReachableRegion::new(
            DVec2::new(5.0, 5.0),
            1.0,
            limits(8.0, 14.0, 45.0, None),
            2.0,
            ReachableModel::ConstantTurnRate,
        )
        .unwrap();
        let wind = DVec2::new(-3.0, 4.0);
        let windy = calm.with_wind(wind);
        let mut rng_a = Pcg64::seed_from_u64(8);
        let mut rng_b = Pcg64::seed_from_u64(8);
        for (a, b) in calm
            .sample(500, &mut rng_a)
            .into_iter()
            .zip(windy.sample(500, &mut rng_b))
        {
            assert_abs_diff_eq!((b - a - 2.0 * wind).length(), 0.0, epsilon = 1e-9);
            assert!(windy.contains(b, 1e-9));
            assert!(calm.contains(a, 1e-9));
        }
        assert_eq!(windy.uav_pos(), calm.uav_pos());
        assert_eq!(calm.with_wind(DVec2::NAN), calm);
    }

    #[test]
    fn arc_curve_density_bound_holds() {
        // The rejection probability sqrt(sinc^2 + sinc'^2) must not exceed 1 on [-pi, pi].
        for k in 0..=2000 {
            let psi = -PI + TAU * k as f64 / 2000.0;
            let (s, ds) = (sinc(psi), sinc_prime(psi));
            assert!((s * s + ds * ds).sqrt() <= 1.0 + 1e-12);
        }
    }

    #[test]
    fn rejects_bad_limits() {
        let bad = [
            limits(15.0, 10.0, 30.0, None),
            limits(-1.0, 10.0, 30.0, None),
            limits(1.0, f64::NAN, 30.0, None),
            limits(1.0, 10.0, -30.0, None),
            limits(1.0, 10.0, 30.0, Some(-2.0)),
        ];
        for l in bad {
            assert!(
                ReachableRegion::new(DVec2::ZERO, 0.0, l, 1.0, ReachableModel::default()).is_err()
            );
        }
        let ok = limits(1.0, 10.0, 30.0, None);
        assert!(
            ReachableRegion::new(DVec2::ZERO, 0.0, ok, -1.0, ReachableModel::default()).is_err()
        );
        assert!(
            ReachableRegion::new(DVec2::ZERO, f64::NAN, ok, 1.0, ReachableModel::default())
                .is_err()
        );
    }
}
