//! Orbit sense and Prop. 2: every law circles in its orbit direction, and from outside
//! the tangent laws reach the orbit on a shorter path than LVFG (paper fig. 5-6).

use glam::DVec2;
use standoff_guidance::{
    GuidanceLaw, Lvfg, OrbitDirection, TangentAim, TangentLyapunov, Tvfg, UavState, asb_lvfg,
};

use crate::flight::still;

/// Flies from `start` against a stationary target at the origin; returns the positions
/// (the start and after each of the `steps` steps).
fn track(law: &dyn GuidanceLaw, start: UavState, dt_s: f64, steps: usize) -> Vec<DVec2> {
    let mut out = Vec::with_capacity(steps + 1);
    still(law, dt_s).fly(start, steps + 1, |input, _| out.push(input.uav.pos));
    out
}

#[test]
fn every_law_orbits_in_its_direction() {
    for dir in [OrbitDirection::Ccw, OrbitDirection::Cw] {
        let laws: [Box<dyn GuidanceLaw>; 4] = [
            Box::new(Lvfg::new(40.0, dir)),
            Box::new(Tvfg::new(40.0, dir)),
            Box::new(TangentLyapunov::new(40.0, dir)),
            Box::new(TangentLyapunov::new(40.0, dir).with_aim(TangentAim::ChordMidpoint)),
        ];
        for law in &laws {
            let start = UavState::new(DVec2::new(150.0, 90.0), 1.0, 14.0);
            let path = track(law.as_ref(), start, 1.0, 600);
            for w in path[300..].windows(2) {
                assert!(dir.sign() * w[0].perp_dot(w[1]) > 0.0, "{dir:?}");
            }
        }
    }
}

/// Path length until the UAV first comes within 1 m of LVFG's own orbit `R + asb_lvfg`
/// (the paper evaluates both laws against LVFG's orbit, section 2.2; LVFG only
/// approaches it asymptotically, hence the 1 m).
fn distance_to_orbit(law: &dyn GuidanceLaw, start: UavState) -> f64 {
    let objective = law.radius_m() + asb_lvfg(law.radius_m(), 14.0, 1.0) + 1.0;
    let path = track(law, start, 1.0, 200);
    let k = path
        .iter()
        .position(|p| p.length() <= objective)
        .expect("reaches the orbit");
    14.0 * k as f64
}

/// Paper fig. 5-6: R = 30 m, start (100, 100) m, V = 14 m/s, turn limit pi/6 rad/s,
/// dt = 1 s, initial heading rho off the line of sight to the target, rho in [0, pi].
#[test]
fn tangent_laws_reach_the_orbit_sooner_than_lvfg_prop2() {
    let start_pos = DVec2::new(100.0, 100.0);
    let los = (-start_pos).to_angle();
    for k in 0..=8 {
        let rho = std::f64::consts::PI * k as f64 / 8.0;
        let start = UavState::new(start_pos, los + rho, 14.0);
        for dir in [OrbitDirection::Ccw, OrbitDirection::Cw] {
            let lvfg = distance_to_orbit(&Lvfg::new(30.0, dir), start);
            let tvfg = distance_to_orbit(&Tvfg::new(30.0, dir), start);
            let tplus = distance_to_orbit(&TangentLyapunov::new(30.0, dir), start);
            assert!(
                tvfg < lvfg,
                "rho {rho} {dir:?}: TVFG {tvfg} m, LVFG {lvfg} m"
            );
            assert_eq!(tvfg, tplus, "T+LVFG is TVFG outside the circle");
        }
    }
}
