//! T+LVFG (section 2.3): TVFG outside the standoff circle, LVFG inside and on it.

use glam::DVec2;

use crate::field::lvfg::lvfg_field;
use crate::wind::follow_course;
use crate::{GuidanceCommand, GuidanceInput, GuidanceLaw, OrbitDirection, TangentAim, Tvfg};

/// Tangent-plus-Lyapunov vector field guidance: [`Tvfg`] (eq. 5-7) while the UAV is
/// outside the standoff circle, [`crate::Lvfg`] (eq. 3-4) inside it.
///
/// **On the circle** (`|rel_pos| = R_t` exactly) no tangent exists and LVFG is used. There
/// LVFG's field is the orbit tangent, which is also the limit of TVFG's field as the UAV
/// approaches the circle from outside, so the switch is continuous.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TangentLyapunov {
    tvfg: Tvfg,
}

impl TangentLyapunov {
    /// T+LVFG for standoff radius `radius_m` orbiting in `direction`, with the paper's
    /// [`TangentAim::TangentPoint`]. A NaN or negative radius counts as 0.
    pub fn new(radius_m: f64, direction: OrbitDirection) -> Self {
        Self {
            tvfg: Tvfg::new(radius_m, direction),
        }
    }

    /// The same law with another [`TangentAim`] for its TVFG part.
    pub fn with_aim(self, aim: TangentAim) -> Self {
        Self {
            tvfg: self.tvfg.with_aim(aim),
        }
    }

    /// Orbit direction.
    pub fn direction(&self) -> OrbitDirection {
        self.tvfg.direction()
    }

    /// Tangent aim of the TVFG part.
    pub fn aim(&self) -> TangentAim {
        self.tvfg.aim()
    }
}

impl GuidanceLaw for TangentLyapunov {
    /// TVFG's unit field outside the circle, LVFG's inside and on it; zero for non-finite
    /// `rel_pos`.
    ///
    /// ```
    /// use glam::DVec2;
    /// use standoff_guidance::{GuidanceLaw, OrbitDirection, TangentLyapunov};
    /// let law = TangentLyapunov::new(30.0, OrbitDirection::Ccw);
    /// assert_eq!(law.field(DVec2::ZERO), DVec2::X); // LVFG at the target
    /// assert!((law.field(DVec2::new(30.0, 0.0)) - DVec2::Y).length() < 1e-15);
    /// ```
    fn field(&self, rel_pos: DVec2) -> DVec2 {
        match self.tvfg.tangent_course(rel_pos) {
            Some((course, _)) => course,
            None => lvfg_field(rel_pos, self.tvfg.radius_m(), self.tvfg.direction()),
        }
    }

    /// TVFG's command outside, LVFG's (wind triangle along its field) inside and on the
    /// circle.
    fn command(&self, input: &GuidanceInput) -> GuidanceCommand {
        match self.tvfg.tangent_course(input.rel_pos) {
            Some((u, tangent_len)) => self.tvfg.command_along(input, u, tangent_len),
            None => follow_course(
                lvfg_field(input.rel_pos, self.tvfg.radius_m(), self.tvfg.direction()),
                input,
            ),
        }
    }

    fn radius_m(&self) -> f64 {
        self.tvfg.radius_m()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Lvfg;
    use approx::assert_abs_diff_eq;

    #[test]
    fn switches_between_tvfg_and_lvfg() {
        for dir in [OrbitDirection::Ccw, OrbitDirection::Cw] {
            let law = TangentLyapunov::new(40.0, dir);
            let lvfg = Lvfg::new(40.0, dir);
            let tvfg = Tvfg::new(40.0, dir);
            for p in [DVec2::new(10.0, -3.0), DVec2::new(0.0, -40.0)] {
                assert_eq!(law.field(p), lvfg.field(p));
            }
            let out = DVec2::new(80.0, 20.0);
            assert_eq!(law.field(out), tvfg.field(out));
            // Continuity across the circle.
            let just_out = DVec2::new(40.0 + 1e-9, 0.0);
            let on = DVec2::new(40.0, 0.0);
            assert_abs_diff_eq!(
                (law.field(just_out) - law.field(on)).length(),
                0.0,
                epsilon = 1e-4
            );
        }
    }
}
