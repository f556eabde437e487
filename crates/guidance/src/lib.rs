//! Vector field guidance (LVFG, TVFG, T+LVFG) for fixed-wing UAV standoff tracking.
//!
//! The three laws of the paper's section 2 fly a sampled unicycle UAV (eq. 2) onto a
//! standoff orbit about a ground target, compensating wind and target motion (eq. 9-10);
//! Prop. 3 gives their steady-state bias in closed form.
//!
//! Equation numbers are those of the T+LVFG paper (`t-plus-lvfg-guidance`, section 2).
//! Units are SI (m, s, rad); east = x, north = y, angles counter-clockwise from east.
//! Everything is `f64` + [`glam::DVec2`]; no function panics or returns NaN for any input
//! (degenerate input has a documented result).
//!
//! # Flight code: `no_std`, no allocation
//! Without the default `std` feature the crate is `#![no_std]` and takes its maths from
//! `libm` (results may then differ from `std`'s in the last bits); `Box<dyn GuidanceLaw>`
//! needs `std`. No law
//! allocates on its command path (`tests/alloc.rs` flies each for 10^4 samples under a
//! counting allocator). Stack per command (measured, `tests/it/stack.rs`): at most 2 KB
//! for every law, with [`TlvfgPlus::command_with`] taking the receding horizon's 31 KB
//! working memory from the caller (through [`GuidanceLaw::command`] it is on the stack).
//! Frames, units and what an autopilot must convert: `docs/flight-integration.md`.
//!
//! # Catalogue
//! | Item | What | Paper |
//! |---|---|---|
//! | [`UavState`], [`UavLimits`], [`UavState::step`] | unicycle, turn-rate limit `min(w_max, V / r_min)`, heading-then-move step | eq. 2 |
//! | [`Lvfg`] | Lyapunov vector field, unit-normalised | eq. 3 (CCW), eq. 4 (CW) |
//! | [`Tvfg`] | fly at the tangent point of the orbit direction; keeps heading inside | eq. 5-7, Prop. 1 |
//! | [`TPlusLvfg`] | TVFG outside the circle, LVFG inside and on it | section 2.3 |
//! | [`TangentAim`] | paper tangent aim, or the sample-aware chord-midpoint aim | Prop. 3(i) |
//! | [`GuidanceLaw`], [`GuidanceMode`] | the common trait: `field`, `command`, `radius_m`; the mode each command reports | |
//! | [`TlvfgPlus`] ([`plus`]) | `tlvfg-plus`, not in the paper: speed schedule, orbit feasibility, turn-limited orbit or radius adaptation, curvature feed-forward, station keeping, minimum drift | eq. P1-P14 |
//! | [`plus::horizon`] | receding-horizon plan of the sampled range over one full turn, refining the turn-limited orbit and the hold | eq. P15 |
//! | [`wind::solve_heading`], [`wind::follow_course`], [`wind::relative_velocity`] | wind triangle in the target-relative frame, best effort when infeasible | eq. 9-10 |
//! | [`asb_bound_tlvfg`], [`asb_lvfg`] | average steady-state bias in closed form | Prop. 3(i), (ii) |
//! | [`orbit_feasible`], [`min_orbit_radius_m`] | can the turn limit hold the orbit at all? | eq. 2 |
//! | [`Npfg`], [`L1`] ([`baseline`]) | baselines, not in the paper: PX4's NPFG and ArduPilot's L1 loiter about the target, lateral acceleration flown as a turn rate | Stastny and Siegwart 2019; Park, Deyst and How 2004 |
//!
//! # The sampled loop
//! Each sample the law turns the UAV state relative to the target into a
//! [`GuidanceCommand`] (heading solved from the wind triangle so that the relative velocity
//! `V (cos theta, sin theta) + wind - target_vel` points along the field), and
//! [`UavState::step`] turns toward it by at most `w_lim dt` and then moves straight for
//! `dt`. This is the model behind Prop. 3 ([`prop3`] derives both formulas and notes where
//! the paper is wrong).
//!
//! # Where the paper is wrong or loose
//! - Eq. 6 as printed gives the direction from the tangent point to the UAV (and only
//!   modulo pi); [`Tvfg`] flies the opposite, `atan2(y_o - y_u, x_o - x_u)`.
//! - Prop. 3(ii) is correct, but its real cube roots cannot be evaluated for realistic
//!   orbits (negative discriminant); [`asb_lvfg`] uses the trigonometric form.
//! - Prop. 3(i) is not an upper bound for the paper's T+LVFG: the sampled orbit is a
//!   two-cycle set by the approach phase, and its bias is *at least* the formula
//!   ([`prop3`]); [`TangentAim::ChordMidpoint`] attains it from every start.
//!
//! # Example
//! Fly LVFG and T+LVFG around a stationary target and compare the measured steady-state
//! bias with Prop. 3:
//! ```
//! use glam::DVec2;
//! use standoff_guidance::*;
//!
//! fn mean_bias(law: &dyn GuidanceLaw, dt_s: f64) -> f64 {
//!     let limits = UavLimits::constant_speed(14.0, 30f64.to_radians());
//!     let mut uav = UavState::new(DVec2::new(300.0, 0.0), 0.0, 14.0);
//!     let steps = (1000.0 / dt_s) as usize;
//!     let mut sum = 0.0;
//!     for k in 0..steps {
//!         let input = GuidanceInput {
//!             rel_pos: uav.pos, // target at the origin
//!             target_vel: DVec2::ZERO,
//!             wind_vel: DVec2::ZERO,
//!             uav,
//!             limits,
//!             dt_s,
//!         };
//!         let cmd = law.command(&input);
//!         uav.step(&cmd, &limits, DVec2::ZERO, dt_s);
//!         if k >= steps / 2 {
//!             sum += (uav.pos.length() - law.radius_m()).abs();
//!         }
//!     }
//!     sum / (steps - steps / 2) as f64
//! }
//!
//! let lvfg = mean_bias(&Lvfg::new(40.0, OrbitDirection::Ccw), 1.0);
//! assert!((lvfg - asb_lvfg(40.0, 14.0, 1.0)).abs() < 1e-3 * lvfg); // 6.545 m
//! let sampled = TPlusLvfg::new(40.0, OrbitDirection::Ccw).with_aim(TangentAim::ChordMidpoint);
//! let tplus = mean_bias(&sampled, 1.0);
//! assert!((tplus - asb_bound_tlvfg(40.0, 14.0, 1.0)).abs() < 1e-3); // 0.608 m
//! ```

#![cfg_attr(not(feature = "std"), no_std)]

pub mod baseline;
pub mod field;
mod math;
pub mod plus;
pub mod prop3;
pub mod uav;
pub mod wind;

pub use baseline::l1::L1;
pub use baseline::npfg::Npfg;
pub use field::lvfg::Lvfg;
pub use field::tplus::TPlusLvfg;
pub use field::tvfg::{TangentAim, Tvfg};
pub use field::{GuidanceCommand, GuidanceInput, GuidanceLaw, GuidanceMode, OrbitDirection};
pub use plus::{InfeasibleOrbit, TlvfgPlus};
pub use prop3::{asb_bound_tlvfg, asb_lvfg, min_orbit_radius_m, orbit_feasible};
pub use uav::{UavLimits, UavState};

/// The README's example, compiled and run as a doctest.
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
struct ReadmeDoctests;
