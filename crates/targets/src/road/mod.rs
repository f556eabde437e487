//! Random motion on road networks: the graph, its loaders, and the walking target.
//!
//! [`RoadNetwork`] is the graph (built directly, from the TOML map format of the crate docs,
//! or from GeoJSON with [`LocalProjection`]); [`RoadPosition`] a place and direction on it;
//! [`RoadWalker`] the random target; [`RoadMotion`] its speed and U-turn parameters.

mod closest;
mod drive;
mod geojson;
mod grid;
mod network;
mod projection;
mod strong;
mod toml_map;
mod walker;

pub use drive::MAX_LANE_CHANGES_PER_ADVANCE;
pub use grid::street_grid_geojson;
pub use network::{RoadEdge, RoadNetwork, RoadPosition};
pub use projection::LocalProjection;
pub use walker::{RoadMotion, RoadWalker};
