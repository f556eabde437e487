//! C ABI for the standoff guidance laws: create a law from plain options, one command per
//! control step, error codes instead of panics, no allocation after creation.
//!
//! The header `include/standoff.h` is generated from this file by `cbindgen` (checked by
//! `tests/it/header.rs`). Units are SI (m, s, rad, m/s), ENU: x east, y north, angles
//! counter-clockwise from east (`docs/flight-integration.md`).
//!
//! ```c
//! StandoffOptions opt = { STANDOFF_LAW_TLVFG, 30.0, STANDOFF_DIRECTION_CCW,
//!                         STANDOFF_INFEASIBLE_RECEDING_HORIZON };
//! StandoffLaw *law = NULL;
//! if (standoff_law_create(&opt, &law) != STANDOFF_STATUS_OK) { /* handle */ }
//! StandoffCommand cmd;
//! StandoffStatus st = standoff_law_command(law, &input, &cmd); /* once per control step */
//! standoff_law_destroy(law);
//! ```
//!
//! Every function checks its pointers (null gives [`StandoffStatus::NullPointer`]) and its
//! values (non-finite or out of range gives [`StandoffStatus::InvalidOptions`] or
//! [`StandoffStatus::InvalidInput`]), and catches any panic
//! ([`StandoffStatus::Panic`]), so nothing unwinds into C. A law handle is not thread-safe:
//! use one handle per thread (or lock around it).

#![allow(unsafe_code)]

use std::panic::{AssertUnwindSafe, catch_unwind};

use glam::DVec2;
use standoff_guidance::{
    GuidanceCommand, GuidanceInput, GuidanceLaw, GuidanceMode, HorizonScratch, InfeasibleOrbit,
    Lvfg, OrbitDirection, TangentLyapunov, TangentLyapunovPlus, Tvfg, UavLimits, UavState,
};

/// Law kind: LVFG, the Lyapunov vector field (paper eq. 3-4).
pub const STANDOFF_LAW_LVFG: u32 = 0;
/// Law kind: TVFG, the tangent vector field (paper eq. 5-7).
pub const STANDOFF_LAW_TVFG: u32 = 1;
/// Law kind: T+LVFG, tangent outside the circle, Lyapunov inside (paper section 2.3).
pub const STANDOFF_LAW_TLVFG: u32 = 2;
/// Law kind: `tlvfg-plus`, T+LVFG with airspeed scheduling and infeasible-orbit handling.
pub const STANDOFF_LAW_TLVFG_PLUS: u32 = 3;

/// Orbit direction: counter-clockwise (seen from above, ENU).
pub const STANDOFF_DIRECTION_CCW: u32 = 0;
/// Orbit direction: clockwise.
pub const STANDOFF_DIRECTION_CW: u32 = 1;

/// `tlvfg-plus` on an infeasible circle: turn-limited orbit refined by a receding-horizon
/// plan (the default; about 85-240 us per command on a desktop core).
pub const STANDOFF_INFEASIBLE_RECEDING_HORIZON: u32 = 0;
/// `tlvfg-plus` on an infeasible circle: the requested circle at minimum airspeed, widened
/// by the turn limit, no plan (about 8 us per command).
pub const STANDOFF_INFEASIBLE_TURN_LIMITED: u32 = 1;
/// `tlvfg-plus` on an infeasible circle: the smallest circle that can be flown exactly.
pub const STANDOFF_INFEASIBLE_ADAPT_RADIUS: u32 = 2;

/// Mode code: flying (or approaching) the requested standoff orbit.
pub const STANDOFF_MODE_NOMINAL: u32 = 0;
/// Mode code: flying a larger feasible circle (`mode_radius_m` is its radius, m).
pub const STANDOFF_MODE_RADIUS_ADAPTED: u32 = 1;
/// Mode code: the requested circle flown at the turn limit (`mode_radius_m` is the
/// smallest circle that could be flown exactly, m).
pub const STANDOFF_MODE_TURN_LIMITED: u32 = 2;
/// Mode code: holding station upwind of the target on the standoff circle.
pub const STANDOFF_MODE_STATION_KEEPING: u32 = 3;
/// Mode code: drift faster than the maximum airspeed, heading into it at full speed.
pub const STANDOFF_MODE_MINIMUM_DRIFT: u32 = 4;
/// Mode code: a mode newer than this library's list.
pub const STANDOFF_MODE_OTHER: u32 = 255;

/// Result of every function of the C ABI.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StandoffStatus {
    /// Success; the outputs are written.
    Ok = 0,
    /// A required pointer argument was null; nothing is written.
    NullPointer = 1,
    /// The options are invalid (law, direction or infeasible-orbit code out of range,
    /// radius not finite or not positive); no law is created.
    InvalidOptions = 2,
    /// A command input is not finite or out of range (see [`StandoffInput`]); the command
    /// is not written and the law is unchanged.
    InvalidInput = 3,
    /// The library panicked (a bug); the panic was caught at the boundary.
    Panic = 4,
}

