//! The command path allocates nothing: every law flown for 10^4 samples under a counting
//! global allocator, with zero allocations inside the loop.
//!
//! Its own test binary, the one exception to the crate's single integration binary
//! (`tests/it/main.rs`): a `#[global_allocator]` is per binary, and counting every
//! allocation of the `it` binary would count its other tests' too. The allocator is
//! `stats_alloc`'s (a wrapper of the system allocator), since the workspace forbids the
//! `unsafe` a hand-written one needs. One `#[test]` only, so no other test runs (and
//! allocates) while a flight is counted.

use glam::DVec2;
use standoff_guidance::{
    GuidanceInput, GuidanceLaw, GuidanceMode, HorizonScratch, InfeasibleOrbit, Lvfg,
    OrbitDirection, TangentAim, TangentLyapunov, TangentLyapunovPlus, Tvfg, UavLimits, UavState,
};
use stats_alloc::{INSTRUMENTED_SYSTEM, Region, StatsAlloc};
use std::alloc::System;

#[global_allocator]
static GLOBAL: &StatsAlloc<System> = &INSTRUMENTED_SYSTEM;

/// Samples per flight.
const STEPS: usize = 10_000;

/// The airspeed band of `tlvfg-plus`'s tests: 10-20 m/s, 30 deg/s.
fn band() -> UavLimits {
    UavLimits {
        speed_min_m_s: 10.0,
        speed_max_m_s: 20.0,
        turn_rate_max_rad_s: 30f64.to_radians(),
        min_turn_radius_m: None,
    }
}

/// A flight: target from the origin at `target_vel`, in `wind_vel`, sampled every `dt_s`.
struct Case<'a> {
    name: &'static str,
    law: &'a dyn GuidanceLaw,
    target_vel: DVec2,
    wind_vel: DVec2,
    dt_s: f64,
}

/// Flies `case` for [`STEPS`] samples from 200 m east, heading north; returns the
/// allocations, reallocations and bytes allocated inside the loop, and the samples in the
/// mode the case is meant to exercise ([`meant`]).
fn fly(case: &Case<'_>) -> (usize, usize, usize, usize) {
    let limits = band();
    let mut uav = UavState::new(DVec2::new(200.0, 0.0), 90f64.to_radians(), 14.0);
    let mut target_pos = DVec2::ZERO;
    let mut seen = 0;
    let region = Region::new(GLOBAL);
    for _ in 0..STEPS {
        let input = GuidanceInput {
            rel_pos: uav.pos - target_pos,
            target_vel: case.target_vel,
            wind_vel: case.wind_vel,
            uav,
            limits,
            dt_s: case.dt_s,
        };
        let cmd = case.law.command(&input);
        seen += usize::from(meant(case.name, cmd.mode));
        uav.step(&cmd, &limits, case.wind_vel, case.dt_s);
        target_pos += case.dt_s * case.target_vel;
    }
    let stats = region.change();
    assert!(uav.pos.is_finite(), "{}", case.name);
    (
        stats.allocations,
        stats.reallocations,
        stats.bytes_allocated,
        seen,
    )
}

/// Whether `mode` is the one the case `name` is meant to exercise.
fn meant(name: &str, mode: GuidanceMode) -> bool {
    match name {
        "tlvfg-plus" | "tlvfg-plus P14" => matches!(mode, GuidanceMode::TurnLimited { .. }),
        "tlvfg-plus hold" => mode == GuidanceMode::StationKeeping,
        "tlvfg-plus drift" => mode == GuidanceMode::MinimumDrift,
        "tlvfg-plus adapt" => matches!(mode, GuidanceMode::RadiusAdapted { .. }),
        _ => mode == GuidanceMode::Nominal,
    }
}

