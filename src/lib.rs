//! Facade for the `standoff` workspace: re-exports every crate of the chain.
pub use standoff_geometry as geometry;
pub use standoff_guidance as guidance;
pub use standoff_obstacles as obstacles;
pub use standoff_predict as predict;
pub use standoff_sim as sim;
pub use standoff_targets as targets;
