//! The C program `tests/c/fly.c`, compiled with the system C compiler (`$CC`, else `cc`)
//! against `include/standoff.h` and the crate's static library, flies fig12 wind-2 and
//! fig13 target-5 (lvfg, tlvfg and tlvfg-plus each) and must print the trajectory the same
//! loop flies in Rust through `standoff-guidance`, to 1e-12 m; its error checks (bad
//! options, null pointers, NaN and infinite inputs) must all pass.

use std::path::{Path, PathBuf};
use std::process::Command;

use glam::DVec2;
use standoff_guidance::{
    GuidanceInput, GuidanceLaw, GuidanceMode, Lvfg, OrbitDirection, TangentLyapunov,
    TangentLyapunovPlus, UavLimits, UavState,
};

/// Largest allowed position difference between the C and the Rust trajectory (m).
const TOLERANCE_M: f64 = 1e-12;

/// The static library cargo built with this test (`libstandoff_ffi.a` in the profile
/// folder, or a hashed copy in `deps/`), found from the test executable's folder.
fn static_lib() -> PathBuf {
    let exe = std::env::current_exe().expect("the test knows its executable");
    let deps = exe.parent().expect("the executable is in a folder");
    let profile = deps.parent().expect("deps/ is in the profile folder");
    let mut found: Vec<PathBuf> = Vec::new();
    for dir in [profile, deps] {
        let Ok(entries) = std::fs::read_dir(dir) else {
            continue;
        };
        for e in entries.flatten() {
            let name = e.file_name().to_string_lossy().into_owned();
            if name.starts_with("libstandoff_ffi") && name.ends_with(".a") {
                found.push(e.path());
            }
        }
    }
    // The newest one is this build's.
    found.sort_by_key(|p| std::fs::metadata(p).and_then(|m| m.modified()).ok());
    found.pop().unwrap_or_else(|| {
        panic!(
            "no libstandoff_ffi.a in {} or {} (crate-type staticlib should put it there)",
            profile.display(),
            deps.display()
        )
    })
}

/// Compiles and links `tests/c/fly.c` into the profile folder and returns the program.
fn build_c_program() -> PathBuf {
    let crate_dir = Path::new(env!("CARGO_MANIFEST_DIR"));
    let lib = static_lib();
    let out_dir = lib
        .parent()
        .expect("the library is in a folder")
        .join("standoff-ffi-c");
    std::fs::create_dir_all(&out_dir).expect("create the C output folder");
    let exe = out_dir.join("fly");
    let cc = std::env::var("CC").unwrap_or_else(|_| "cc".to_owned());
    let output = Command::new(&cc)
        .args([
            "-std=c11",
            "-O2",
            "-ffp-contract=off",
            "-Wall",
            "-Wextra",
            "-Werror",
        ])
        .arg("-I")
        .arg(crate_dir.join("include"))
        .arg(crate_dir.join("tests/c/fly.c"))
        .arg(&lib)
        .args(["-lpthread", "-ldl", "-lm", "-o"])
        .arg(&exe)
        .output()
        .unwrap_or_else(|e| {
            panic!(
                "cannot run the C compiler `{cc}` ({e}): this test needs a system C compiler \
                 (install gcc, e.g. `apt-get install -y gcc`, or set CC)"
            )
        });
    assert!(
        output.status.success(),
        "`{cc}` failed to build tests/c/fly.c:\n{}",
        String::from_utf8_lossy(&output.stderr)
    );
    exe
}

/// One printed sample: position (m), heading (rad), airspeed (m/s), mode code, feasible.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Sample {
    pos: DVec2,
    heading_rad: f64,
    speed_m_s: f64,
    mode: u32,
    feasible: i32,
}

/// The mode codes of the C ABI (`STANDOFF_MODE_*`).
fn mode_code(mode: GuidanceMode) -> u32 {
    match mode {
        GuidanceMode::Nominal => standoff_ffi::STANDOFF_MODE_NOMINAL,
        GuidanceMode::RadiusAdapted { .. } => standoff_ffi::STANDOFF_MODE_RADIUS_ADAPTED,
        GuidanceMode::TurnLimited { .. } => standoff_ffi::STANDOFF_MODE_TURN_LIMITED,
        GuidanceMode::StationKeeping => standoff_ffi::STANDOFF_MODE_STATION_KEEPING,
        GuidanceMode::MinimumDrift => standoff_ffi::STANDOFF_MODE_MINIMUM_DRIFT,
        #[allow(unreachable_patterns)]
        _ => standoff_ffi::STANDOFF_MODE_OTHER,
    }
}

