//! Stack per command: each law's `command` needs at most [`BUDGET`] bytes of stack,
//! measured, on its heaviest path; for `tlvfg-plus` the orbit plan and the receding
//! horizon with its longest plan, 24 samples, which needs the budget only with its 31 KB
//! working memory off the stack (`TangentLyapunovPlus::command_with`; on the stack, through
//! `GuidanceLaw::command`, at most [`SCRATCH_ON_STACK`]).
//!
//! Method (no `unsafe`, which the workspace forbids): a child process (this test binary,
//! re-run on [`probe`]) runs one command on a 256 KB thread after descending `depth`
//! frames of a recursion with a 64-byte local each, and prints how many bytes the
//! recursion took (the distance between the locals' addresses at the top and the bottom).
//! Too deep a descent overflows the stack and kills the child. Bisecting on `depth` gives
//! the most recursion that still leaves room for the command; the same for a command-free
//! baseline gives the room the thread has. The difference is the stack the command needs,
//! to within one recursion frame. The command is flown once before the descent, so
//! first-call costs (lazy symbol binding) do not count. Measured in the profile the test
//! runs in (`profile.test`: opt-level 2); `release` inlines differently.

use std::hint::black_box;
use std::process::Command;

use glam::DVec2;
use standoff_guidance::{
    GuidanceInput, GuidanceLaw, HorizonScratch, InfeasibleOrbit, L1, Lvfg, Npfg, OrbitDirection,
    TangentAim, TangentLyapunov, TangentLyapunovPlus, Tvfg, UavLimits, UavState,
};

/// The stack one command may use (bytes): flight-controller tasks often have 4-16 KB.
const BUDGET: usize = 8 * 1024;

/// The stack of the receding horizon with its working memory on the stack (bytes).
const SCRATCH_ON_STACK: usize = 36 * 1024;

/// The variable naming the probe a child runs: `CASE DEPTH`.
const PROBE_ENV: &str = "STANDOFF_STACK_PROBE";

/// Stack of the probe's thread (bytes).
const THREAD_STACK: usize = 256 * 1024;

/// Bytes of the local in each recursion frame.
const PAD: usize = 64;

/// The case `name`: what it runs, built before the descent (a law and its input).
fn case(name: &str) -> Option<Box<dyn Fn() + Send>> {
    if let Some(law_name) = name.strip_suffix("+scratch") {
        // tlvfg-plus with the receding horizon's working memory off the stack.
        let (_, input) = law_case(law_name)?;
        let law = plus_law(law_name)?;
        let scratch = std::cell::RefCell::new(Box::new(HorizonScratch::new()));
        return Some(Box::new(move || {
            let mut scratch = scratch.borrow_mut();
            black_box(law.command_with(black_box(&input), &mut scratch));
        }));
    }
    let (law, input) = law_case(name)?;
    Some(Box::new(move || {
        black_box(law.command(black_box(&input)));
    }))
}

/// The `tlvfg-plus` law of case `name`.
fn plus_law(name: &str) -> Option<TangentLyapunovPlus> {
    let plus = TangentLyapunovPlus::new(30.0, OrbitDirection::Ccw);
    Some(match name {
        "plus-turn-limited" => plus.with_infeasible_orbit(InfeasibleOrbit::TurnLimited),
        "plus-adapt" => plus.with_infeasible_orbit(InfeasibleOrbit::AdaptRadius),
        n if n.starts_with("plus-") => plus,
        _ => return None,
    })
}

