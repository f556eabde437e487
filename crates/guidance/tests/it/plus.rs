//! `tlvfg-plus` against issue 9's Done-when, flown through the sim's sampled loop
//! (sample, command, turn-limited heading-then-move step; metrics as standoff-sim's).

use approx::assert_abs_diff_eq;
use glam::DVec2;
use standoff_guidance::{
    GuidanceLaw, GuidanceMode, InfeasibleOrbit, OrbitDirection, TangentLyapunov,
    TangentLyapunovPlus, UavLimits, UavState, asb_bound_tlvfg, forward_orbit_radius_bound_m,
};

use crate::flight::Flight;

/// Issue 9's UAV: 10-20 m/s, 30 deg/s.
fn band_limits() -> UavLimits {
    UavLimits {
        speed_min_m_s: 10.0,
        speed_max_m_s: 20.0,
        turn_rate_max_rad_s: 30f64.to_radians(),
        min_turn_radius_m: None,
    }
}

/// Wind `speed_m_s` blowing toward `toward_deg`.
fn wind(speed_m_s: f64, toward_deg: f64) -> DVec2 {
    speed_m_s * DVec2::from_angle(toward_deg.to_radians())
}

/// The per-sample record of a run.
struct Run {
    ranges: Vec<f64>,
    modes: Vec<GuidanceMode>,
    rel_pos: Vec<DVec2>,
}

impl Run {
    /// Index of the first sample within `tol` of `radius` (the sim's `time_to_orbit`).
    fn orbit_index(&self, radius: f64, tol: f64) -> Option<usize> {
        self.ranges.iter().position(|r| (r - radius).abs() <= tol)
    }
    /// Share of samples from `from` on within `fov`.
    fn fov_fraction_from(&self, from: usize, fov: f64) -> f64 {
        let s = &self.ranges[from..];
        s.iter().filter(|r| **r <= fov).count() as f64 / s.len() as f64
    }
    /// The angle each second-half step turns about the target, counted positive in `dir`.
    fn step_angles(&self, dir: OrbitDirection) -> Vec<f64> {
        let sign = dir.sign();
        let s = &self.rel_pos[self.rel_pos.len() / 2..];
        s.windows(2).map(|w| sign * w[0].angle_to(w[1])).collect()
    }
    /// Share of second-half steps that turn about the target in `dir`.
    fn share_turning(&self, dir: OrbitDirection) -> f64 {
        let a = self.step_angles(dir);
        a.iter().filter(|x| **x > 0.0).count() as f64 / a.len() as f64
    }
    /// Turns about the target over the second half, counted in `dir` (negative: the
    /// other way).
    fn turns_about_target(&self, dir: OrbitDirection) -> f64 {
        self.step_angles(dir).iter().sum::<f64>() / std::f64::consts::TAU
    }
    /// Largest range over the second half.
    fn max_second_half(&self) -> f64 {
        self.ranges[self.ranges.len() / 2..]
            .iter()
            .cloned()
            .fold(0.0, f64::max)
    }
    /// RMS of `r - radius` over the second half (the sim's default steady window).
    fn rms_second_half(&self, radius: f64) -> f64 {
        let s = &self.ranges[self.ranges.len() / 2..];
        (s.iter().map(|r| (r - radius).powi(2)).sum::<f64>() / s.len() as f64).sqrt()
    }
}

/// Flies `law` for `duration_s` at `dt_s = 1` against a target starting at the origin
/// with constant `target_vel`, samples `k = 0..=steps` as standoff-sim does.
fn fly(
    law: &dyn GuidanceLaw,
    limits: UavLimits,
    uav: UavState,
    target_vel: DVec2,
    wind_vel: DVec2,
    duration_s: f64,
) -> Run {
    let flight = Flight {
        law,
        limits,
        wind_vel,
        target_vel,
        dt_s: 1.0,
    };
    let steps = (duration_s / flight.dt_s) as usize;
    let mut run = Run {
        ranges: Vec::new(),
        modes: Vec::new(),
        rel_pos: Vec::new(),
    };
    // The step after the last sample is flown too, and not looked at.
    flight.fly(uav, steps + 1, |input, cmd| {
        run.ranges.push(input.rel_pos.length());
        run.rel_pos.push(input.rel_pos);
        run.modes.push(cmd.mode);
    });
    run
}

