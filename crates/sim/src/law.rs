//! The guidance law a UAV flies, as a value: every law of the simulator at any radius.
//!
//! A team's coordination may ask a UAV to fly another circle than its standoff circle
//! (eq. T4-T5); the laws are small values, so the law for that radius is made at the sample,
//! without allocation.

use glam::DVec2;
use standoff_guidance::{
    GuidanceCommand, GuidanceInput, GuidanceLaw, L1, Lvfg, Npfg, TangentLyapunov,
    TangentLyapunovPlus, Tvfg,
};

use crate::scenario::{LawKind, UavConfig};

/// One of the simulator's laws.
#[derive(Debug, Clone)]
pub(crate) enum Law {
    Lvfg(Lvfg),
    Tvfg(Tvfg),
    TangentLyapunov(TangentLyapunov),
    TangentLyapunovPlus(TangentLyapunovPlus),
    Npfg(Npfg),
    L1(L1),
}

impl Law {
    /// `cfg`'s law about a circle of `radius_m` (its standoff radius unless a team asks
    /// for another).
    pub fn new(cfg: &UavConfig, radius_m: f64) -> Self {
        let dir = cfg.direction;
        match cfg.law {
            LawKind::Lvfg => Self::Lvfg(Lvfg::new(radius_m, dir)),
            LawKind::Tvfg => Self::Tvfg(Tvfg::new(radius_m, dir).with_aim(cfg.tangent_aim)),
            LawKind::TangentLyapunov => {
                Self::TangentLyapunov(TangentLyapunov::new(radius_m, dir).with_aim(cfg.tangent_aim))
            }
            LawKind::TangentLyapunovPlus => Self::TangentLyapunovPlus(
                TangentLyapunovPlus::new(radius_m, dir).with_infeasible_orbit(cfg.infeasible_orbit),
            ),
            LawKind::Npfg => Self::Npfg(Npfg::new(radius_m, dir, cfg.start.speed_m_s)),
            LawKind::L1 => Self::L1(L1::new(radius_m, dir)),
        }
    }

    /// The same law, tlvfg-plus told the UAV's cruise speed (its (P16) comparison with
    /// T+LVFG, `TangentLyapunovPlus::with_cruise_speed`); the other laws as they are.
    pub fn with_cruise_speed(self, speed_m_s: f64) -> Self {
        match self {
            Self::TangentLyapunovPlus(l) => {
                Self::TangentLyapunovPlus(l.with_cruise_speed(speed_m_s))
            }
            other => other,
        }
    }

    fn inner(&self) -> &dyn GuidanceLaw {
        match self {
            Self::Lvfg(l) => l,
            Self::Tvfg(l) => l,
            Self::TangentLyapunov(l) => l,
            Self::TangentLyapunovPlus(l) => l,
            Self::Npfg(l) => l,
            Self::L1(l) => l,
        }
    }
}

impl GuidanceLaw for Law {
    fn field(&self, rel_pos: DVec2) -> DVec2 {
        self.inner().field(rel_pos)
    }

    fn command(&self, input: &GuidanceInput) -> GuidanceCommand {
        self.inner().command(input)
    }

    fn radius_m(&self) -> f64 {
        self.inner().radius_m()
    }
}