#[test]
fn no_law_allocates_on_the_command_path() {
    let lvfg = Lvfg::new(30.0, OrbitDirection::Ccw);
    let tvfg = Tvfg::new(30.0, OrbitDirection::Ccw);
    let tplus = TangentLyapunov::new(30.0, OrbitDirection::Ccw);
    let chord = TangentLyapunov::new(30.0, OrbitDirection::Cw).with_aim(TangentAim::ChordMidpoint);
    let plus = TangentLyapunovPlus::new(30.0, OrbitDirection::Ccw);
    let p14 = plus.with_infeasible_orbit(InfeasibleOrbit::TurnLimited);
    let adapt = plus.with_infeasible_orbit(InfeasibleOrbit::AdaptRadius);
    let target = DVec2::new(5.0, 0.0);
    let calm = DVec2::ZERO;
    let cases = [
        Case {
            name: "lvfg",
            law: &lvfg,
            target_vel: target,
            wind_vel: calm,
            dt_s: 1.0,
        },
        Case {
            name: "tvfg",
            law: &tvfg,
            target_vel: target,
            wind_vel: calm,
            dt_s: 1.0,
        },
        Case {
            name: "tlvfg",
            law: &tplus,
            target_vel: target,
            wind_vel: calm,
            dt_s: 1.0,
        },
        Case {
            name: "tlvfg chord",
            law: &chord,
            target_vel: target,
            wind_vel: calm,
            dt_s: 1.0,
        },
        // The infeasible circle: the receding horizon refines the turn-limited orbit, with
        // 12 samples per plan at dt 1 s (the longest plan, 24 samples, at dt 0.5 s below,
        // with `command_with`).
        Case {
            name: "tlvfg-plus",
            law: &plus,
            target_vel: target,
            wind_vel: calm,
            dt_s: 1.0,
        },
        // Stationary target in 13 m/s wind: station keeping, refined from two starts.
        Case {
            name: "tlvfg-plus hold",
            law: &plus,
            target_vel: calm,
            wind_vel: DVec2::new(13.0, 0.0),
            dt_s: 1.0,
        },
        // Drift above the airspeed band: minimum drift.
        Case {
            name: "tlvfg-plus drift",
            law: &plus,
            target_vel: calm,
            wind_vel: DVec2::new(22.0, 0.0),
            dt_s: 1.0,
        },
        Case {
            name: "tlvfg-plus P14",
            law: &p14,
            target_vel: target,
            wind_vel: calm,
            dt_s: 1.0,
        },
        Case {
            name: "tlvfg-plus adapt",
            law: &adapt,
            target_vel: target,
            wind_vel: calm,
            dt_s: 1.0,
        },
        // The nominal orbit: a stationary target in calm air.
        Case {
            name: "tlvfg-plus nominal",
            law: &plus,
            target_vel: calm,
            wind_vel: calm,
            dt_s: 1.0,
        },
    ];
    // The harness's main thread may still allocate (its bookkeeping) while the first
    // flight starts, and the counter sees every thread: a flight that counts allocations
    // is flown again, up to twice. An allocating command path shows on every attempt.
    for case in &cases {
        let (mut allocs, mut reallocs, mut bytes, mut seen) = fly(case);
        for _ in 0..2 {
            if (allocs, reallocs, bytes) == (0, 0, 0) {
                break;
            }
            (allocs, reallocs, bytes, seen) = fly(case);
        }
        assert_eq!(
            (allocs, reallocs, bytes),
            (0, 0, 0),
            "{}: allocations, reallocations, bytes in {STEPS} commands",
            case.name
        );
        // The flights reach the paths they are meant to exercise.
        assert!(seen > STEPS / 2, "{}: {seen} of {STEPS}", case.name);
    }
    // tlvfg-plus with the receding horizon's working memory from the caller, made before
    // the loop, and its longest plans (24 samples at dt 0.5 s): no allocation either.
    let mut scratch = Box::new(HorizonScratch::new());
    let limits = band();
    let mut uav = UavState::new(DVec2::new(200.0, 0.0), 90f64.to_radians(), 14.0);
    let mut target_pos = DVec2::ZERO;
    let region = Region::new(GLOBAL);
    for _ in 0..STEPS {
        let input = GuidanceInput {
            rel_pos: uav.pos - target_pos,
            target_vel: target,
            wind_vel: calm,
            uav,
            limits,
            dt_s: 0.5,
        };
        let cmd = plus.command_with(&input, &mut scratch);
        uav.step(&cmd, &limits, calm, 0.5);
        target_pos += 0.5 * target;
    }
    let stats = region.change();
    assert_eq!(
        (
            stats.allocations,
            stats.reallocations,
            stats.bytes_allocated
        ),
        (0, 0, 0),
        "command_with"
    );
    // The counter counts: an allocation in the region shows.
    let region = Region::new(GLOBAL);
    let v = std::hint::black_box(vec![GuidanceMode::Nominal; 3]);
    assert!(region.change().allocations >= 1);
    drop(v);
}