/// Fig. 13 start: (100, 100) m heading away from the target, 14 m/s.
fn fig13_start() -> UavState {
    UavState::new(DVec2::new(100.0, 100.0), 45f64.to_radians(), 14.0)
}

/// Fig. 13's target: 5 m/s toward pi/10 (18 deg) from the origin.
fn fig13_target() -> DVec2 {
    5.0 * DVec2::from_angle(18f64.to_radians())
}

#[test]
fn calm_stationary_orbit_flies_at_min_speed_and_reaches_prop3_bias() {
    let plus = TangentLyapunovPlus::new(30.0, OrbitDirection::Ccw);
    let run = fly(
        &plus,
        band_limits(),
        fig13_start(),
        DVec2::ZERO,
        DVec2::ZERO,
        300.0,
    );
    assert!(run.modes.iter().all(|m| *m == GuidanceMode::Nominal));
    // Orbit at v_min = 10 m/s: the chord-midpoint polygon of Prop. 3(i) with L = 10 m.
    let expect = asb_bound_tlvfg(30.0, 10.0, 1.0);
    assert_abs_diff_eq!(run.rms_second_half(30.0), expect, epsilon = 1e-3);
    let tlvfg = TangentLyapunov::new(30.0, OrbitDirection::Ccw);
    let paper = fly(
        &tlvfg,
        band_limits(),
        fig13_start(),
        DVec2::ZERO,
        DVec2::ZERO,
        300.0,
    );
    assert!(run.rms_second_half(30.0) < 0.6 * paper.rms_second_half(30.0));
}

#[test]
fn slow_target_in_wind_is_orbited_nominally_and_closer_than_tlvfg() {
    // Drift |wind - target| about 3 m/s: a 60 m orbit is feasible with the schedule.
    let tv = 2.0 * DVec2::from_angle(18f64.to_radians());
    let w = wind(1.5, -45.0);
    let plus = TangentLyapunovPlus::new(60.0, OrbitDirection::Cw);
    let run = fly(&plus, band_limits(), fig13_start(), tv, w, 600.0);
    let half = &run.modes[run.modes.len() / 2..];
    assert!(half.iter().all(|m| *m == GuidanceMode::Nominal));
    let i = run.orbit_index(60.0, 2.0).expect("orbit reached");
    assert_eq!(run.fov_fraction_from(i, 80.0), 1.0);
    let paper = fly(
        &TangentLyapunov::new(60.0, OrbitDirection::Cw),
        band_limits(),
        fig13_start(),
        tv,
        w,
        600.0,
    );
    let (a, b) = (run.rms_second_half(60.0), paper.rms_second_half(60.0));
    assert!(a < 1.0 && a < b, "plus {a}, tlvfg {b}");
}

