//! The baselines `npfg` and `l1` against properties of their papers: NPFG's bearing
//! feasibility, minimum ground speed and run-away prevention in wind above airspeed
//! (Stastny and Siegwart 2019), L1's capture of a circle from outside and inside and its
//! steady-state radius (Park, Deyst and How 2004; ArduPilot's loiter); both keep the
//! speed band and turn limit and never give NaN.

use glam::DVec2;
use proptest::prelude::*;
use standoff_guidance::{
    GuidanceInput, GuidanceLaw, L1, L1Params, Npfg, OrbitDirection, UavLimits, UavState,
};

fn band(v_min: f64, v_max: f64, turn_deg_s: f64) -> UavLimits {
    UavLimits {
        speed_min_m_s: v_min,
        speed_max_m_s: v_max,
        turn_rate_max_rad_s: turn_deg_s.to_radians(),
        min_turn_radius_m: None,
    }
}

/// Flies `law` about a target at rest at the origin for `duration_s` and returns the
/// ranges of every sample and the UAV's last state.
fn fly(
    law: &dyn GuidanceLaw,
    start: UavState,
    limits: UavLimits,
    wind: DVec2,
    dt_s: f64,
    duration_s: f64,
) -> (Vec<f64>, UavState) {
    let mut uav = start;
    let steps = (duration_s / dt_s).round() as usize;
    let mut ranges = Vec::with_capacity(steps);
    for _ in 0..steps {
        let input = GuidanceInput {
            rel_pos: uav.pos,
            target_vel: DVec2::ZERO,
            wind_vel: wind,
            uav,
            limits,
            dt_s,
        };
        let cmd = law.command(&input);
        let before = uav.heading_rad;
        uav.step(&cmd, &limits, wind, dt_s);
        let turned = standoff_geometry::angle_diff(before, uav.heading_rad).abs();
        assert!(turned <= limits.turn_rate_limit_rad_s(uav.speed_m_s) * dt_s + 1e-9);
        assert!(uav.speed_m_s >= limits.speed_min_m_s && uav.speed_m_s <= limits.speed_max_m_s);
        assert!(uav.pos.is_finite());
        ranges.push(uav.pos.length());
    }
    (ranges, uav)
}

/// [`fly`] in calm air at dt 0.02 s from 300 m east, heading 2 rad, 14 m/s: the ranges.
fn fly_from_300_m(law: &dyn GuidanceLaw, limits: UavLimits, duration_s: f64) -> Vec<f64> {
    let start = UavState::new(DVec2::new(300.0, 0.0), 2.0, 14.0);
    fly(law, start, limits, DVec2::ZERO, 0.02, duration_s).0
}

fn tail(ranges: &[f64], share: f64) -> &[f64] {
    &ranges[((1.0 - share) * ranges.len() as f64) as usize..]
}

/// Wind above the maximum airspeed (IROS 2019 section IV, "run-away prevention"): NPFG
/// heads into the wind at full airspeed, so the UAV drifts downwind no faster than the
/// physical minimum `|w| - v_max` (within 5 %), from any start.
#[test]
fn npfg_drifts_at_the_physical_minimum_in_excess_wind() {
    let limits = band(10.0, 20.0, 30.0);
    for (wind_speed, dir_deg, start_heading) in
        [(22.0, 0.0, 0.0), (25.0, 100.0, 2.0), (30.0, -135.0, -1.0)]
    {
        let wind = wind_speed * DVec2::from_angle(f64::to_radians(dir_deg));
        for dir in [OrbitDirection::Ccw, OrbitDirection::Cw] {
            let law = Npfg::new(50.0, dir, 14.0);
            let start = UavState::new(DVec2::new(40.0, -30.0), start_heading, 14.0);
            let dt = 0.1;
            let (ranges, end) = fly(&law, start, limits, wind, dt, 300.0);
            let last = tail(&ranges, 0.5);
            let rate = (last[last.len() - 1] - last[0]) / ((last.len() - 1) as f64 * dt);
            let minimum = wind_speed - limits.speed_max_m_s;
            assert!(
                rate <= 1.05 * minimum,
                "wind {wind_speed}: drift {rate} m/s, minimum {minimum}"
            );
            assert!(
                (end.speed_m_s - 20.0).abs() < 1e-9,
                "full airspeed, got {}",
                end.speed_m_s
            );
        }
    }
}

/// Minimum forward ground speed (`FW_GND_SPD_MIN`, IROS 2019 section IV): wherever the
/// band allows it, the air velocity reference makes the ground velocity point along the
/// bearing at least 5 m/s fast.
#[test]
fn npfg_keeps_the_minimum_ground_speed_along_the_bearing() {
    let limits = band(10.0, 20.0, 30.0);
    let law = Npfg::new(60.0, OrbitDirection::Ccw, 14.0);
    let mut seen = 0;
    for i in 0..72 {
        let phase = f64::to_radians(5.0 * i as f64);
        for wind_speed in [0.0, 6.0, 12.0, 14.0] {
            let wind = DVec2::new(wind_speed, 0.0);
            let pos = 70.0 * DVec2::from_angle(phase);
            let uav = UavState::new(pos, phase + 1.6, 14.0);
            let input = GuidanceInput {
                rel_pos: pos,
                target_vel: DVec2::ZERO,
                wind_vel: wind,
                uav,
                limits,
                dt_s: 0.1,
            };
            let out = law.evaluate(&input);
            let ground = out.air_vel_ref + wind;
            let along = ground.dot(out.bearing);
            assert!(
                ground.perp_dot(out.bearing).abs() < 1e-9 * (1.0 + along.abs()),
                "ground velocity off the bearing"
            );
            if out.air_vel_ref.length() < 20.0 - 1e-9 {
                assert!(
                    along >= 5.0 - 1e-9,
                    "wind {wind_speed}, phase {i}: {along} m/s along the bearing"
                );
                seen += 1;
            }
            assert!(out.air_vel_ref.length() <= 20.0 + 1e-9);
        }
    }
    assert!(seen > 200);
}

