//! Ground target motion models for UAV standoff tracking: stationary, constant and nearly
//! constant velocity, waypoints, and random motion on road networks.
//!
//! Every model implements [`TargetModel`]: [`TargetModel::state`] gives position and
//! velocity ([`TargetState`]), [`TargetModel::advance`] moves the target by one time step.
//! Constructors validate their parameters and return [`TargetError`] (which names the bad
//! value and why) instead of panicking. Randomness comes only from the caller's
//! [`rand_pcg::Pcg64`], so the same seed gives the same trajectory. Units are SI, east = x,
//! north = y, headings counter-clockwise from east. Section numbers refer to the T+LVFG
//! paper ("Tracking with UAV using Tangent-plus-Lyapunov Vector Field Guidance").
//!
//! # Catalogue
//!
//! | Item | Model |
//! |---|---|
//! | [`Stationary`] | a target that does not move (section 5, figure 12) |
//! | [`ConstantVelocity`] | straight line, constant speed (section 5, figure 13) |
//! | [`NearlyConstantVelocity`] / [`NcvParams`] | white-noise acceleration, speed limit: the paper's "kinematic model" (section 5, figure 11) |
//! | [`TimedWaypoints`] | reaches waypoint `i` at time `t_i`, stops at the last (figure 11) |
//! | [`SpeedWaypoints`] | one constant speed per polyline segment (figure 11) |
//! | [`RoadNetwork`] / [`RoadEdge`] / [`RoadPosition`] | road graph with directed lanes; closest point, [`RoadNetwork::advance`] (section 3.3.1 motion rules) |
//! | [`RoadNetwork::from_toml_str`] | load the TOML map format below |
//! | [`RoadNetwork::from_geojson_str`] | load OpenStreetMap-style GeoJSON, ways split at shared vertices |
//! | [`RoadNetwork::largest_strong_component`] | the part of a map where no target gets stuck in a one-way dead end |
//! | [`LocalProjection`] | lon/lat to local metres (equirectangular, WGS84 radii; 16 m error at 10 km, 60.5° N) |
//! | [`RoadWalker`] / [`RoadMotion`] | random driving on a road network (section 3.3.1) |
//! | [`paper`] | the target parameters of figure 11 |
//!
//! # TOML map format
//!
//! ```toml
//! # Nodes: an id (integer or string), and a position in local metres.
//! [[nodes]]
//! id = "centre"
//! x_m = 0.0
//! y_m = 0.0
//!
//! [[nodes]]
//! id = 2
//! x_m = 100.0
//! y_m = 50.0
//!
//! # Edges join two node ids. `oneway = true` (default false) drives only from `from` to
//! # `to`. `points` (optional) lists interior vertices of a curved road, from `from` to `to`;
//! # the road is then a chain of straight edges through them.
//! [[edges]]
//! from = "centre"
//! to = 2
//! oneway = false
//! points = [[50.0, 0.0], [100.0, 0.0]]
//! ```
//!
//! Unknown keys are errors. Every node must be used by an edge; every straight piece must be
//! longer than 1e-6 m; no two straight edges may join the same two nodes.
//!
//! # Example
//!
//! ```
//! use std::sync::Arc;
//! use glam::DVec2;
//! use rand::SeedableRng;
//! use rand_pcg::Pcg64;
//! use standoff_targets::{
//!     paper, NcvParams, NearlyConstantVelocity, RoadMotion, RoadNetwork, RoadWalker,
//!     TargetModel, TimedWaypoints,
//! };
//!
//! let mut rng = Pcg64::seed_from_u64(2026);
//!
//! // The paper's figure 11 targets.
//! let mut timed = TimedWaypoints::new(paper::FIGURE_11_WAYPOINTS, paper::FIGURE_11_TIMES_S)?;
//! let mut ncv = NearlyConstantVelocity::new(NcvParams::paper_figure_11())?;
//!
//! // A target driving on a two-road map with a one-way street.
//! let map = RoadNetwork::from_toml_str(r#"
//!     nodes = [{ id = 1, x_m = 0.0, y_m = 0.0 }, { id = 2, x_m = 200.0, y_m = 0.0 },
//!              { id = 3, x_m = 200.0, y_m = 150.0 }]
//!     edges = [{ from = 1, to = 2 }, { from = 2, to = 3, oneway = true }]
//! "#)?;
//! let motion = RoadMotion {
//!     speed_min_m_s: 5.0,
//!     speed_max_m_s: 15.0,
//!     speed_noise_std_m_s: 1.0,
//!     u_turn_probability: 0.05,
//! };
//! let mut car = RoadWalker::new(Arc::new(map), DVec2::new(20.0, 5.0), motion, &mut rng)?;
//!
//! let models: [&mut dyn TargetModel; 3] = [&mut timed, &mut ncv, &mut car];
//! for model in models {
//!     for _ in 0..68 {
//!         model.advance(1.0, &mut rng);
//!     }
//! }
//! assert_eq!(timed.state().pos, DVec2::new(-300.0, 200.0)); // stopped at the last waypoint
//! assert!(ncv.state().vel.length() <= 12.0);
//! assert!(car.state().pos.y.abs() < 1e-9 || (car.state().pos.x - 200.0).abs() < 1e-9);
//! # Ok::<(), standoff_targets::TargetError>(())
//! ```

mod constant_velocity;
mod error;
mod model;
mod ncv;
mod normal;
pub mod paper;
pub mod road;
mod stationary;
mod validate;
mod waypoints;

pub use constant_velocity::ConstantVelocity;
pub use error::TargetError;
pub use model::{TargetModel, TargetState};
pub use ncv::{NcvParams, NearlyConstantVelocity};
pub use normal::standard_normal;
pub use road::{
    LocalProjection, MAX_LANE_CHANGES_PER_ADVANCE, RoadEdge, RoadMotion, RoadNetwork, RoadPosition,
    RoadWalker,
};
pub use stationary::Stationary;
pub use waypoints::{SpeedWaypoints, TimedWaypoints};
