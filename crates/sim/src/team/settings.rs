//! The validated `[team]` table: spacing, coordination law, neighbours, separation, link.

use crate::keyed::Keyed;

/// How the team wants to be spaced along the standoff circle.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub enum Spacing {
    /// Evenly among the members still flying: a gap of `360 / m` deg for `m` members.
    Even,
    /// UAV `i` trails UAV 0 by `offsets_rad[i]` along the direction of flight (rad, the
    /// first is 0, increasing, below 2 pi); after a loss the remaining members keep their
    /// offsets.
    Offsets(Vec<f64>),
}

/// How the team keeps its spacing (key `team.coordination`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum Coordination {
    /// The phase law (eq. T1-T4): each UAV's angular rate about the target through its
    /// airspeed (wind triangle), the radius modulated where the airspeed saturates. Key
    /// `phase`.
    Phase,
    /// Paparazzi's distributed circular formation (eq. T5): constant airspeed, the circle's
    /// radius modulated by the phase errors to the neighbours. Key `dcf`.
    Dcf,
    /// No coordination: every UAV flies its own law, as without `[team]` (the link, the
    /// separation and the team metrics still run). Key `none`.
    None,
}

impl Keyed for Coordination {
    const WHAT: &'static str = "coordination";
    const ALL: &'static [Self] = &[Self::Phase, Self::Dcf, Self::None];

    fn key(self) -> &'static str {
        match self {
            Self::Phase => "phase",
            Self::Dcf => "dcf",
            Self::None => "none",
        }
    }
}

/// Whom each UAV listens to (key `team.neighbours`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum Neighbours {
    /// The two nearest members still flying on each side in the scenario's order (a
    /// ring): a UAV's coordination uses the nearest one ahead and behind; the second ones
    /// let the ring close over one lost member. Key `ring`.
    Ring,
    /// Every other member. Key `all`.
    All,
}

impl Keyed for Neighbours {
    const WHAT: &'static str = "neighbours";
    const ALL: &'static [Self] = &[Self::Ring, Self::All];

    fn key(self) -> &'static str {
        match self {
            Self::Ring => "ring",
            Self::All => "all",
        }
    }
}

/// Where the members search with `[predictor]` (key `team.destinations`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum Destinations {
    /// Chosen for the team (eq. J1-J2): in the scenario's order, each member searching
    /// scores its pursuits by the particle weight that the views of the members before it
    /// (as their last reports over the link told) leave uncovered. Key `joint`, the default
    /// with the horizon search.
    Joint,
    /// Each member chooses its own, as without `[team]`. Key `own`, the default with the
    /// one-cycle search or without `[predictor]`.
    Own,
}

impl Keyed for Destinations {
    const WHAT: &'static str = "destinations";
    const ALL: &'static [Self] = &[Self::Joint, Self::Own];

    fn key(self) -> &'static str {
        match self {
            Self::Joint => "joint",
            Self::Own => "own",
        }
    }
}

/// The team's communication link: every member broadcasts its state each message period;
/// each copy to a listener is lost with `loss_probability` (seeded) and arrives
/// `latency_s` later.
#[derive(Debug, Clone, Copy, PartialEq)]
#[non_exhaustive]
pub struct LinkSettings {
    /// Time between two messages of a member (s), > 0; messages go out at samples, so a
    /// period below `sim.dt_s` sends once per sample.
    pub message_period_s: f64,
    /// Delay from sending to arrival (s), >= 0.
    pub latency_s: f64,
    /// Probability that one copy of a message is lost, in [0, 1].
    pub loss_probability: f64,
    /// A neighbour silent for longer than this (s) is dropped as lost for good.
    pub timeout_s: f64,
}

/// `[team]`, validated: only with two or more UAVs.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub struct TeamSettings {
    /// The wanted spacing.
    pub spacing: Spacing,
    /// The coordination law.
    pub coordination: Coordination,
    /// Whom each UAV listens to.
    pub neighbours: Neighbours,
    /// With `[predictor]`: where the members search.
    pub destinations: Destinations,
    /// No two UAVs closer than this (m): the give-way rule keeps it (`docs/scenario-format.md`).
    pub min_separation_m: f64,
    /// Gain `k` of the phase law (1/s, eq. T2).
    pub phase_gain_1_s: f64,
    /// Gain `k` of DCF (m/rad, eq. T5; Paparazzi's default 10).
    pub dcf_gain_m_rad: f64,
    /// The link.
    pub link: LinkSettings,
}

impl TeamSettings {
    /// The default gain of the phase law (1/s).
    pub const DEFAULT_PHASE_GAIN_1_S: f64 = 0.2;
    /// Paparazzi's default DCF gain (m/rad).
    pub const DEFAULT_DCF_GAIN_M_RAD: f64 = 10.0;
}