/// Options of a law, read once by [`standoff_law_create`].
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StandoffOptions {
    /// Law kind, one of `STANDOFF_LAW_*`.
    pub law: u32,
    /// Standoff radius `R` (m): finite and positive.
    pub radius_m: f64,
    /// Orbit direction, one of `STANDOFF_DIRECTION_*`.
    pub direction: u32,
    /// For `STANDOFF_LAW_TLVFG_PLUS`: one of `STANDOFF_INFEASIBLE_*` (checked for every
    /// law, so pass 0 when unused).
    pub infeasible_orbit: u32,
}

/// What a law needs at one control step. Every field must be finite; see each field for
/// its range. ENU frame, SI units.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StandoffInput {
    /// UAV position east (m).
    pub uav_x_m: f64,
    /// UAV position north (m).
    pub uav_y_m: f64,
    /// UAV heading (direction of the air velocity; rad, counter-clockwise from east).
    pub uav_heading_rad: f64,
    /// UAV airspeed (m/s), at least 0.
    pub uav_airspeed_m_s: f64,
    /// Minimum airspeed (m/s), at least 0.
    pub speed_min_m_s: f64,
    /// Maximum airspeed (m/s), at least `speed_min_m_s`.
    pub speed_max_m_s: f64,
    /// Maximum turn rate (rad/s), at least 0.
    pub turn_rate_max_rad_s: f64,
    /// Minimum turn radius (m), at least 0; 0 means none (the turn rate is then limited by
    /// `turn_rate_max_rad_s` alone).
    pub min_turn_radius_m: f64,
    /// Target position estimate east (m).
    pub target_x_m: f64,
    /// Target position estimate north (m).
    pub target_y_m: f64,
    /// Target velocity estimate east (m/s).
    pub target_vx_m_s: f64,
    /// Target velocity estimate north (m/s).
    pub target_vy_m_s: f64,
    /// Wind estimate east (m/s; the direction the air moves toward).
    pub wind_vx_m_s: f64,
    /// Wind estimate north (m/s).
    pub wind_vy_m_s: f64,
    /// Control period (s): positive, the time the command is held.
    pub dt_s: f64,
}

/// A law's output for one control step.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StandoffCommand {
    /// Commanded heading (rad, counter-clockwise from east, in (-pi, pi]).
    pub heading_rad: f64,
    /// Commanded airspeed (m/s), within the limits.
    pub airspeed_m_s: f64,
    /// 1 if the wind triangle could be met, 0 if the heading is a best effort.
    pub feasible: i32,
    /// Mode code, one of `STANDOFF_MODE_*`.
    pub mode: u32,
    /// The radius (m) that goes with `STANDOFF_MODE_RADIUS_ADAPTED` and
    /// `STANDOFF_MODE_TURN_LIMITED`; 0 for the other modes.
    pub mode_radius_m: f64,
}

/// The law behind a handle.
enum Law {
    Lvfg(Lvfg),
    Tvfg(Tvfg),
    Tlvfg(TangentLyapunov),
    /// `tlvfg-plus` with the receding horizon's working memory (31 KB), made once here.
    TangentLyapunovPlus(TangentLyapunovPlus, Box<HorizonScratch>),
}

/// An opaque guidance law made by [`standoff_law_create`] and freed by
/// [`standoff_law_destroy`].
pub struct StandoffLaw {
    law: Law,
}

impl StandoffLaw {
    /// The law for `options`, or why not.
    fn new(options: &StandoffOptions) -> Result<Self, StandoffStatus> {
        let r = options.radius_m;
        if !(r.is_finite() && r > 0.0) {
            return Err(StandoffStatus::InvalidOptions);
        }
        let direction = match options.direction {
            STANDOFF_DIRECTION_CCW => OrbitDirection::Ccw,
            STANDOFF_DIRECTION_CW => OrbitDirection::Cw,
            _ => return Err(StandoffStatus::InvalidOptions),
        };
        let infeasible = match options.infeasible_orbit {
            STANDOFF_INFEASIBLE_RECEDING_HORIZON => InfeasibleOrbit::RecedingHorizon,
            STANDOFF_INFEASIBLE_TURN_LIMITED => InfeasibleOrbit::TurnLimited,
            STANDOFF_INFEASIBLE_ADAPT_RADIUS => InfeasibleOrbit::AdaptRadius,
            _ => return Err(StandoffStatus::InvalidOptions),
        };
        let law = match options.law {
            STANDOFF_LAW_LVFG => Law::Lvfg(Lvfg::new(r, direction)),
            STANDOFF_LAW_TVFG => Law::Tvfg(Tvfg::new(r, direction)),
            STANDOFF_LAW_TLVFG => Law::Tlvfg(TangentLyapunov::new(r, direction)),
            STANDOFF_LAW_TLVFG_PLUS => Law::TangentLyapunovPlus(
                TangentLyapunovPlus::new(r, direction).with_infeasible_orbit(infeasible),
                Box::new(HorizonScratch::new()),
            ),
            _ => return Err(StandoffStatus::InvalidOptions),
        };
        Ok(Self { law })
    }

