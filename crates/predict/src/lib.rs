//! Particle prediction of ground targets (on road networks or in free space) and choice of
//! the UAV's destination by coverage probability (paper section 3: Prop. 4, eq. 11-20).
//!
//! A UAV tracking a ground target keeps a point-mass (particle) approximation of the
//! target's predicted position, which is multi-modal on road networks, and each planning
//! cycle flies to the reachable spot that most likely sees the target. Units are SI (m, s,
//! rad), east = x, north = y; randomness only through the caller's [`rand_pcg::Pcg64`], so
//! the same seed gives the same result.
//!
//! # Catalogue
//!
//! | Item | What | Paper |
//! |---|---|---|
//! | [`coverage_probability`] | share of a uniform uncertainty disc inside the field of view (corrected; [where the paper is wrong](coverage)) | Prop. 4, eq. 13-16 |
//! | [`coverage::coverage_probability_paper_printed`] | the formula as printed, for comparison | Prop. 4 |
//! | [`SensorModel`], [`Observation`] | field of view, detection probability P_d, Gaussian noise; simulated looks | 3.3 |
//! | [`ParticlePredictor`] | road particles ([`ParticlePredictor::road`]) or free-space NCV particles ([`ParticlePredictor::free_space`]); predict, update with negative information, resampling, documented [re-initialisation](predictor), [`Estimate`] | 3.3, 3.3.1 |
//! | [`FreeSpaceMotion`] | nearly-constant-velocity particle motion, as `standoff_targets::NearlyConstantVelocity` | 5 |
//! | [`resample::systematic_resample`], [`resample::effective_sample_size`] | systematic resampling, ESS | |
//! | [`detection::expected_detection_probability`], [`detection::DetectionFunction`] | expected probability of detection with a pluggable `D(x)` | eq. 17, eq. 19 |
//! | [`ReachableRegion`] | the set reachable in one planning cycle and uniform-in-area candidate sampling | eq. 11, 3.3.2 |
//! | [`CoverageIndex`] | fast exact weighted count of particles in a disc (per-row prefix sums over a fine grid); [`coverage_index::CloudBounds`] answers discs holding all particles or none without it; [`coverage_index::brute_force_weight_within`] is the reference | eq. 18-19 |
//! | [`SegmentCoverageIndex`] | the same count for particles on road edges: per-edge arc-length bins with prefix sums, cost per query independent of the particles inside | eq. 18-19 |
//! | [`choose_destination`], [`Planner`] | best candidate by eq. 19, ties by eq. 20; one planning cycle with reusable buffers, choosing the index ([`ScoringIndex`]) | eq. 18-20 |
//! | [`Modes`], [`Mode`] | the modes of a cloud (one per road branch), heaviest first, each with a point where the target can be | |
//! | [`HorizonSearch`], [`TeammateView`] | search that commits: pursuits of the cloud's branches compared over several planning cycles, with negative information along the path; for a team, [`HorizonSearch::plan_joint`] scores them by the weight the teammates' views leave uncovered | beyond eq. 17-20; J1-J2 |
//! | [`steering_mode`] | orbit (estimate in view) or fly to the destination ([steering](destination)) | 1, 3 |
//!
//! # Example: one planning cycle with road particles
//!
//! ```
//! use std::sync::Arc;
//! use glam::DVec2;
//! use rand::SeedableRng;
//! use rand_pcg::Pcg64;
//! use standoff_predict::reachable::{ReachLimits, ReachableModel};
//! use standoff_predict::{
//!     Observation, ParticlePredictor, Planner, PredictorConfig, ReachableRegion, SensorModel,
//!     TargetPrior, coverage_probability,
//! };
//! use standoff_targets::{RoadMotion, RoadNetwork};
//!
//! // Prop. 4: a 50 m field of view 30 m from a 10 m uncertainty disc covers all of it.
//! assert_eq!(coverage_probability(50.0, 10.0, 30.0), 1.0);
//!
//! // A T junction: a road west-east, a branch going north at x = 100 m.
//! let net = Arc::new(RoadNetwork::from_toml_str(r#"
//!     nodes = [{ id = 1, x_m = 0.0, y_m = 0.0 }, { id = 2, x_m = 100.0, y_m = 0.0 },
//!              { id = 3, x_m = 300.0, y_m = 0.0 }, { id = 4, x_m = 100.0, y_m = 200.0 }]
//!     edges = [{ from = 1, to = 2 }, { from = 2, to = 3 }, { from = 2, to = 4 }]
//! "#)?);
//! let motion = RoadMotion {
//!     speed_min_m_s: 5.0, speed_max_m_s: 10.0, speed_noise_std_m_s: 0.5, u_turn_probability: 0.05,
//! };
//! let mut rng = Pcg64::seed_from_u64(14);
//! let prior = TargetPrior { pos: DVec2::new(60.0, 0.0), pos_std_m: 5.0, vel: DVec2::X * 8.0, vel_std_m_s: 0.0 };
//! let config = PredictorConfig { particle_count: 100, ..PredictorConfig::default() };
//! let mut pf = ParticlePredictor::road(net.clone(), motion, &prior, &config, &mut rng)?;
//! let sensor = SensorModel::new(60.0, 1.0, 2.0)?;
//!
//! let uav_pos = DVec2::new(0.0, -80.0);
//! pf.predict(1.0, &mut rng);
//! // The UAV is too far away to see the target: negative information.
//! pf.update(&sensor, uav_pos, &Observation::Miss, &mut rng);
//! pf.resample_if_needed(&mut rng);
//! let estimate = pf.estimate();
//! assert!(pf.positions().iter().all(|p| p.y.abs() < 1e-9 || (p.x - 100.0).abs() < 1e-9));
//!
//! // 50 candidates reachable in 1 s; the best one sees the most particle weight.
//! let limits = ReachLimits {
//!     speed_min_m_s: 10.0, speed_max_m_s: 14.0,
//!     turn_rate_max_rad_s: 30f64.to_radians(), min_turn_radius_m: None,
//! };
//! let region = ReachableRegion::new(uav_pos, std::f64::consts::FRAC_PI_4, limits, 1.0,
//!     ReachableModel::HeadingThenMove)?;
//! let mut planner = Planner::new();
//! let dest = planner.plan(&pf, &region, 50, sensor.fov_radius_m, &mut rng).unwrap();
//! assert!(region.contains(dest.pos, 1e-9));
//! assert!(dest.score >= 0.0 && dest.score <= 1.0);
//! assert!(estimate.spread_m > 0.0);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

pub mod coverage;
pub mod coverage_index;
pub mod destination;
pub mod detection;
pub mod error;
pub mod modes;
pub mod motion;
mod particles;
pub mod predictor;
pub mod reachable;
pub mod resample;
pub mod search;
pub mod segment_index;
pub mod sensor;

pub use coverage::coverage_probability;
pub use coverage_index::CoverageIndex;
pub use destination::{
    Destination, DestinationKind, Planner, ScoringIndex, SteeringMode, choose_destination,
    steering_mode,
};
pub use detection::{AlwaysDetect, DetectionFunction, expected_detection_probability};
pub use error::PredictError;
pub use modes::{Mode, Modes};
pub use motion::FreeSpaceMotion;
pub use predictor::{
    Estimate, ParticlePredictor, PredictorConfig, Reinitialisation, TargetPrior, UpdateReport,
};
pub use reachable::{ReachLimits, ReachableModel, ReachableRegion};
pub use search::{HorizonSearch, SearchPlan, SearchSettings, SearchUav, TeammateView};
pub use segment_index::SegmentCoverageIndex;
pub use sensor::{Observation, SensorModel};
