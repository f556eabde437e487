//! Expected probability of detection from weighted particles (eq. 17), with a pluggable
//! detection function `D(x)`; eq. 19 when `D` is 1 inside the field of view.

use glam::DVec2;

use crate::sensor::SensorModel;

/// A detection function `D(x)` of eq. 17: the probability that a sensor at `sensor_pos`
/// detects a target at `target_pos`, in `[0, 1]`. The integral of eq. 17 runs over the field
/// of view only, so [`expected_detection_probability`] never calls it for targets outside.
///
/// Closures `Fn(DVec2, DVec2) -> f64` implement it, so range-dependent resolution or
/// obscuration can be plugged in directly.
pub trait DetectionFunction {
    /// Probability of detection of a target at `target_pos` from `sensor_pos`.
    fn detection_probability(&self, sensor_pos: DVec2, target_pos: DVec2) -> f64;
}

impl<F: Fn(DVec2, DVec2) -> f64> DetectionFunction for F {
    fn detection_probability(&self, sensor_pos: DVec2, target_pos: DVec2) -> f64 {
        self(sensor_pos, target_pos)
    }
}

/// `D(x) = 1` everywhere (inside the field of view): eq. 17 becomes the particle count of
/// eq. 19.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct AlwaysDetect;

impl DetectionFunction for AlwaysDetect {
    fn detection_probability(&self, _sensor_pos: DVec2, _target_pos: DVec2) -> f64 {
        1.0
    }
}

/// The sensor model's constant P_d inside the field of view.
impl DetectionFunction for SensorModel {
    fn detection_probability(&self, _sensor_pos: DVec2, _target_pos: DVec2) -> f64 {
        self.detection_probability
    }
}

/// `E[P_d]` of eq. 17 estimated from weighted particles: `sum_i w_i D(x_i)` over the
/// particles inside the closed disc of `fov_radius_m` about `sensor_pos`, divided by the
/// total weight `sum_i w_i`. With [`AlwaysDetect`] and equal weights this is eq. 19,
/// `(1/N) sum_i [d(i) <= R_c]`.
///
/// Particles with a non-finite position or a weight that is not finite and positive are
/// ignored; values of `D` are clamped to `[0, 1]` (NaN counts as 0). Returns `0` when no
/// usable particle remains or the radius is NaN or negative.
///
/// ```
/// use glam::DVec2;
/// use standoff_predict::detection::{AlwaysDetect, expected_detection_probability};
/// let pts = [DVec2::ZERO, DVec2::new(5.0, 0.0), DVec2::new(50.0, 0.0), DVec2::new(0.0, 9.0)];
/// let w = [0.25; 4];
/// // Eq. 19: three of four particles within 10 m.
/// assert_eq!(expected_detection_probability(&pts, &w, DVec2::ZERO, 10.0, &AlwaysDetect), 0.75);
/// // A range-dependent D(x) = 1 - r / 10.
/// let d = |s: DVec2, t: DVec2| 1.0 - (t - s).length() / 10.0;
/// let p = expected_detection_probability(&pts, &w, DVec2::ZERO, 10.0, &d);
/// assert!((p - 0.25 * (1.0 + 0.5 + 0.1)).abs() < 1e-12);
/// ```
pub fn expected_detection_probability<D: DetectionFunction + ?Sized>(
    positions: &[DVec2],
    weights: &[f64],
    sensor_pos: DVec2,
    fov_radius_m: f64,
    detection: &D,
) -> f64 {
    if fov_radius_m.is_nan() || fov_radius_m < 0.0 {
        return 0.0;
    }
    let r2 = fov_radius_m * fov_radius_m;
    let (mut hit, mut total) = (0.0, 0.0);
    for (&p, &w) in positions.iter().zip(weights) {
        if !(p.is_finite() && w.is_finite() && w > 0.0) {
            continue;
        }
        total += w;
        if (p - sensor_pos).length_squared() <= r2 {
            let d = detection.detection_probability(sensor_pos, p);
            let d = if d.is_nan() { 0.0 } else { d.clamp(0.0, 1.0) };
            hit += w * d;
        }
    }
    if total > 0.0 && total.is_finite() {
        (hit / total).clamp(0.0, 1.0)
    } else {
        0.0
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_abs_diff_eq;

    #[test]
    fn sensor_pd_scales_the_count() {
        let pts = [DVec2::ZERO, DVec2::new(1.0, 1.0), DVec2::new(30.0, 0.0)];
        let w = [1.0, 1.0, 2.0];
        let sensor = SensorModel::new(10.0, 0.7, 1.0).unwrap();
        let p = expected_detection_probability(&pts, &w, DVec2::ZERO, 10.0, &sensor);
        assert_abs_diff_eq!(p, 0.7 * 2.0 / 4.0, epsilon = 1e-12);
    }

    #[test]
    fn bad_values_are_contained() {
        let pts = [DVec2::ZERO, DVec2::new(f64::NAN, 0.0), DVec2::new(1.0, 0.0)];
        let w = [1.0, 1.0, 1.0];
        let nan_d = |_: DVec2, t: DVec2| if t.x > 0.5 { f64::NAN } else { 3.0 };
        let p = expected_detection_probability(&pts, &w, DVec2::ZERO, 5.0, &nan_d);
        assert_abs_diff_eq!(p, 0.5, epsilon = 1e-12);
        assert_eq!(
            expected_detection_probability(&pts, &w, DVec2::ZERO, f64::NAN, &AlwaysDetect),
            0.0
        );
        assert_eq!(
            expected_detection_probability(&[], &[], DVec2::ZERO, 5.0, &AlwaysDetect),
            0.0
        );
    }
}