/// The law cases: the law and its input.
fn law_case(name: &str) -> Option<(Box<dyn GuidanceLaw + Send>, GuidanceInput)> {
    let band = UavLimits {
        speed_min_m_s: 10.0,
        speed_max_m_s: 20.0,
        turn_rate_max_rad_s: 30f64.to_radians(),
        min_turn_radius_m: None,
    };
    let input = |rel_pos: DVec2, heading_deg: f64, target_vel: DVec2, wind_vel: DVec2, dt_s| {
        GuidanceInput {
            rel_pos,
            target_vel,
            wind_vel,
            uav: UavState::new(rel_pos, f64::to_radians(heading_deg), 14.0),
            limits: band,
            dt_s,
        }
    };
    let (out, target, calm) = (DVec2::new(120.0, 40.0), DVec2::new(5.0, 0.0), DVec2::ZERO);
    let ccw = OrbitDirection::Ccw;
    let plus = TangentLyapunovPlus::new(30.0, ccw);
    // Near the circle, so the receding horizon plans; dt 0.25 s gives its longest plan.
    let near = DVec2::new(33.0, 4.0);
    // 31 m upwind-side of the target in a 13 m/s wind: the receding-horizon hold.
    let hold = |dt_s| {
        input(
            DVec2::new(-31.0, 3.0),
            180.0,
            calm,
            DVec2::new(13.0, 0.0),
            dt_s,
        )
    };
    Some(match name {
        "baseline" => (
            Box::new(Lvfg::new(30.0, ccw)),
            input(out, 0.0, calm, calm, 1.0),
        ),
        "lvfg" => (
            Box::new(Lvfg::new(30.0, ccw)),
            input(out, 0.0, target, calm, 1.0),
        ),
        "tvfg" => (
            Box::new(Tvfg::new(30.0, ccw)),
            input(out, 0.0, target, calm, 1.0),
        ),
        "tlvfg" => (
            Box::new(TangentLyapunov::new(30.0, ccw)),
            input(out, 0.0, target, calm, 1.0),
        ),
        "tlvfg-chord" => (
            Box::new(TangentLyapunov::new(30.0, ccw).with_aim(TangentAim::ChordMidpoint)),
            input(out, 0.0, target, calm, 1.0),
        ),
        "npfg" => (
            Box::new(Npfg::new(30.0, ccw, 14.0)),
            input(out, 0.0, target, DVec2::new(4.0, 3.0), 1.0),
        ),
        "l1" => (
            Box::new(L1::new(30.0, ccw)),
            input(out, 0.0, target, DVec2::new(4.0, 3.0), 1.0),
        ),
        "plus-nominal" => (Box::new(plus), input(near, 90.0, calm, calm, 0.25)),
        "plus-receding-orbit" => (Box::new(plus), input(near, 90.0, target, calm, 0.25)),
        "plus-receding-hold" => (Box::new(plus), hold(0.25)),
        "plus-receding-orbit-dt1" => (Box::new(plus), input(near, 90.0, target, calm, 1.0)),
        "plus-receding-hold-dt1" => (Box::new(plus), hold(1.0)),
        "plus-receding-orbit-dt0.8" => (Box::new(plus), input(near, 90.0, target, calm, 0.8)),
        "plus-turn-limited" => (
            Box::new(plus.with_infeasible_orbit(InfeasibleOrbit::TurnLimited)),
            input(near, 90.0, target, calm, 0.25),
        ),
        "plus-adapt" => (
            Box::new(plus.with_infeasible_orbit(InfeasibleOrbit::AdaptRadius)),
            input(near, 90.0, target, calm, 0.25),
        ),
        "plus-drift" => (
            Box::new(plus),
            input(near, 90.0, calm, DVec2::new(22.0, 0.0), 0.25),
        ),
        _ => return None,
    })
}

/// Descends `depth` frames, then runs `run`; returns the address of this frame's local.
#[inline(never)]
fn descend(depth: usize, run: &dyn Fn(), bottom: &mut usize) -> usize {
    let pad = black_box([0u8; PAD]);
    if depth == 0 {
        *bottom = &pad as *const _ as usize;
        run();
    } else {
        descend(depth - 1, run, bottom);
    }
    black_box(&pad) as *const _ as usize
}

