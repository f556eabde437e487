//! Validation of `[predictor]`: particle counts, motion, and a trial construction.

use rand::SeedableRng;
use rand_pcg::Pcg64;
use standoff_predict::ReachableModel;

use super::{Checker, Rule};
use crate::file::PredictorFile;
use crate::limits;
use crate::locate::KeyPath;
use crate::scenario::{ParticleMotion, PredictorSettings, SimSettings, TargetSpec, UavConfig};
use crate::targets::build_target;
use crate::tracking::Tracker;

impl Checker<'_> {
    pub(super) fn predictor(
        &mut self,
        f: PredictorFile,
        p: &KeyPath,
        target: Option<&TargetSpec>,
        uavs: Option<&[UavConfig]>,
        sim: Option<&SimSettings>,
    ) -> Option<PredictorSettings> {
        let particles = self.int_or(
            f.particles,
            &p.key("particles"),
            1,
            limits::MAX_PARTICLES as i64,
            100,
        );
        let candidates = self.int_or(
            f.candidates,
            &p.key("candidates"),
            1,
            limits::MAX_CANDIDATES as i64,
            50,
        );
        let threshold = self.num_or(
            f.resample_threshold,
            &p.key("resample_threshold"),
            Rule::Within(0.0, 1.0),
            0.5,
        );
        let gate = self.num_or(f.gate_sigmas, &p.key("gate_sigmas"), Rule::Positive, 6.0);
        let pos_std = self.num_or(
            f.initial_position_std_m,
            &p.key("initial_position_std_m"),
            Rule::NonNegative,
            10.0,
        );
        let vel_std = self.num_or(
            f.initial_velocity_std_m_s,
            &p.key("initial_velocity_std_m_s"),
            Rule::NonNegative,
            1.0,
        );
        let reach_key = p.key("reachable_model");
        let reachable = match f.reachable_model.as_deref() {
            None | Some("heading-then-move") => Some(ReachableModel::HeadingThenMove),
            Some("constant-turn-rate") => Some(ReachableModel::ConstantTurnRate),
            Some(other) => {
                self.problem(
                    &reach_key,
                    format!(
                        "unknown reachable model {other:?}, expected \"heading-then-move\" \
                         or \"constant-turn-rate\""
                    ),
                );
                None
            }
        };
        let motion = self.particle_motion(&f, p, target?);
        if let (Some(n), Some(sim), Some(uavs)) = (particles, sim, uavs) {
            let updates = n
                .saturating_mul(sim.steps + 1)
                .saturating_mul(uavs.len() as u64);
            if updates > limits::MAX_PARTICLE_UPDATES {
                self.problem(
                    &p.key("particles"),
                    format!(
                        "{n} particles over {} samples and {} UAVs are {updates} particle \
                         updates, more than the limit of {}",
                        sim.steps + 1,
                        uavs.len(),
                        limits::MAX_PARTICLE_UPDATES
                    ),
                );
                return None;
            }
        }
        let settings = PredictorSettings {
            particles: usize::try_from(particles?).ok()?,
            candidates: usize::try_from(candidates?).ok()?,
            resample_threshold: threshold?,
            gate_sigmas: gate?,
            initial_position_std_m: pos_std?,
            initial_velocity_std_m_s: vel_std?,
            motion: motion?,
            reachable_model: reachable?,
        };
        // The predict crate has the final word: build each UAV's tracker once.
        let (target, uavs, sim) = (target?, uavs?, sim?);
        let mut ok = true;
        for (i, uav) in uavs.iter().enumerate() {
            let noise_key = KeyPath::root()
                .key("uavs")
                .index(i)
                .key("measurement_noise_std_m");
            if uav.measurement_noise_std_m <= 0.0 {
                self.problem(
                    &noise_key,
                    "must be > 0 with a [predictor] (the particle likelihood needs sensor noise)",
                );
                ok = false;
                continue;
            }
            let mut rng = Pcg64::seed_from_u64(0);
            let initial = match build_target(target, &mut rng) {
                Ok(t) => t.state(),
                Err(_) => return None, // reported with [target]
            };
            if let Err(e) = Tracker::new(&settings, target, initial, uav, sim, &mut rng) {
                self.problem(p, format!("for uavs[{i}]: {e}"));
                ok = false;
            }
        }
        ok.then_some(settings)
    }

    fn particle_motion(
        &mut self,
        f: &PredictorFile,
        p: &KeyPath,
        target: &TargetSpec,
    ) -> Option<ParticleMotion> {
        let key = p.key("motion");
        let is_road = matches!(target, TargetSpec::Road { .. });
        let road = match f.motion.as_deref() {
            None => is_road,
            Some("road") if is_road => true,
            Some("road") => {
                self.problem(
                    &key,
                    format!(
                        "\"road\" particles need a road target, the target model is {:?}",
                        target.model_key()
                    ),
                );
                return None;
            }
            Some("free-space") => false,
            Some(other) => {
                self.problem(
                    &key,
                    format!(
                        "unknown particle motion {other:?}, expected \"road\" or \"free-space\""
                    ),
                );
                return None;
            }
        };
        let noise_key = p.key("accel_noise_m_s_per_sqrt_s");
        let vmax_key = p.key("speed_max_m_s");
        if road {
            for (given, k) in [
                (f.accel_noise_m_s_per_sqrt_s.is_some(), &noise_key),
                (f.speed_max_m_s.is_some(), &vmax_key),
            ] {
                if given {
                    self.problem(
                        k,
                        "applies only to free-space particles (road particles move with the \
                         target's road motion)",
                    );
                    return None;
                }
            }
            return Some(ParticleMotion::Road);
        }
        // Free space: default to the target's own NCV parameters where it has them.
        let (noise_default, vmax_default) = match target {
            TargetSpec::NearlyConstantVelocity {
                accel_noise_m_s_per_sqrt_s,
                speed_max_m_s,
                ..
            } => (Some(*accel_noise_m_s_per_sqrt_s), Some(*speed_max_m_s)),
            _ => (None, None),
        };
        let noise = match (f.accel_noise_m_s_per_sqrt_s, noise_default) {
            (Some(v), _) => self.check(v, &noise_key, Rule::NonNegative),
            (None, Some(d)) => Some(d),
            (None, None) => {
                self.problem(
                    &noise_key,
                    "missing required key (free-space particles need it unless the target is \"ncv\")",
                );
                None
            }
        };
        let vmax = match (f.speed_max_m_s, vmax_default) {
            (Some(v), _) => self.check(v, &vmax_key, Rule::Positive),
            (None, Some(d)) => Some(d),
            (None, None) => {
                self.problem(
                    &vmax_key,
                    "missing required key (free-space particles need it unless the target is \"ncv\")",
                );
                None
            }
        };
        Some(ParticleMotion::FreeSpace {
            accel_noise_m_s_per_sqrt_s: noise?,
            speed_max_m_s: vmax?,
        })
    }
}