    /// One command; allocates nothing.
    fn command(&mut self, input: &GuidanceInput) -> GuidanceCommand {
        match &mut self.law {
            Law::Lvfg(l) => l.command(input),
            Law::Tvfg(l) => l.command(input),
            Law::Tlvfg(l) => l.command(input),
            Law::TangentLyapunovPlus(l, scratch) => l.command_with(input, scratch),
        }
    }
}

/// The guidance input of `input`, or [`StandoffStatus::InvalidInput`].
fn guidance_input(input: &StandoffInput) -> Result<GuidanceInput, StandoffStatus> {
    let i = input;
    let all = [
        i.uav_x_m,
        i.uav_y_m,
        i.uav_heading_rad,
        i.uav_airspeed_m_s,
        i.speed_min_m_s,
        i.speed_max_m_s,
        i.turn_rate_max_rad_s,
        i.min_turn_radius_m,
        i.target_x_m,
        i.target_y_m,
        i.target_vx_m_s,
        i.target_vy_m_s,
        i.wind_vx_m_s,
        i.wind_vy_m_s,
        i.dt_s,
    ];
    let valid = all.iter().all(|v| v.is_finite())
        && i.uav_airspeed_m_s >= 0.0
        && i.speed_min_m_s >= 0.0
        && i.speed_max_m_s >= i.speed_min_m_s
        && i.turn_rate_max_rad_s >= 0.0
        && i.min_turn_radius_m >= 0.0
        && i.dt_s > 0.0;
    if !valid {
        return Err(StandoffStatus::InvalidInput);
    }
    let pos = DVec2::new(i.uav_x_m, i.uav_y_m);
    Ok(GuidanceInput {
        rel_pos: pos - DVec2::new(i.target_x_m, i.target_y_m),
        target_vel: DVec2::new(i.target_vx_m_s, i.target_vy_m_s),
        wind_vel: DVec2::new(i.wind_vx_m_s, i.wind_vy_m_s),
        uav: UavState::new(pos, i.uav_heading_rad, i.uav_airspeed_m_s),
        limits: UavLimits {
            speed_min_m_s: i.speed_min_m_s,
            speed_max_m_s: i.speed_max_m_s,
            turn_rate_max_rad_s: i.turn_rate_max_rad_s,
            min_turn_radius_m: (i.min_turn_radius_m > 0.0).then_some(i.min_turn_radius_m),
        },
        dt_s: i.dt_s,
    })
}

/// The C form of a command.
fn c_command(cmd: &GuidanceCommand) -> StandoffCommand {
    #[allow(unreachable_patterns)] // a wildcard for modes added later (non_exhaustive)
    let (mode, mode_radius_m) = match cmd.mode {
        GuidanceMode::Nominal => (STANDOFF_MODE_NOMINAL, 0.0),
        GuidanceMode::RadiusAdapted { radius_m } => (STANDOFF_MODE_RADIUS_ADAPTED, radius_m),
        GuidanceMode::TurnLimited {
            min_circle_radius_m,
        } => (STANDOFF_MODE_TURN_LIMITED, min_circle_radius_m),
        GuidanceMode::StationKeeping => (STANDOFF_MODE_STATION_KEEPING, 0.0),
        GuidanceMode::MinimumDrift => (STANDOFF_MODE_MINIMUM_DRIFT, 0.0),
        _ => (STANDOFF_MODE_OTHER, 0.0),
    };
    StandoffCommand {
        heading_rad: cmd.heading_rad,
        airspeed_m_s: cmd.speed_m_s,
        feasible: i32::from(cmd.feasible),
        mode,
        mode_radius_m,
    }
}

/// Runs `f`, turning a panic into [`StandoffStatus::Panic`].
fn guarded(f: impl FnOnce() -> StandoffStatus) -> StandoffStatus {
    catch_unwind(AssertUnwindSafe(f)).unwrap_or(StandoffStatus::Panic)
}

