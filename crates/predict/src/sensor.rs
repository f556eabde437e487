//! The UAV's sensor: a circular field of view, a detection probability and Gaussian
//! position noise; simulated observations.

use glam::DVec2;
use rand::Rng;
use rand_distr::StandardNormal;
use rand_pcg::Pcg64;

use crate::error::{PredictError, positive, probability};

/// Sensor model: the target can be seen only inside the field of view (a disc of
/// `fov_radius_m` about the UAV's ground position); when inside it is detected with
/// probability `detection_probability` (P_d) and its position is measured with independent
/// Gaussian noise of standard deviation `noise_std_m` on each axis.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SensorModel {
    /// Field-of-view radius on the ground, m (the paper's `R_c`).
    pub fov_radius_m: f64,
    /// Probability of detecting a target inside the field of view, P_d in `[0, 1]`.
    pub detection_probability: f64,
    /// Standard deviation of the measured position on each axis, m (> 0).
    pub noise_std_m: f64,
}

/// What the sensor reported in one look.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Observation {
    /// The target was detected at this measured position (m, world frame).
    Detection(DVec2),
    /// Nothing was detected in the field of view (the target is outside it, or hidden).
    Miss,
}

impl SensorModel {
    /// A validated sensor model.
    ///
    /// # Errors
    /// [`PredictError`] when `fov_radius_m` or `noise_std_m` is not finite and positive, or
    /// `detection_probability` is not in `[0, 1]`.
    ///
    /// ```
    /// use standoff_predict::SensorModel;
    /// assert!(SensorModel::new(80.0, 1.0, 2.0).is_ok());
    /// assert!(SensorModel::new(80.0, 1.2, 2.0).is_err());
    /// assert!(SensorModel::new(80.0, 1.0, 0.0).is_err());
    /// ```
    pub fn new(
        fov_radius_m: f64,
        detection_probability: f64,
        noise_std_m: f64,
    ) -> Result<Self, PredictError> {
        Ok(Self {
            fov_radius_m: positive("fov_radius_m", fov_radius_m)?,
            detection_probability: probability("detection_probability", detection_probability)?,
            noise_std_m: positive("noise_std_m", noise_std_m)?,
        })
    }

    /// Whether `target_pos` is inside the (closed) field of view centred at `uav_pos`.
    pub fn in_fov(&self, uav_pos: DVec2, target_pos: DVec2) -> bool {
        (target_pos - uav_pos).length_squared() <= self.fov_radius_m * self.fov_radius_m
    }

    /// Simulates one look: a [`Observation::Detection`] at the true position plus noise with
    /// probability P_d when the target is in the field of view, else [`Observation::Miss`].
    ///
    /// Draws one uniform number when the target is in view and two normal numbers on a
    /// detection; nothing when it is out of view.
    pub fn observe(&self, uav_pos: DVec2, target_pos: DVec2, rng: &mut Pcg64) -> Observation {
        if !self.in_fov(uav_pos, target_pos) {
            return Observation::Miss;
        }
        if rng.random::<f64>() >= self.detection_probability {
            return Observation::Miss;
        }
        let noise = DVec2::new(rng.sample(StandardNormal), rng.sample(StandardNormal));
        Observation::Detection(target_pos + self.noise_std_m * noise)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;

    #[test]
    fn outside_the_fov_is_always_a_miss() {
        let sensor = SensorModel::new(10.0, 1.0, 1.0).unwrap();
        let mut rng = Pcg64::seed_from_u64(1);
        for _ in 0..100 {
            assert_eq!(
                sensor.observe(DVec2::ZERO, DVec2::new(10.5, 0.0), &mut rng),
                Observation::Miss
            );
        }
    }

    #[test]
    fn detection_rate_matches_pd() {
        let sensor = SensorModel::new(10.0, 0.7, 1.0).unwrap();
        let mut rng = Pcg64::seed_from_u64(2);
        let n = 20_000;
        let hits = (0..n)
            .filter(|_| {
                matches!(
                    sensor.observe(DVec2::ZERO, DVec2::new(3.0, 4.0), &mut rng),
                    Observation::Detection(_)
                )
            })
            .count();
        let rate = hits as f64 / n as f64;
        // 4 standard errors of a binomial proportion.
        let se = (0.7f64 * 0.3 / n as f64).sqrt();
        assert!((rate - 0.7).abs() < 4.0 * se, "rate {rate}");
    }

    #[test]
    fn rejects_bad_parameters() {
        assert!(SensorModel::new(f64::NAN, 1.0, 1.0).is_err());
        assert!(SensorModel::new(10.0, -0.1, 1.0).is_err());
        assert!(SensorModel::new(10.0, 1.0, -1.0).is_err());
        let msg = SensorModel::new(10.0, 2.0, 1.0).unwrap_err().to_string();
        assert!(msg.contains("detection_probability") && msg.contains('2'));
    }
}