/// The child's side: runs the probe named by [`PROBE_ENV`] (nothing when unset) and
/// prints `recursion BYTES`.
#[test]
fn probe() {
    let Ok(spec) = std::env::var(PROBE_ENV) else {
        return;
    };
    let (name, depth) = spec.split_once(' ').expect("CASE DEPTH");
    let depth: usize = depth.parse().expect("depth");
    let baseline = name == "baseline";
    let run = case(name).expect("known case");
    let bytes = std::thread::Builder::new()
        .stack_size(THREAD_STACK)
        .spawn(move || {
            let run = || {
                if !baseline {
                    run();
                }
            };
            run();
            let mut bottom = 0;
            let top = descend(depth, &run, &mut bottom);
            top - bottom
        })
        .expect("spawn")
        .join()
        .expect("probe thread");
    println!("recursion {bytes}");
}

/// Runs the probe `name` at `depth` in a child: `Some(recursion bytes)`, `None` when the
/// child died (stack overflow).
fn run_probe(name: &str, depth: usize) -> Option<usize> {
    let out = Command::new(std::env::current_exe().expect("test binary"))
        .args(["stack::probe", "--exact", "--nocapture", "--test-threads=1"])
        .env(PROBE_ENV, format!("{name} {depth}"))
        .output()
        .expect("run the probe");
    if !out.status.success() {
        return None;
    }
    let stdout = String::from_utf8_lossy(&out.stdout);
    stdout
        .lines()
        .find_map(|l| l.split_once("recursion ").map(|(_, b)| b))
        .map(|b| b.trim().parse().expect("bytes"))
}

/// The most recursion (bytes) that still leaves room for probe `name`, by bisection.
fn room(name: &str) -> usize {
    let (mut lo, mut hi) = (0, THREAD_STACK / PAD);
    let mut best = run_probe(name, 0).unwrap_or_else(|| panic!("{name} overflows alone"));
    assert!(
        run_probe(name, hi).is_none(),
        "{name}: the descent does not overflow"
    );
    while hi - lo > 1 {
        let mid = (lo + hi) / 2;
        match run_probe(name, mid) {
            Some(bytes) => (lo, best) = (mid, bytes),
            None => hi = mid,
        }
    }
    best
}

#[test]
fn every_command_fits_in_8_kb_of_stack() {
    if std::env::var_os(PROBE_ENV).is_some() {
        return; // a child runs `probe` only
    }
    let free = room("baseline");
    // Within BUDGET: every law's command, tlvfg-plus's with the receding horizon's
    // working memory from the caller (`TangentLyapunovPlus::command_with`).
    let within = [
        "lvfg",
        "tvfg",
        "tlvfg",
        "tlvfg-chord",
        "npfg",
        "l1",
        "plus-nominal",
        "plus-turn-limited",
        "plus-adapt",
        "plus-drift",
        "plus-nominal+scratch",
        "plus-receding-orbit+scratch",
        "plus-receding-hold+scratch",
        "plus-receding-orbit-dt1+scratch",
    ];
    // Within SCRATCH_ON_STACK: the receding horizon with its 31 KB working memory on the
    // stack (`GuidanceLaw::command` of tlvfg-plus where it plans), whatever the
    // plan's length (dt 1 s: 12 samples, 0.8 s: 15, 0.25 s: 24).
    let on_stack = [
        "plus-receding-orbit",
        "plus-receding-hold",
        "plus-receding-orbit-dt1",
        "plus-receding-hold-dt1",
        "plus-receding-orbit-dt0.8",
    ];
    let mut report = String::new();
    let mut over = Vec::new();
    for (names, bound) in [(&within[..], BUDGET), (&on_stack[..], SCRATCH_ON_STACK)] {
        for &name in names {
            let used = free.saturating_sub(room(name));
            report += &format!("{name}: {used} bytes (bound {bound})\n");
            if used > bound {
                over.push(name);
            }
        }
    }
    println!("stack per command (to within one {PAD}-byte frame and its overhead):\n{report}");
    assert!(over.is_empty(), "over their bound: {over:?}\n{report}");
}
