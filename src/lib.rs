//! Facade for the `standoff` workspace: re-exports every library crate, with no CLI
//! dependency (the `standoff` command is the `standoff-cli` package).
//!
//! | Module | Crate |
//! | --- | --- |
//! | [`geometry`] | `standoff-geometry`: circles, tangents, intersections, lens areas |
//! | [`guidance`] | `standoff-guidance`: the UAV model and the guidance laws |
//! | [`targets`] | `standoff-targets`: target motion models and road networks |
//! | [`predict`] | `standoff-predict`: particle prediction and coverage probability |
//! | [`obstacles`] | `standoff-obstacles`: no-fly zones and detours |
//! | [`sim`] | `standoff-sim`: scenarios, the time loop, metrics, outputs, sweeps |
//!
//! Feature `parallel` (off by default) runs sweeps on rayon's thread pool.
//!
//! # Example
//!
//! ```
//! use standoff::guidance::asb_lvfg;
//!
//! // Prop. 3(ii): LVFG's average steady-state bias at R = 40 m, V = 14 m/s, dt = 1 s.
//! let bias = asb_lvfg(40.0, 14.0, 1.0);
//! assert!((bias - 6.5).abs() < 0.1);
//! ```
pub use standoff_geometry as geometry;
pub use standoff_guidance as guidance;
pub use standoff_obstacles as obstacles;
pub use standoff_predict as predict;
pub use standoff_sim as sim;
pub use standoff_targets as targets;