/// Track keeping (IROS 2019, wind below airspeed): on a circle whose turn rate the UAV
/// has, NPFG converges to the circle and stays within 3 % of the radius.
#[test]
fn npfg_keeps_the_track_in_wind_below_airspeed() {
    let limits = band(10.0, 20.0, 30.0);
    for (wind, r) in [
        (DVec2::ZERO, 60.0),
        (DVec2::new(0.0, 6.0), 100.0),
        (DVec2::new(-8.0, 5.0), 150.0),
    ] {
        for dir in [OrbitDirection::Ccw, OrbitDirection::Cw] {
            let law = Npfg::new(r, dir, 14.0);
            let start = UavState::new(DVec2::new(400.0, 250.0), 0.5, 14.0);
            let (ranges, _) = fly(&law, start, limits, wind, 0.05, 600.0);
            let worst = tail(&ranges, 0.4)
                .iter()
                .map(|x| (x - r).abs())
                .fold(0.0, f64::max);
            assert!(
                worst <= 0.03 * r,
                "R {r}, wind {wind}: |r - R| up to {worst} m"
            );
        }
    }
}

/// L1 captures the circle from outside and from inside (Park et al. section 2.3, the
/// loiter of ArduPilot): the UAV ends on the circle whatever its start heading.
#[test]
fn l1_captures_the_circle_from_outside_and_inside() {
    let limits = UavLimits::constant_speed(14.0, 30f64.to_radians());
    let r = 80.0;
    for start_pos in [
        DVec2::new(600.0, 0.0),
        DVec2::new(-300.0, 450.0),
        DVec2::new(10.0, 5.0),
    ] {
        for heading in [0.0, 1.5, 3.0, -2.0] {
            for dir in [OrbitDirection::Ccw, OrbitDirection::Cw] {
                let law = L1::new(r, dir);
                let (ranges, end) = fly(
                    &law,
                    UavState::new(start_pos, heading, 14.0),
                    limits,
                    DVec2::ZERO,
                    0.05,
                    500.0,
                );
                let worst = tail(&ranges, 0.3)
                    .iter()
                    .map(|x| (x - r).abs())
                    .fold(0.0, f64::max);
                assert!(
                    worst < 0.02 * r,
                    "from {start_pos} heading {heading}: |r - R| up to {worst}"
                );
                // Orbiting in the requested direction.
                let along = end.pos.perp_dot(end.air_vel());
                assert!(along * dir.sign() > 0.0);
            }
        }
    }
}

/// Steady-state radius: ArduPilot's circle law (PD on the radial error plus the
/// centripetal term `v^2 / (R + x)`) has its equilibrium on the circle, `x = 0`, for any
/// period (Park et al.'s linearisation: a damped second-order loop of period
/// `NAVL1_PERIOD`); with a turn limit below `V / R` the UAV flies its smallest circle
/// `V / w_lim` instead.
#[test]
fn l1_steady_state_radius() {
    for period in [10.0, 17.0, 25.0] {
        let params = {
            let mut p = L1Params::default();
            p.period_s = period;
            p
        };
        let limits = UavLimits::constant_speed(14.0, 30f64.to_radians());
        let law = L1::new(100.0, OrbitDirection::Ccw).with_params(params);
        let ranges = fly_from_300_m(&law, limits, 20.0 * period);
        let mean = tail(&ranges, 0.2).iter().sum::<f64>() / tail(&ranges, 0.2).len() as f64;
        assert!(
            (mean - 100.0).abs() < 0.01 * 100.0,
            "period {period}: mean radius {mean}"
        );
    }
    let limits = UavLimits::constant_speed(14.0, 10f64.to_radians());
    let min_r = 14.0 / 10f64.to_radians();
    let law = L1::new(40.0, OrbitDirection::Cw);
    let ranges = fly_from_300_m(&law, limits, 600.0);
    let tail = tail(&ranges, 0.2);
    let max = tail.iter().fold(0.0f64, |a, &b| a.max(b));
    assert!(
        max > 40.0 + 0.5 * (min_r - 40.0),
        "turn-limited: radius up to {max}, V / w = {min_r}"
    );
}

proptest! {
    #![proptest_config(crate::seeded::config(64))]

    /// Any start, wind (up to twice the airspeed), radius and turn limit: finite, in the
    /// band and within the turn limit at every sample.
    #[test]
    fn baselines_fly_within_the_limits(
        x in -500.0..500.0f64, y in -500.0..500.0f64, heading in -3.2..3.2f64,
        wind_speed in 0.0..40.0f64, wind_dir in -3.2..3.2f64, r in 5.0..200.0f64,
        turn_deg in 5.0..90.0f64, dt in 0.02..2.0f64, ccw in any::<bool>(),
    ) {
        let dir = if ccw { OrbitDirection::Ccw } else { OrbitDirection::Cw };
        let limits = band(10.0, 20.0, turn_deg);
        let wind = wind_speed * DVec2::from_angle(wind_dir);
        let start = UavState::new(DVec2::new(x, y), heading, 14.0);
        let npfg = Npfg::new(r, dir, 14.0);
        let l1 = L1::new(r, dir);
        for law in [&npfg as &dyn GuidanceLaw, &l1] {
            let (ranges, _) = fly(law, start, limits, wind, dt, 60.0);
            prop_assert!(ranges.iter().all(|r| r.is_finite()));
        }
    }
}
