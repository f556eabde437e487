//! Vector field guidance (LVFG, TVFG, T+LVFG) for fixed-wing UAV standoff tracking.
//!
//! Each control step a law turns the UAV state relative to the target, the target's
//! velocity and the wind into a heading and airspeed command:
//! ```
//! use glam::DVec2;
//! use standoff_guidance::{GuidanceInput, GuidanceLaw, OrbitDirection, TangentLyapunov};
//! use standoff_guidance::{UavLimits, UavState};
//!
//! let law = TangentLyapunov::new(40.0, OrbitDirection::Ccw); // 40 m orbit, counter-clockwise
//! let limits = UavLimits::constant_speed(14.0, 30f64.to_radians()); // 14 m/s, 30 deg/s
//! let mut uav = UavState::new(DVec2::new(300.0, 0.0), 0.0, 14.0); // ENU, m, rad, m/s
//! let (target_vel, wind_vel, dt_s) = (DVec2::new(2.0, 0.0), DVec2::new(0.0, 3.0), 0.5);
//! let mut target_pos = DVec2::ZERO;
//! for _ in 0..2000 {
//!     let rel_pos = uav.pos - target_pos; // from the estimator, in flight
//!     let input = GuidanceInput { rel_pos, target_vel, wind_vel, uav, limits, dt_s };
//!     let cmd = law.command(&input); // cmd.heading_rad, cmd.speed_m_s to the autopilot
//!     uav.step(&cmd, &limits, wind_vel, dt_s); // the airframe (a simulation here)
//!     target_pos += dt_s * target_vel;
//! }
//! assert!(((uav.pos - target_pos).length() - 40.0).abs() < 2.0); // on the orbit
//! ```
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
//! # Public API
//! 26 items, all at the root (the modules are private; `tests/it/api.rs` checks this list
//! against the crate's exports):
//!
//! | Group | Items |
//! |---|---|
//! | The control loop | [`GuidanceLaw`], [`GuidanceInput`], [`GuidanceCommand`], [`GuidanceMode`], [`OrbitDirection`], [`UavState`], [`UavLimits`] |
//! | The laws | [`Lvfg`], [`Tvfg`], [`TangentLyapunov`], [`TangentLyapunovPlus`], [`Npfg`], [`L1`] |
//! | Their options | [`TangentAim`], [`InfeasibleOrbit`], [`HorizonScratch`], [`NpfgParams`], [`L1Params`] |
//! | The wind triangle | [`solve_heading`], [`HeadingSolution`], [`follow_course`] |
//! | Orbit analysis | [`asb_bound_tlvfg`], [`asb_lvfg`], [`orbit_feasible`], [`min_orbit_radius_m`], [`forward_orbit_radius_bound_m`] |
//!
//! [`GuidanceMode`], [`GuidanceCommand`], [`TangentAim`], [`InfeasibleOrbit`] and the
//! baselines' parameter and output types are `#[non_exhaustive]`: a later version may
//! add a mode, a field or a choice without breaking a `match` or a constructor call
//! ([`GuidanceCommand::new`]). [`GuidanceInput`] and [`UavLimits`] stay plain records
//! that a control loop fills each step. The receding-horizon solver, the orbit planner and
//! the fallbacks of [`TangentLyapunovPlus`] are private: flight code reaches them through the law.
//! Scenario-file words and run summaries are the simulator's (`standoff-sim`).
//!
//! # Names
//! [`TangentLyapunov`] is the paper's law, T+LVFG ("T+L vector field guidance": the
//! tangent field outside the standoff circle, the Lyapunov field inside). `T+LVFG` is not
//! a Rust name, and its spelling `TPlusLvfg` stood next to `TlvfgPlus` for the extension,
//! two names a reader could not tell apart; the extension is now
//! [`TangentLyapunovPlus`], the paper's law plus what it needs for fast targets and strong
//! wind. The scenario-file words stay `tlvfg` and `tlvfg-plus` (the file format). [`Lvfg`]
//! and [`Tvfg`] keep the names the paper gives its two fields (LVFG and TVFG, Lyapunov and
//! tangent vector field guidance), [`Npfg`] and [`L1`] the autopilots' own. The extension's
//! equations are numbered P1-P16 in the docs of [`TangentLyapunovPlus`]; those labels stay
//! out of names and first lines, and `docs/equations.md` maps each to its code and tests.
//!
//! # Flight code: `no_std`, no allocation
//! Without the default `std` feature the crate is `#![no_std]` and takes its maths from
//! `libm` (results may then differ from `std`'s in the last bits); `Box<dyn GuidanceLaw>`
//! needs `std`. No law allocates on its command path (`tests/alloc.rs` flies each for
//! 10^4 samples under a counting allocator). Stack per command (measured,
//! `tests/it/stack.rs`): at most 2 KB for every law (the test's bound is 8 KB), with
//! [`TangentLyapunovPlus::command_with`]
//! taking the receding horizon's 31 KB working memory ([`HorizonScratch`]) from the
//! caller (through [`GuidanceLaw::command`] it is on the stack). Frames, units and what an
//! autopilot must convert: `docs/flight-integration.md`.
//!
//! # glam
//! `DVec2` is in the API, so the crate's glam is its users': any 0.33.x (`version =
//! "0.33"`). No older glam can be allowed: without its default features glam has `DVec2`
//! only through its `f64` feature, which glam 0.33.0 introduced. Checked on 0.33.0 (the
//! lowest) and 0.33.12 (the workspace's): the `no_std` build and the unit tests pass on
//! both. The crate does not depend on parry2d-f64; the simulator does, and the
//! workspace's lock picks the 0.33 release parry uses, so the workspace builds one glam.
//! An autopilot on another glam converts at the boundary (`DVec2::new(x, y)`); the C ABI
//! of `standoff-ffi` takes plain `double`s.
//!
//! # Catalogue
//! | Item | What | Paper |
//! |---|---|---|
//! | [`UavState`], [`UavLimits`], [`UavState::step`] | unicycle, turn-rate limit `min(w_max, V / r_min)`, heading-then-move step | eq. 2 |
//! | [`Lvfg`] | Lyapunov vector field, unit-normalised | eq. 3 (CCW), eq. 4 (CW) |
//! | [`Tvfg`] | fly at the tangent point of the orbit direction; keeps heading inside | eq. 5-7, Prop. 1 |
//! | [`TangentLyapunov`] | TVFG outside the circle, LVFG inside and on it | section 2.3 |
//! | [`TangentAim`] | paper tangent aim, or the sample-aware chord-midpoint aim | Prop. 3(i) |
//! | [`GuidanceLaw`], [`GuidanceMode`] | the common trait: `field`, `command`, `radius_m`; the mode each command reports | |
//! | [`TangentLyapunovPlus`], [`InfeasibleOrbit`], [`HorizonScratch`] | `tlvfg-plus`, not in the paper: speed schedule, orbit feasibility, a receding-horizon plan of the sampled range (or the smallest feasible circle) for an orbit the turn limit cannot hold, curvature feed-forward, station keeping, minimum drift, never worse than T+LVFG when told the cruise speed | its own equations, on [`TangentLyapunovPlus`] |
//! | [`solve_heading`], [`follow_course`] | wind triangle in the target-relative frame, best effort when infeasible | eq. 9-10 |
//! | [`asb_bound_tlvfg`], [`asb_lvfg`] | average steady-state bias (ASB) in closed form | Prop. 3(i), (ii) |
//! | [`orbit_feasible`], [`min_orbit_radius_m`], [`forward_orbit_radius_bound_m`] | can the turn limit hold the orbit at all, without and with drift? | eq. 2 |
//! | [`Npfg`], [`L1`] | baselines, not in the paper: PX4's NPFG and ArduPilot's L1 loiter about the target, lateral acceleration flown as a turn rate | Stastny and Siegwart 2019; Park, Deyst and How 2004 |
//!
//! # The sampled loop
//! Each sample the law turns the UAV state relative to the target into a
//! [`GuidanceCommand`] (heading solved from the wind triangle so that the relative velocity
//! `V (cos theta, sin theta) + wind - target_vel` points along the field), and
//! [`UavState::step`] turns toward it by at most `w_lim dt` and then moves straight for
//! `dt`. This is the model behind Prop. 3 ([`asb_bound_tlvfg`] derives both formulas and
//! notes where the paper is wrong).
//!
//! # Where the paper is wrong or loose
//! - Eq. 6 as printed gives the direction from the tangent point to the UAV (and only
//!   modulo pi); [`Tvfg`] flies the opposite, `atan2(y_o - y_u, x_o - x_u)`.
//! - Prop. 3(ii) is correct, but its real cube roots cannot be evaluated for realistic
//!   orbits (negative discriminant); [`asb_lvfg`] uses the trigonometric form.
//! - Prop. 3(i) is not an upper bound for the paper's T+LVFG: the sampled orbit is a
//!   two-cycle set by the approach phase, and its bias is *at least* the formula
//!   ([`asb_bound_tlvfg`]); [`TangentAim::ChordMidpoint`] attains it from every start.
//!
//! # Example: Prop. 3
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
//! let sampled = TangentLyapunov::new(40.0, OrbitDirection::Ccw).with_aim(TangentAim::ChordMidpoint);
//! let tplus = mean_bias(&sampled, 1.0);
//! assert!((tplus - asb_bound_tlvfg(40.0, 14.0, 1.0)).abs() < 1e-3); // 0.608 m
//! ```

#![cfg_attr(not(feature = "std"), no_std)]

mod baseline;
mod field;
mod math;
mod plus;
mod prop3;
mod uav;
mod wind;

pub use baseline::l1::{L1, L1Params};
pub use baseline::npfg::{Npfg, NpfgParams};
pub use field::lvfg::Lvfg;
pub use field::tplus::TangentLyapunov;
pub use field::tvfg::{TangentAim, Tvfg};
pub use field::{GuidanceCommand, GuidanceInput, GuidanceLaw, GuidanceMode, OrbitDirection};
pub use plus::horizon::HorizonScratch;
pub use plus::{InfeasibleOrbit, TangentLyapunovPlus, forward_orbit_radius_bound_m};
pub use prop3::{asb_bound_tlvfg, asb_lvfg, min_orbit_radius_m, orbit_feasible};
pub use uav::{UavLimits, UavState};
pub use wind::{HeadingSolution, follow_course, solve_heading};

/// The README's example, compiled and run as a doctest.
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
struct ReadmeDoctests;
