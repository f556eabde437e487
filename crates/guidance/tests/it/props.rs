//! Property tests: fields are unit (or zero where documented) and finite, LVFG never
//! increases its Lyapunov function, commands and steps are always finite.

use glam::DVec2;
use proptest::prelude::*;
use standoff_guidance::{
    GuidanceInput, GuidanceLaw, L1, Lvfg, Npfg, OrbitDirection, TangentAim, TangentLyapunov,
    TangentLyapunovPlus, Tvfg, UavLimits, UavState, solve_heading,
};

fn direction() -> impl Strategy<Value = OrbitDirection> {
    prop_oneof![Just(OrbitDirection::Ccw), Just(OrbitDirection::Cw)]
}

fn point(span: f64) -> impl Strategy<Value = DVec2> {
    (-span..span, -span..span).prop_map(|(x, y)| DVec2::new(x, y))
}

/// Any f64, including NaN, infinities and extremes.
fn wild() -> impl Strategy<Value = f64> {
    prop_oneof![
        4 => -1e4..1e4f64,
        1 => Just(f64::NAN),
        1 => Just(f64::INFINITY),
        1 => Just(f64::NEG_INFINITY),
        1 => Just(0.0),
        1 => Just(1e300),
        1 => Just(-1e-300),
    ]
}

fn wild_vec() -> impl Strategy<Value = DVec2> {
    (wild(), wild()).prop_map(|(x, y)| DVec2::new(x, y))
}

fn laws(radius_m: f64, dir: OrbitDirection) -> [Box<dyn GuidanceLaw>; 8] {
    [
        Box::new(Lvfg::new(radius_m, dir)),
        Box::new(Tvfg::new(radius_m, dir)),
        Box::new(Tvfg::new(radius_m, dir).with_aim(TangentAim::ChordMidpoint)),
        Box::new(TangentLyapunov::new(radius_m, dir)),
        Box::new(TangentLyapunov::new(radius_m, dir).with_aim(TangentAim::ChordMidpoint)),
        Box::new(TangentLyapunovPlus::new(radius_m, dir)),
        Box::new(Npfg::new(radius_m, dir, 14.0)),
        Box::new(L1::new(radius_m, dir)),
    ]
}

proptest! {
    #[test]
    fn fields_are_unit_and_finite(p in point(1e5), r in 0.0..2e3f64, dir in direction()) {
        let lvfg = Lvfg::new(r, dir).field(p);
        prop_assert!((lvfg.length() - 1.0).abs() < 1e-12);
        let tplus = TangentLyapunov::new(r, dir).field(p);
        prop_assert!((tplus.length() - 1.0).abs() < 1e-12);
        let tvfg = Tvfg::new(r, dir).field(p);
        if p.length() > r {
            prop_assert!((tvfg.length() - 1.0).abs() < 1e-12);
        } else {
            prop_assert_eq!(tvfg, DVec2::ZERO);
        }
    }

    #[test]
    fn fields_never_nan(p in wild_vec(), r in wild(), dir in direction()) {
        for law in laws(r, dir) {
            let f = law.field(p);
            prop_assert!(f.is_finite());
            prop_assert!(f == DVec2::ZERO || (f.length() - 1.0).abs() < 1e-12);
        }
    }

    /// dGamma/dt = 4 (r^2 - R^2) p . f <= 0 along LVFG (eq. 3-4), Gamma = (r^2 - R^2)^2.
    #[test]
    fn lvfg_lyapunov_derivative_non_positive(p in point(1e4), r in 0.0..1e3f64, dir in direction()) {
        let f = Lvfg::new(r, dir).field(p);
        let s = p.length_squared() - r * r;
        let d_gamma = 4.0 * s * p.dot(f);
        prop_assert!(d_gamma <= 1e-9 * s.abs() * p.length());
    }

    /// The radial part of LVFG vanishes only on the circle: Gamma strictly decreases off it.
    #[test]
    fn lvfg_strictly_decreases_off_the_circle(p in point(1e3), r in 1.0..5e2f64, dir in direction()) {
        let rp = p.length();
        prop_assume!((rp - r).abs() > 1e-3 * r && rp > 1e-6);
        let f = Lvfg::new(r, dir).field(p);
        prop_assert!((rp * rp - r * r) * p.dot(f) < 0.0);
    }

    #[test]
    fn commands_always_finite(
        rel_pos in wild_vec(),
        target_vel in wild_vec(),
        wind_vel in wild_vec(),
        heading in wild(),
        speed in wild(),
        r in wild(),
        dt in wild(),
        smin in wild(),
        smax in wild(),
        wmax in wild(),
        dir in direction(),
    ) {
        let limits = UavLimits {
            speed_min_m_s: smin,
            speed_max_m_s: smax,
            turn_rate_max_rad_s: wmax,
            min_turn_radius_m: Some(speed),
        };
        let uav = UavState::new(rel_pos, heading, speed);
        let input = GuidanceInput { rel_pos, target_vel, wind_vel, uav, limits, dt_s: dt };
        for law in laws(r, dir) {
            let cmd = law.command(&input);
            prop_assert!(cmd.heading_rad.is_finite());
            prop_assert!(cmd.heading_rad > -std::f64::consts::PI && cmd.heading_rad <= std::f64::consts::PI);
            prop_assert!(cmd.speed_m_s.is_finite() && cmd.speed_m_s >= 0.0);
            let mut next = uav;
            next.step(&cmd, &limits, wind_vel, dt);
            if dt > 0.0 && dt.is_finite() {
                prop_assert!(next.heading_rad.is_finite() && next.speed_m_s.is_finite());
            }
        }
    }

    /// With finite inputs, the step keeps the state finite and the turn within the limit.
    #[test]
    fn step_respects_turn_limit(
        pos in point(1e4), heading in -10.0..10.0f64, cmd_heading in -10.0..10.0f64,
        speed in 0.0..50.0f64, wmax in 0.0..2.0f64, dt in 0.01..5.0f64, wind in point(30.0),
    ) {
        let limits = UavLimits { speed_min_m_s: 5.0, speed_max_m_s: 30.0, turn_rate_max_rad_s: wmax, min_turn_radius_m: None };
        let mut uav = UavState::new(pos, heading, speed);
        let cmd = standoff_guidance::GuidanceCommand::new(cmd_heading, speed);
        uav.step(&cmd, &limits, wind, dt);
        let turned = standoff_geometry::angle_diff(heading, uav.heading_rad).abs();
        prop_assert!(turned <= wmax * dt + 1e-9);
        prop_assert!(uav.speed_m_s >= 5.0 && uav.speed_m_s <= 30.0);
        let moved = uav.pos - pos - dt * wind;
        prop_assert!((moved.length() - dt * uav.speed_m_s).abs() < 1e-9 * (1.0 + pos.length()));
    }

    /// Drift slower than the UAV: the wind triangle always succeeds and the relative
    /// velocity points along the course (eq. 9-10).
    #[test]
    fn wind_triangle_feasible_when_drift_slower(course in point(1.0), drift in point(20.0), speed in 0.1..40.0f64) {
        prop_assume!(course.length() > 1e-3 && drift.length() < 0.999 * speed);
        let sol = solve_heading(course, drift, speed, 0.0);
        prop_assert!(sol.feasible);
        let rel = speed * DVec2::from_angle(sol.heading_rad) + drift;
        prop_assert!(rel.dot(course) > 0.0);
        prop_assert!(rel.perp_dot(course.normalize()).abs() < 1e-9 * (speed + drift.length()));
    }
}
