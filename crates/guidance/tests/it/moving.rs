//! Wind and target motion (eq. 9-10): the laws orbit a moving target in wind in the
//! target-relative frame, and report infeasible courses when the drift is too strong.

use glam::DVec2;
use standoff_guidance::{
    GuidanceCommand, GuidanceInput, GuidanceLaw, Lvfg, OrbitDirection, TangentAim, TangentLyapunov,
    UavState,
};

use crate::flight::{Flight, paper_limits, still};

/// The same law blind to wind and target motion (heads straight along the field).
struct Uncompensated<L>(L);

impl<L: GuidanceLaw> GuidanceLaw for Uncompensated<L> {
    fn field(&self, rel_pos: DVec2) -> DVec2 {
        self.0.field(rel_pos)
    }
    fn command(&self, input: &GuidanceInput) -> GuidanceCommand {
        let blind = GuidanceInput {
            wind_vel: DVec2::ZERO,
            target_vel: DVec2::ZERO,
            ..*input
        };
        self.0.command(&blind)
    }
    fn radius_m(&self) -> f64 {
        self.0.radius_m()
    }
}

fn flight(law: &dyn GuidanceLaw) -> Flight<'_> {
    Flight {
        law,
        limits: paper_limits(),
        wind_vel: DVec2::new(4.0, 2.0),
        target_vel: DVec2::new(3.0, -3.0),
        dt_s: 0.5,
    }
}

fn start() -> UavState {
    UavState::new(DVec2::new(-300.0, 200.0), 0.0, 14.0)
}

#[test]
fn compensated_laws_hold_the_orbit_of_a_moving_target_in_wind() {
    let laws: [Box<dyn GuidanceLaw>; 3] = [
        Box::new(Lvfg::new(60.0, OrbitDirection::Ccw)),
        Box::new(TangentLyapunov::new(60.0, OrbitDirection::Ccw)),
        Box::new(
            TangentLyapunov::new(60.0, OrbitDirection::Cw).with_aim(TangentAim::ChordMidpoint),
        ),
    ];
    for law in &laws {
        let f = flight(law.as_ref());
        // Drift |wind - target_vel| = sqrt(26) m/s, so one relative step is at most
        // (14 + 5.1) * 0.5 m; the sampled orbit must stay within a step of the circle.
        let max_step = (14.0 + 26f64.sqrt()) * f.dt_s;
        let ranges = f.ranges(start(), 1500.0);
        for r in &ranges[ranges.len() / 2..] {
            assert!((r - 60.0).abs() <= max_step, "range {r}");
        }
    }
}

#[test]
fn compensation_beats_flying_the_field_blind() {
    for dir in [OrbitDirection::Ccw, OrbitDirection::Cw] {
        let with = TangentLyapunov::new(60.0, dir);
        let blind = Uncompensated(with);
        let a = flight(&with).asb(start(), 1500.0);
        let b = flight(&blind).asb(start(), 1500.0);
        assert!(a < b / 3.0, "{dir:?}: compensated {a}, blind {b}");
    }
}

#[test]
fn drift_faster_than_the_uav_gives_infeasible_but_finite_commands() {
    let law = TangentLyapunov::new(60.0, OrbitDirection::Ccw);
    let windy = Flight {
        wind_vel: DVec2::new(18.0, 0.0),
        ..still(&law, 1.0)
    };
    let uav = UavState::new(DVec2::new(100.0, 0.0), 0.0, 14.0);
    let mut infeasible = 0;
    let end = windy.fly(uav, 500, |input, cmd| {
        assert!(input.uav.pos.is_finite() && cmd.speed_m_s == 14.0);
        infeasible += usize::from(!cmd.feasible);
    });
    assert!(end.pos.is_finite());
    // The UAV is blown downwind: most courses back toward the target are infeasible.
    assert!(infeasible > 250, "{infeasible}");
}