/// The loop of `fly.c` in Rust: `law` from (100, 100) m heading away from the target at
/// the origin, 14 m/s, 30 deg/s, dt 1 s, wind and target velocity given by speed (m/s)
/// and direction (deg), as in the scenario files.
fn fly_rust(
    law: &dyn GuidanceLaw,
    wind: (f64, f64),
    target: (f64, f64),
    steps: usize,
) -> Vec<Sample> {
    let deg = std::f64::consts::PI / 180.0;
    let heading = (0.0f64 - 100.0).atan2(0.0 - 100.0) + 180.0 * deg;
    let mut uav = UavState::new(DVec2::new(100.0, 100.0), heading, 14.0);
    let limits = UavLimits::constant_speed(14.0, 30.0 * deg);
    let wind_vel = DVec2::new(wind.0 * (wind.1 * deg).cos(), wind.0 * (wind.1 * deg).sin());
    let target_vel = DVec2::new(
        target.0 * (target.1 * deg).cos(),
        target.0 * (target.1 * deg).sin(),
    );
    let mut target_pos = DVec2::ZERO;
    let dt_s = 1.0;
    let mut out = vec![Sample {
        pos: uav.pos,
        heading_rad: uav.heading_rad,
        speed_m_s: uav.speed_m_s,
        mode: 0,
        feasible: 1,
    }];
    for _ in 0..steps {
        let input = GuidanceInput {
            rel_pos: uav.pos - target_pos,
            target_vel,
            wind_vel,
            uav,
            limits,
            dt_s,
        };
        let cmd = law.command(&input);
        uav.step(&cmd, &limits, wind_vel, dt_s);
        target_pos += dt_s * target_vel;
        out.push(Sample {
            pos: uav.pos,
            heading_rad: uav.heading_rad,
            speed_m_s: uav.speed_m_s,
            mode: mode_code(cmd.mode),
            feasible: i32::from(cmd.feasible),
        });
    }
    out
}

/// The samples of `scenario` / `law` in the C program's output.
fn c_samples(stdout: &str, scenario: &str, law: &str) -> Vec<Sample> {
    stdout
        .lines()
        .filter_map(|line| {
            let f: Vec<&str> = line.split_whitespace().collect();
            (f.len() == 10 && f[0] == "traj" && f[1] == scenario && f[2] == law).then(|| {
                let num = |i: usize| f[i].parse::<f64>().expect("a number");
                Sample {
                    pos: DVec2::new(num(4), num(5)),
                    heading_rad: num(6),
                    speed_m_s: num(7),
                    mode: f[8].parse().expect("a mode code"),
                    feasible: f[9].parse().expect("0 or 1"),
                }
            })
        })
        .collect()
}

#[test]
fn c_program_flies_the_rust_trajectories_and_gets_error_codes() {
    let exe = build_c_program();
    let run = Command::new(&exe).output().expect("run the C program");
    let stdout = String::from_utf8_lossy(&run.stdout);
    assert!(
        run.status.success(),
        "fly.c failed ({}):\n{}",
        run.status,
        String::from_utf8_lossy(&run.stderr)
    );
    let checks: usize = stdout
        .lines()
        .find_map(|l| l.strip_prefix("checks ok "))
        .and_then(|n| n.trim().parse().ok())
        .expect("fly.c reports its error checks");
    assert!(checks > 50, "only {checks} error checks ran in C");

    let ccw = OrbitDirection::Ccw;
    let laws: [(&str, Box<dyn GuidanceLaw>); 3] = [
        ("lvfg", Box::new(Lvfg::new(30.0, ccw))),
        ("tlvfg", Box::new(TangentLyapunov::new(30.0, ccw))),
        ("tlvfg-plus", Box::new(TangentLyapunovPlus::new(30.0, ccw))),
    ];
    let scenarios = [
        ("fig12-wind02", (2.0, -45.0), (0.0, 0.0), 600),
        ("fig13-target05-wind00", (0.0, -45.0), (5.0, 18.0), 300),
    ];
    let mut worst = 0.0f64;
    for (scenario, wind, target, steps) in scenarios {
        for (name, law) in &laws {
            let rust = fly_rust(law.as_ref(), wind, target, steps);
            let c = c_samples(&stdout, scenario, name);
            assert_eq!(c.len(), rust.len(), "{scenario} {name}: samples");
            for (k, (c, r)) in c.iter().zip(&rust).enumerate() {
                let d = (c.pos - r.pos).length();
                worst = worst.max(d);
                assert!(
                    d <= TOLERANCE_M,
                    "{scenario} {name} sample {k}: C {:?} vs Rust {:?} ({d:e} m apart)",
                    c.pos,
                    r.pos
                );
                assert!(
                    (c.heading_rad - r.heading_rad).abs() <= 1e-12
                        && (c.speed_m_s - r.speed_m_s).abs() <= 1e-12,
                    "{scenario} {name} sample {k}: C {c:?} vs Rust {r:?}"
                );
                assert_eq!(
                    (c.mode, c.feasible),
                    (r.mode, r.feasible),
                    "{scenario} {name} sample {k}"
                );
            }
            // The flight is a real one: it ends near the standoff circle's scale.
            let last = rust.last().unwrap().pos;
            assert!(
                last.is_finite() && last.length() < 2000.0,
                "{scenario} {name}: {last}"
            );
        }
    }
    println!("max |C - Rust| position difference: {worst:e} m");
}
