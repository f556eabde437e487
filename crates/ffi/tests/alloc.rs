//! `standoff_law_command` allocates nothing: each law kind (and each infeasible-orbit
//! choice of `tlvfg-plus`) created once, then commanded 2 000 times through the C ABI under
//! a counting global allocator (`stats_alloc`), in wind and about a moving target so that
//! `tlvfg-plus` leaves its nominal mode.
//!
//! Its own test binary: a `#[global_allocator]` is per binary, and one `#[test]` only, so no
//! other test allocates while a flight is counted.

#![allow(unsafe_code)] // calls the C ABI's `unsafe extern "C"` functions

use standoff_ffi::{
    STANDOFF_DIRECTION_CCW, STANDOFF_INFEASIBLE_ADAPT_RADIUS, STANDOFF_INFEASIBLE_RECEDING_HORIZON,
    STANDOFF_INFEASIBLE_TURN_LIMITED, STANDOFF_LAW_LVFG, STANDOFF_LAW_TLVFG,
    STANDOFF_LAW_TLVFG_PLUS, STANDOFF_LAW_TVFG, STANDOFF_MODE_NOMINAL, StandoffCommand,
    StandoffInput, StandoffLaw, StandoffOptions, StandoffStatus, standoff_law_command,
    standoff_law_create, standoff_law_destroy,
};
use stats_alloc::{INSTRUMENTED_SYSTEM, Region, StatsAlloc};
use std::alloc::System;
use std::f64::consts::FRAC_PI_6;

#[global_allocator]
static GLOBAL: &StatsAlloc<System> = &INSTRUMENTED_SYSTEM;

/// Commands per flight.
const STEPS: usize = 2_000;

/// Flies `options` from 200 m east of a target moving at `target_vx_m_s` east, in a 3 m/s
/// wind; returns the allocations inside the loop and how many commands left the nominal
/// mode.
fn fly(options: StandoffOptions, target_vx_m_s: f64) -> (usize, usize) {
    let mut law: *mut StandoffLaw = std::ptr::null_mut();
    // SAFETY: both pointers are to live locals.
    assert_eq!(
        unsafe { standoff_law_create(&options, &mut law) },
        StandoffStatus::Ok
    );
    let mut input = StandoffInput {
        uav_x_m: 200.0,
        uav_y_m: 0.0,
        uav_heading_rad: 1.5,
        uav_airspeed_m_s: 14.0,
        speed_min_m_s: 10.0,
        speed_max_m_s: 20.0,
        turn_rate_max_rad_s: 30f64.to_radians(),
        min_turn_radius_m: 0.0,
        target_x_m: 0.0,
        target_y_m: 0.0,
        target_vx_m_s,
        target_vy_m_s: 0.0,
        wind_vx_m_s: 0.0,
        wind_vy_m_s: -3.0,
        dt_s: 1.0,
    };
    let mut cmd = StandoffCommand {
        heading_rad: 0.0,
        airspeed_m_s: 0.0,
        feasible: 0,
        mode: 0,
        mode_radius_m: 0.0,
    };
    let mut off_nominal = 0;
    let region = Region::new(GLOBAL);
    for _ in 0..STEPS {
        // SAFETY: `law` is a live handle, `input` and `cmd` live locals.
        let status = unsafe { standoff_law_command(law, &input, &mut cmd) };
        assert_eq!(status, StandoffStatus::Ok);
        off_nominal += usize::from(cmd.mode != STANDOFF_MODE_NOMINAL);
        // A crude step (the exact one is in tests/it/c_flight.rs): turn at most 30 deg.
        let err = (cmd.heading_rad - input.uav_heading_rad)
            .sin()
            .atan2((cmd.heading_rad - input.uav_heading_rad).cos());
        input.uav_heading_rad += err.clamp(-FRAC_PI_6, FRAC_PI_6);
        input.uav_airspeed_m_s = cmd.airspeed_m_s;
        input.uav_x_m += cmd.airspeed_m_s * input.uav_heading_rad.cos() + input.wind_vx_m_s;
        input.uav_y_m += cmd.airspeed_m_s * input.uav_heading_rad.sin() + input.wind_vy_m_s;
        input.target_x_m += input.target_vx_m_s;
    }
    let allocations = region.change().allocations + region.change().reallocations;
    // SAFETY: `law` came from `standoff_law_create` and is destroyed once.
    unsafe { standoff_law_destroy(law) };
    (allocations, off_nominal)
}

#[test]
fn commands_allocate_nothing() {
    let options = |law, infeasible_orbit| StandoffOptions {
        law,
        radius_m: 30.0,
        direction: STANDOFF_DIRECTION_CCW,
        infeasible_orbit,
    };
    let mut plus_off_nominal = 0;
    for (name, law, infeasible) in [
        ("lvfg", STANDOFF_LAW_LVFG, 0),
        ("tvfg", STANDOFF_LAW_TVFG, 0),
        ("tlvfg", STANDOFF_LAW_TLVFG, 0),
        (
            "tlvfg-plus receding horizon",
            STANDOFF_LAW_TLVFG_PLUS,
            STANDOFF_INFEASIBLE_RECEDING_HORIZON,
        ),
        (
            "tlvfg-plus turn-limited",
            STANDOFF_LAW_TLVFG_PLUS,
            STANDOFF_INFEASIBLE_TURN_LIMITED,
        ),
        (
            "tlvfg-plus adapt radius",
            STANDOFF_LAW_TLVFG_PLUS,
            STANDOFF_INFEASIBLE_ADAPT_RADIUS,
        ),
    ] {
        for target_vx_m_s in [0.0, 5.0, 12.0] {
            let (allocations, off_nominal) = fly(options(law, infeasible), target_vx_m_s);
            assert_eq!(
                allocations, 0,
                "{name}, target {target_vx_m_s} m/s: allocations"
            );
            if law == STANDOFF_LAW_TLVFG_PLUS {
                plus_off_nominal += off_nominal;
            }
        }
    }
    // The counted flights reach the modes that plan (turn-limited orbit, station keeping).
    assert!(
        plus_off_nominal > 1000,
        "tlvfg-plus left nominal {plus_off_nominal} times"
    );
}
