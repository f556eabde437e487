//! Guidance laws as vector fields: the [`GuidanceLaw`] trait, its input and output, and the
//! three laws LVFG (eq. 3-4), TVFG (eq. 5-7) and T+LVFG.

pub mod lvfg;
pub mod tplus;
pub mod tvfg;

use glam::DVec2;

use crate::{UavLimits, UavState};

/// Sense of the standoff orbit about the target.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum OrbitDirection {
    /// Clockwise (eq. 4).
    Cw,
    /// Counter-clockwise, "anti-clockwise" in the paper (eq. 3).
    #[default]
    Ccw,
}

impl OrbitDirection {
    /// `+1.0` for counter-clockwise, `-1.0` for clockwise: the sign of the cross product
    /// `rel_pos x rel_vel` when orbiting in this direction.
    pub fn sign(self) -> f64 {
        match self {
            Self::Ccw => 1.0,
            Self::Cw => -1.0,
        }
    }
}

/// Everything a guidance law may use at one sample, in the target-relative frame of
/// eq. 9-10.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GuidanceInput {
    /// UAV position minus target position (m).
    pub rel_pos: DVec2,
    /// Target ground velocity (m/s).
    pub target_vel: DVec2,
    /// Wind velocity (m/s), the `W` of eq. 9-10.
    pub wind_vel: DVec2,
    /// Current UAV state (world frame; its heading and speed are what matter here).
    pub uav: UavState,
    /// UAV limits.
    pub limits: UavLimits,
    /// Sample period (s).
    pub dt_s: f64,
}

/// A guidance law's output for one sample.
///
/// `#[non_exhaustive]`: a later version may report more (the fields stay readable and
/// writable); build one with [`GuidanceCommand::new`].
#[derive(Debug, Clone, Copy, PartialEq)]
#[non_exhaustive]
pub struct GuidanceCommand {
    /// Desired heading (rad, CCW from east, in (-pi, pi]); always finite. The UAV turns
    /// toward it by at most its turn-rate limit ([`UavState::step`]).
    pub heading_rad: f64,
    /// Desired airspeed (m/s); always finite and within the limits.
    pub speed_m_s: f64,
    /// False when no heading at this speed makes the relative velocity point along the
    /// field (wind plus target speed too strong, see [`crate::solve_heading`]); the heading is
    /// then a best effort.
    pub feasible: bool,
    /// What the law is doing: [`GuidanceMode::Nominal`] for the paper's three laws; the
    /// regime of [`crate::TangentLyapunovPlus`] otherwise.
    pub mode: GuidanceMode,
}

impl GuidanceCommand {
    /// A feasible [`GuidanceMode::Nominal`] command to fly `heading_rad` (rad, CCW from
    /// east) at `speed_m_s` (m/s), taken as given (no wrapping or clamping: that is
    /// [`UavState::step`]'s).
    ///
    /// ```
    /// use standoff_guidance::{GuidanceCommand, GuidanceMode};
    /// let cmd = GuidanceCommand::new(0.5, 14.0);
    /// assert!(cmd.feasible && cmd.mode == GuidanceMode::Nominal);
    /// ```
    pub fn new(heading_rad: f64, speed_m_s: f64) -> Self {
        Self {
            heading_rad,
            speed_m_s,
            feasible: true,
            mode: GuidanceMode::Nominal,
        }
    }
}

/// What a guidance law is doing at one sample (reported in [`GuidanceCommand::mode`]).
///
/// The paper's laws always report [`GuidanceMode::Nominal`]; [`crate::TangentLyapunovPlus`] reports
/// how it handles a standoff orbit that cannot be flown.
/// `#[non_exhaustive]`: a later version may add modes, so a `match` needs a `_` arm.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
#[non_exhaustive]
pub enum GuidanceMode {
    /// Flying the requested standoff orbit (or approaching it).
    #[default]
    Nominal,
    /// The requested radius cannot be flown (heading rate of the relative orbit above the
    /// turn limit); flying the smallest feasible orbit of radius `radius_m` instead.
    RadiusAdapted {
        /// Radius actually flown (m).
        radius_m: f64,
    },
    /// The requested circle needs more heading rate than the UAV has, but the drift is
    /// below `v_min`: flying the requested circle at the minimum airspeed anyway (the
    /// default of [`crate::TangentLyapunovPlus`]), the turn limit widening its downwind side.
    ///
    /// `min_circle_radius_m` is the smallest circle that could be flown exactly
    /// ([`crate::forward_orbit_radius_bound_m`] bounds it from below).
    TurnLimited {
        /// Radius of the smallest circle that could be flown exactly (m).
        min_circle_radius_m: f64,
    },
    /// No orbit of the requested radius can be flown and the drift is within the
    /// airspeed band: holding station upwind of the target on the standoff circle,
    /// airspeed matched to the drift.
    StationKeeping,
    /// Drift faster than the maximum airspeed (or no turn capability): heading into it
    /// at full speed, the range growing at the physical minimum `|drift| - speed_max`.
    MinimumDrift,
}

/// A guidance law: a field of desired relative-velocity directions around the target
/// and the heading command that follows it.
///
/// Implemented by [`crate::Lvfg`], [`crate::Tvfg`] and [`crate::TangentLyapunov`], and for `&L`
/// and (with the `std` feature) `Box<L>` (also `Box<dyn GuidanceLaw>`) so generic code
/// takes trait objects.
pub trait GuidanceLaw: Send + Sync {
    /// Desired direction of the relative velocity at `rel_pos` (UAV minus target): a unit
    /// vector, or zero where the law defines no direction. This is what the vector-field
    /// figures plot.
    fn field(&self, rel_pos: DVec2) -> DVec2;

    /// Heading and speed command for one sample. Always finite, whatever the input.
    fn command(&self, input: &GuidanceInput) -> GuidanceCommand;

    /// Standoff radius `R_t` (m).
    fn radius_m(&self) -> f64;
}

impl<L: GuidanceLaw + ?Sized> GuidanceLaw for &L {
    fn field(&self, rel_pos: DVec2) -> DVec2 {
        (**self).field(rel_pos)
    }
    fn command(&self, input: &GuidanceInput) -> GuidanceCommand {
        (**self).command(input)
    }
    fn radius_m(&self) -> f64 {
        (**self).radius_m()
    }
}

#[cfg(feature = "std")]
impl<L: GuidanceLaw + ?Sized> GuidanceLaw for Box<L> {
    fn field(&self, rel_pos: DVec2) -> DVec2 {
        (**self).field(rel_pos)
    }
    fn command(&self, input: &GuidanceInput) -> GuidanceCommand {
        (**self).command(input)
    }
    fn radius_m(&self) -> f64 {
        (**self).radius_m()
    }
}