/// Issue 9's fig13 rows (target 5 m/s, wind 0 and 2 m/s, R = 30 m, FOV 50 m): by (P9) no
/// circle below about 40-43 m can be flown with a 10 m/s minimum airspeed and 30 deg/s.
/// The default (P15) flies a receding-horizon turn-limited pattern about the 30 m circle:
/// asserted are the Done-when (target in view from the first sample within 2 m of 30 m
/// on, RMS about 30 m at most 3 m; measured 2.82 / 1.87 m), the orbit sense, that it beats
/// its (P14) start, the (P9) circle and T+LVFG, and the mode report. With
/// [`InfeasibleOrbit::AdaptRadius`] the law flies the (P9) circle tightly instead.
#[test]
fn fig13_moving_target_held_within_3_m_in_view_and_adapted_circle_on_request() {
    for w in [DVec2::ZERO, wind(2.0, -45.0)] {
        let drift = (w - fig13_target()).length();
        let bound = forward_orbit_radius_bound_m(drift, &band_limits());
        assert!(bound > 33.0, "30 m (+- 3) would be flyable: bound {bound}");
        let fly_law = |law: &dyn GuidanceLaw| {
            fly(law, band_limits(), fig13_start(), fig13_target(), w, 300.0)
        };
        let plus = TangentLyapunovPlus::new(30.0, OrbitDirection::Ccw);
        let run = fly_law(&plus);
        let GuidanceMode::TurnLimited {
            min_circle_radius_m,
        } = *run.modes.last().unwrap()
        else {
            panic!("mode {:?}", run.modes.last())
        };
        assert_abs_diff_eq!(min_circle_radius_m, bound, epsilon = 0.01 * bound);
        let i = run.orbit_index(30.0, 2.0).expect("30 m reached");
        assert_eq!(run.fov_fraction_from(i, 50.0), 1.0);
        let rms = run.rms_second_half(30.0);
        assert!(rms <= 3.0, "wind {w}: rms {rms} about 30 m");
        assert_eq!(run.share_turning(OrbitDirection::Ccw), 1.0);

        let p14 = fly_law(&plus.with_infeasible_orbit(InfeasibleOrbit::TurnLimited));
        let adapting = plus.with_infeasible_orbit(InfeasibleOrbit::AdaptRadius);
        let circle = fly_law(&adapting);
        let GuidanceMode::RadiusAdapted { radius_m } = *circle.modes.last().unwrap() else {
            panic!("mode {:?}", circle.modes.last())
        };
        assert_abs_diff_eq!(radius_m, bound, epsilon = 0.01 * bound);
        let j = circle
            .orbit_index(radius_m, 2.0)
            .expect("adapted orbit reached");
        assert_eq!(circle.fov_fraction_from(j, 50.0), 1.0);
        // Held within the sampled bias of the adapted circle.
        let about_adapted = circle.rms_second_half(radius_m);
        assert!(about_adapted < 1.5, "rms about {radius_m}: {about_adapted}");

        let paper = fly_law(&TangentLyapunov::new(30.0, OrbitDirection::Ccw));
        let (p14_rms, circle_rms, paper_rms) = (
            p14.rms_second_half(30.0),
            circle.rms_second_half(30.0),
            paper.rms_second_half(30.0),
        );
        assert!(
            rms < 0.75 * p14_rms && p14_rms < 0.5 * circle_rms && p14_rms < 0.5 * paper_rms,
            "receding {rms}, turn-limited {p14_rms}, adapted circle {circle_rms}, T+LVFG {paper_rms}"
        );
    }
}

/// Wind 13 m/s, stationary target: no forward orbit of 30 m (P9 bound about 101 m), but
/// the drift is inside the airspeed band, so the law holds station upwind on the circle.
#[test]
fn wind_13_holds_station_upwind_in_view() {
    let w = wind(13.0, -45.0);
    let plus = TangentLyapunovPlus::new(30.0, OrbitDirection::Ccw);
    let run = fly(&plus, band_limits(), fig13_start(), DVec2::ZERO, w, 300.0);
    let i = run.orbit_index(30.0, 2.0).expect("station reached");
    assert_eq!(run.fov_fraction_from(i, 50.0), 1.0);
    assert!(run.modes.iter().all(|m| *m == GuidanceMode::StationKeeping));
    assert!(run.rms_second_half(30.0) < 0.1);
    let paper = fly(
        &TangentLyapunov::new(30.0, OrbitDirection::Ccw),
        band_limits(),
        fig13_start(),
        DVec2::ZERO,
        w,
        300.0,
    );
    let j = paper.orbit_index(30.0, 2.0).unwrap_or(0);
    assert!(
        paper.fov_fraction_from(j, 50.0) < 1.0,
        "T+LVFG loses the target here"
    );
}

