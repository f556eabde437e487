//! Planar geometry for UAV standoff tracking: circles, tangents, intersections, lens areas, angles.
//!
//! Everything is `f64` in SI units on [`glam::DVec2`]: metres, radians, east = +x, north = +y,
//! angles counter-clockwise from east. Every function has a defined result for degenerate
//! input (zero radius, coincident points, points on the circle, NaN): no panics, no NaN.
//! Equation numbers refer to the T+LVFG paper ("Tracking with UAV using
//! Tangent-plus-Lyapunov Vector Field Guidance"; `docs/equations.md` maps each to its code).
//!
//! Nothing allocates. With the default `std` feature the maths is `std`'s; without it the
//! crate is `#![no_std]` (for flight software) and takes its maths from `libm`, whose
//! results may differ from `std`'s in the last bits.
//!
//! # Catalogue
//!
//! | Module | Item | What it computes |
//! |---|---|---|
//! | [`circle`] | [`Circle`] | centre + radius; [`Circle::contains`], [`Circle::signed_distance`], [`Circle::inflated`], [`Circle::point_at`], [`Circle::area`] |
//! | [`tangent`] | [`tangent_points`] | tangent points from a point to a circle, `(ccw, cw)` (eq. 5) |
//! | [`bitangent`](mod@bitangent) | [`bitangent()`] | tangent segment between two circles for given turning directions (points allowed) |
//! | | [`outer_tangents`], [`inner_tangents`] | the two outer / inner common tangents |
//! | [`intersect`] | [`line_circle_intersections`], [`segment_circle_intersections`] | sorted hit parameters, as [`Hits`] (0-2, no allocation; eq. 20, section 4) |
//! | | [`segment_intersects_disc`] | does a segment touch a closed disc |
//! | | [`circle_circle_intersections`] | intersection points of two circles (eq. 13) |
//! | [`segment`] | [`segment_point_distance`], [`segment_closest_param`] | point-to-segment distance |
//! | | [`segment_circle_clearance`] | signed clearance of a segment from a circle |
//! | [`lens`] | [`lens_area`] | intersection area of two discs (eq. 13-16, `s_1` of Prop. 4) |
//! | | [`circular_segment_area`] | area cut off by a chord |
//! | [`arc`] | [`TurnDirection`], [`sweep_angle`], [`arc_length`] | arcs travelled CCW or CW |
//! | [`angle`] | [`wrap_angle`], [`wrap_angle_positive`], [`angle_diff`] | angle wrapping |
//! | | [`heading_vec`], [`angle_of`] | heading to unit vector and back |
//!
//! # Example
//!
//! ```
//! use standoff_geometry::{angle_of, tangent_points, Circle};
//! use glam::DVec2;
//!
//! // A UAV 100 m east of a target with a 40 m standoff circle.
//! let standoff = Circle::new(DVec2::ZERO, 40.0);
//! let uav_pos = DVec2::new(100.0, 0.0);
//! let (ccw, _cw) = tangent_points(uav_pos, &standoff).expect("UAV is outside the circle");
//! // Course toward the counter-clockwise tangent point.
//! let course_rad = angle_of(ccw - uav_pos);
//! assert!(course_rad > std::f64::consts::FRAC_PI_2);
//! assert!((standoff.signed_distance(ccw)).abs() < 1e-9);
//! ```

#![cfg_attr(not(feature = "std"), no_std)]

pub mod angle;
pub mod arc;
pub mod bitangent;
pub mod circle;
pub mod intersect;
pub mod lens;
mod math;
pub mod segment;
pub mod tangent;

pub use angle::{angle_diff, angle_of, heading_vec, wrap_angle, wrap_angle_positive};
pub use arc::{TurnDirection, arc_length, sweep_angle};
pub use bitangent::{TOUCH_TOL, bitangent, inner_tangents, outer_tangents};
pub use circle::Circle;
pub use intersect::{
    Hits, circle_circle_intersections, line_circle_intersections, segment_circle_intersections,
    segment_intersects_disc,
};
pub use lens::{circular_segment_area, lens_area};
pub use segment::{segment_circle_clearance, segment_closest_param, segment_point_distance};
pub use tangent::tangent_points;

/// The README's example, compiled and run as a doctest.
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
pub struct ReadmeDoctests;