/// Creates a law from `options` and stores its handle in `*out_law`.
///
/// Allocates the handle (for `STANDOFF_LAW_TLVFG_PLUS` with its 31 KB working memory);
/// [`standoff_law_command`] then allocates nothing. On an error `*out_law` is set to null
/// (when `out_law` itself is not null).
///
/// # Safety
/// `options` must be null or point to a valid `StandoffOptions`; `out_law` must be null or
/// point to writable memory for one pointer.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn standoff_law_create(
    options: *const StandoffOptions,
    out_law: *mut *mut StandoffLaw,
) -> StandoffStatus {
    guarded(|| {
        // SAFETY: the caller passes null or a valid, aligned, writable pointer.
        let Some(out) = (unsafe { out_law.as_mut() }) else {
            return StandoffStatus::NullPointer;
        };
        *out = std::ptr::null_mut();
        // SAFETY: the caller passes null or a valid pointer to options.
        let Some(options) = (unsafe { options.as_ref() }) else {
            return StandoffStatus::NullPointer;
        };
        match StandoffLaw::new(options) {
            Ok(law) => {
                *out = Box::into_raw(Box::new(law));
                StandoffStatus::Ok
            }
            Err(status) => status,
        }
    })
}

/// Computes one command of `law` for `input` into `*out`; call once per control step.
///
/// Allocates nothing. On an error `*out` and the law are unchanged.
///
/// # Safety
/// `law` must be null or a handle from [`standoff_law_create`] not yet destroyed and not
/// in use by another thread; `input` must be null or point to a valid `StandoffInput`;
/// `out` must be null or point to writable memory for a `StandoffCommand`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn standoff_law_command(
    law: *mut StandoffLaw,
    input: *const StandoffInput,
    out: *mut StandoffCommand,
) -> StandoffStatus {
    guarded(|| {
        // SAFETY: the caller passes null or a live handle that no one else uses now.
        let Some(law) = (unsafe { law.as_mut() }) else {
            return StandoffStatus::NullPointer;
        };
        // SAFETY: the caller passes null or a valid pointer to an input.
        let Some(input) = (unsafe { input.as_ref() }) else {
            return StandoffStatus::NullPointer;
        };
        // SAFETY: the caller passes null or a valid, aligned, writable pointer.
        let Some(out) = (unsafe { out.as_mut() }) else {
            return StandoffStatus::NullPointer;
        };
        match guidance_input(input) {
            Ok(input) => {
                *out = c_command(&law.command(&input));
                StandoffStatus::Ok
            }
            Err(status) => status,
        }
    })
}

/// Frees a law made by [`standoff_law_create`]. A null `law` is ignored.
///
/// # Safety
/// `law` must be null or a handle from [`standoff_law_create`] not yet destroyed; it must
/// not be used afterwards.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn standoff_law_destroy(law: *mut StandoffLaw) {
    if law.is_null() {
        return;
    }
    // A panic in a destructor cannot be reported; it is caught so it does not unwind into C.
    let _ = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: `law` came from `Box::into_raw` in `standoff_law_create` and is freed once.
        drop(unsafe { Box::from_raw(law) });
    }));
}

/// A short English name of `status` (a static NUL-terminated string, never null).
#[unsafe(no_mangle)]
pub extern "C" fn standoff_status_name(status: StandoffStatus) -> *const core::ffi::c_char {
    let name: &'static core::ffi::CStr = match status {
        StandoffStatus::Ok => c"ok",
        StandoffStatus::NullPointer => c"null pointer",
        StandoffStatus::InvalidOptions => c"invalid options",
        StandoffStatus::InvalidInput => c"invalid input",
        StandoffStatus::Panic => c"panic caught",
    };
    name.as_ptr()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn options(law: u32) -> StandoffOptions {
        StandoffOptions {
            law,
            radius_m: 30.0,
            direction: STANDOFF_DIRECTION_CCW,
            infeasible_orbit: STANDOFF_INFEASIBLE_RECEDING_HORIZON,
        }
    }

    #[test]
    fn bad_options_are_refused() {
        for bad in [
            StandoffOptions {
                radius_m: f64::NAN,
                ..options(0)
            },
            StandoffOptions {
                radius_m: 0.0,
                ..options(0)
            },
            StandoffOptions {
                radius_m: f64::INFINITY,
                ..options(0)
            },
            options(4),
            StandoffOptions {
                direction: 2,
                ..options(0)
            },
            StandoffOptions {
                infeasible_orbit: 3,
                ..options(3)
            },
        ] {
            assert_eq!(
                StandoffLaw::new(&bad).err(),
                Some(StandoffStatus::InvalidOptions)
            );
        }
    }

    #[test]
    fn status_names_are_nul_terminated() {
        // SAFETY: the pointer is a static C string.
        let name =
            unsafe { core::ffi::CStr::from_ptr(standoff_status_name(StandoffStatus::Panic)) };
        assert_eq!(name.to_str(), Ok("panic caught"));
    }
}