/// Wind 22 m/s > v_max = 20 m/s: after the transient the range grows no faster than
/// 1.05 x (22 - 20) m/s, and not slower than physics allows.
#[test]
fn wind_above_max_speed_drifts_at_the_physical_minimum() {
    for toward in [-45.0, 90.0, 180.0] {
        let w = wind(22.0, toward);
        let plus = TangentLyapunovPlus::new(30.0, OrbitDirection::Ccw);
        let run = fly(&plus, band_limits(), fig13_start(), DVec2::ZERO, w, 400.0);
        assert!(run.modes.iter().all(|m| *m == GuidanceMode::MinimumDrift));
        for k in 100..run.ranges.len() - 1 {
            let rate = run.ranges[k + 1] - run.ranges[k];
            assert!(
                rate <= 1.05 * 2.0,
                "toward {toward}, t {k}: range rate {rate}"
            );
            assert!(
                rate >= 0.95 * 2.0,
                "toward {toward}, t {k}: faster than physics {rate}"
            );
        }
    }
}

/// Fig. 13's 12 m/s target in 13 m/s wind: drift 9.6 m/s, just below v_min = 10 m/s. No
/// forward orbit fits the 50 m field of view (P9: about 73 m), and the hold cannot be
/// exact: the relative speed is at least v_min - D = 0.4 m/s. The law holds station and
/// stays within the (P10) excursion estimate `(v_min - D) pi / w` of the circle.
#[test]
fn drift_just_below_min_speed_holds_station_within_the_excursion_estimate() {
    let tv = DVec2::new(12.0, 0.0);
    let w = wind(13.0, -45.0);
    let drift = (w - tv).length();
    assert!(drift < 10.0 && forward_orbit_radius_bound_m(drift, &band_limits()) > 50.0);
    let plus = TangentLyapunovPlus::new(30.0, OrbitDirection::Ccw);
    let run = fly(&plus, band_limits(), fig13_start(), tv, w, 300.0);
    assert!(run.modes.iter().all(|m| *m == GuidanceMode::StationKeeping));
    let i = run.orbit_index(30.0, 2.0).expect("station reached");
    assert_eq!(run.fov_fraction_from(i, 50.0), 1.0);
    let excursion = (10.0 - drift) * std::f64::consts::PI / 30f64.to_radians();
    assert!(
        run.rms_second_half(30.0) <= excursion,
        "{} > {excursion}",
        run.rms_second_half(30.0)
    );
}

/// (P14) over the drifts where it applies (below `v_min`, orbit preferred to the hold):
/// targets at 2-6 m/s in four directions, both orbit senses. The turn-limited pattern
/// stays within 5 m beyond the (P9) circle's radius and beats that circle on RMS about
/// 30 m. (It does not always stay nearer than the circle: at 6 m/s its downwind bulge
/// peaks at about 52 m against the 48.9 m circle.)
#[test]
fn turn_limited_orbit_is_bounded_and_closer_than_the_adapted_circle() {
    let mut worst: f64 = 0.0;
    for speed in [2.0, 3.0, 4.0, 5.0, 6.0] {
        for heading_deg in [0.0, 200.0] {
            for dir in [OrbitDirection::Ccw, OrbitDirection::Cw] {
                let target_vel = speed * DVec2::from_angle(f64::to_radians(heading_deg));
                let plus = TangentLyapunovPlus::new(30.0, dir)
                    .with_infeasible_orbit(InfeasibleOrbit::TurnLimited);
                let run = fly(
                    &plus,
                    band_limits(),
                    fig13_start(),
                    target_vel,
                    DVec2::ZERO,
                    400.0,
                );
                let limited = run
                    .modes
                    .iter()
                    .filter(|m| matches!(m, GuidanceMode::TurnLimited { .. }))
                    .count();
                if limited == 0 {
                    continue; // the circle is flyable (or the hold wins): not (P14)
                }
                let bound = forward_orbit_radius_bound_m(speed, &band_limits());
                let second_half = &run.ranges[run.ranges.len() / 2..];
                let max_range = second_half.iter().cloned().fold(0.0, f64::max);
                assert!(
                    max_range < bound + 5.0,
                    "{speed} m/s toward {heading_deg} deg {dir:?}: range up to {max_range} (P9 {bound})"
                );
                let circle = fly(
                    &plus.with_infeasible_orbit(InfeasibleOrbit::AdaptRadius),
                    band_limits(),
                    fig13_start(),
                    target_vel,
                    DVec2::ZERO,
                    400.0,
                );
                let (a, b) = (run.rms_second_half(30.0), circle.rms_second_half(30.0));
                assert!(
                    a < b,
                    "{speed} m/s {heading_deg} deg {dir:?}: {a} vs circle {b}"
                );
                worst = worst.max(a / b);
            }
        }
    }
    assert!(worst > 0.0, "no case flew the turn-limited orbit");
}

