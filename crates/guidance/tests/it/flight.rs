//! The sampled loop of standoff-sim (guidance, turn-limited heading, straight move) for
//! every flight of these tests.

use glam::DVec2;
use standoff_guidance::{GuidanceCommand, GuidanceInput, GuidanceLaw, UavLimits, UavState};

/// Paper UAV: 14 m/s, 30 deg/s.
pub fn paper_limits() -> UavLimits {
    UavLimits::constant_speed(14.0, 30f64.to_radians())
}

/// A flight against a target moving at constant `target_vel` from the origin, in `wind_vel`.
pub struct Flight<'a> {
    pub law: &'a dyn GuidanceLaw,
    pub limits: UavLimits,
    pub wind_vel: DVec2,
    pub target_vel: DVec2,
    pub dt_s: f64,
}

impl Flight<'_> {
    /// Flies `samples` samples from `uav` (the target at the origin at the first): at each,
    /// the law's command for the target-relative input, which `each` sees, then the UAV's
    /// turn-limited step and the target's move. Returns the state after the last step.
    /// Panics on a non-finite command.
    pub fn fly(
        &self,
        mut uav: UavState,
        samples: usize,
        mut each: impl FnMut(&GuidanceInput, &GuidanceCommand),
    ) -> UavState {
        let mut target_pos = DVec2::ZERO;
        for _ in 0..samples {
            let input = GuidanceInput {
                rel_pos: uav.pos - target_pos,
                target_vel: self.target_vel,
                wind_vel: self.wind_vel,
                uav,
                limits: self.limits,
                dt_s: self.dt_s,
            };
            let cmd = self.law.command(&input);
            assert!(cmd.heading_rad.is_finite() && cmd.speed_m_s.is_finite());
            each(&input, &cmd);
            uav.step(&cmd, &self.limits, self.wind_vel, self.dt_s);
            target_pos += self.dt_s * self.target_vel;
        }
        uav
    }

    /// Flies `duration_s` from `uav`; returns the target-relative distances after each step.
    pub fn ranges(&self, uav: UavState, duration_s: f64) -> Vec<f64> {
        let steps = (duration_s / self.dt_s).round() as usize;
        let mut out = Vec::with_capacity(steps + 1);
        // The range after step k is the range of sample k + 1.
        self.fly(uav, steps + 1, |input, _| out.push(input.rel_pos.length()));
        out.remove(0);
        out
    }

    /// Average steady-state bias: mean |r - R| over the second half of the run.
    pub fn asb(&self, uav: UavState, duration_s: f64) -> f64 {
        let r = self.ranges(uav, duration_s);
        let half = &r[r.len() / 2..];
        half.iter()
            .map(|x| (x - self.law.radius_m()).abs())
            .sum::<f64>()
            / half.len() as f64
    }
}

/// A stationary-target, no-wind flight at the paper's limits.
pub fn still(law: &dyn GuidanceLaw, dt_s: f64) -> Flight<'_> {
    Flight {
        law,
        limits: paper_limits(),
        wind_vel: DVec2::ZERO,
        target_vel: DVec2::ZERO,
        dt_s,
    }
}