/// (P15) over the drifts below `v_min` where the circle is infeasible: targets at
/// 3-9.5 m/s in four directions, both orbit senses, calm air. In every case the
/// receding-horizon plan beats the law without it ((P14) or the (P10) hold, whichever the
/// plan picks) on RMS about 30 m and on the peak range, and keeps the target in view at
/// least as often. Up to 6 m/s, where it flies the orbit, the target stays in a 50 m view
/// from the orbit on, the peak stays inside the (P9) circle's radius, and the orbit sense
/// is kept (over 90% of the steps and at least 5 turns in 200 s; at 6 m/s a few steps of
/// the downwind turn run backwards). Measured (RMS, plan vs start): 0.13 vs 0.60 m at
/// 3 m/s, 2.8 vs 5.7 m at 5, 4.5-4.9 vs 8.9 m at 6, 3.9-6.9 vs 15-22 m at 6.5-7 (in view
/// 97-100% against 79%), 0.25 vs 1.7-2.0 m at 9.5 m/s.
#[test]
fn receding_horizon_beats_its_start_below_min_speed() {
    for speed in [3.0, 4.0, 5.0, 6.0, 6.5, 7.0, 8.0, 9.0, 9.5] {
        for heading_deg in [0.0, 90.0, 200.0, 300.0] {
            for dir in [OrbitDirection::Ccw, OrbitDirection::Cw] {
                let target_vel = speed * DVec2::from_angle(f64::to_radians(heading_deg));
                let plus = TangentLyapunovPlus::new(30.0, dir);
                let fly_law = |law: &dyn GuidanceLaw| {
                    fly(
                        law,
                        band_limits(),
                        fig13_start(),
                        target_vel,
                        DVec2::ZERO,
                        400.0,
                    )
                };
                let run = fly_law(&plus);
                let start = fly_law(&plus.with_infeasible_orbit(InfeasibleOrbit::TurnLimited));
                let case = format!("{speed} m/s toward {heading_deg} deg {dir:?}");
                let (a, b) = (run.rms_second_half(30.0), start.rms_second_half(30.0));
                assert!(a < b, "{case}: {a} vs {b} without the plan");
                let i = run.orbit_index(30.0, 2.0).expect("orbit reached");
                let j = start.orbit_index(30.0, 2.0).unwrap_or(0);
                let (fov, start_fov) = (
                    run.fov_fraction_from(i, 50.0),
                    start.fov_fraction_from(j, 50.0),
                );
                assert!(fov >= start_fov, "{case}: in view {fov} vs {start_fov}");
                let (peak, start_peak) = (run.max_second_half(), start.max_second_half());
                assert!(peak < start_peak, "{case}: peak {peak} vs {start_peak}");
                if speed <= 6.0 {
                    assert_eq!(fov, 1.0, "{case}");
                    let bound = forward_orbit_radius_bound_m(speed, &band_limits());
                    assert!(peak < bound, "{case}: beyond the (P9) circle {bound}");
                }
                let orbiting = run.modes[run.modes.len() / 2..]
                    .iter()
                    .all(|m| matches!(m, GuidanceMode::TurnLimited { .. }));
                if orbiting {
                    let (share, turns) = (run.share_turning(dir), run.turns_about_target(dir));
                    assert!(share > 0.9 && turns > 5.0, "{case}: {share} {turns}");
                }
            }
        }
    }
}
