//! Scenario keys whose value is one of a fixed set of words (`law = "tlvfg"`): one trait,
//! one decoder, and every accepted-values message generated from the list of values.
//!
//! Nine keys are decoded this way: `uavs[].law` ([`LawKind`](crate::LawKind)),
//! `uavs[].direction` ([`OrbitDirection`]), `uavs[].infeasible_orbit`
//! ([`InfeasibleOrbit`]), `uavs[].tangent_aim` ([`TangentAim`]), `target.model`, `predictor.motion`, `predictor.reachable_model`
//! ([`ReachableModel`]), `obstacles[].shape` and `avoidance.planner`.

use standoff_guidance::{InfeasibleOrbit, OrbitDirection, TangentAim};
use standoff_predict::ReachableModel;

/// A value that a scenario file names by one of a fixed set of keys.
///
/// ```
/// use standoff_sim::{Keyed, LawKind};
/// assert_eq!(LawKind::from_key("tlvfg-plus"), Some(LawKind::TangentLyapunovPlus));
/// assert_eq!(LawKind::ALL.len(), 6);
/// assert_eq!(
///     standoff_sim::keyed::unknown::<LawKind>("pid"),
///     r#"unknown law "pid", expected one of "lvfg", "tvfg", "tlvfg", "tlvfg-plus", "npfg", "l1""#
/// );
/// ```
pub trait Keyed: Copy + 'static {
    /// What a value is called in messages (`law`, `obstacle shape`).
    const WHAT: &'static str;

    /// Every value, in the order the messages and the docs list them.
    const ALL: &'static [Self];

    /// The value's key in scenario files.
    fn key(self) -> &'static str;

    /// The value whose key is `key` (exact, case-sensitive), `None` for an unknown key.
    fn from_key(key: &str) -> Option<Self> {
        Self::ALL.iter().copied().find(|v| v.key() == key)
    }
}

/// The accepted keys of `K`, quoted, for a message: `"a" or "b"`, `"a", "b" or "c"`, and
/// from four values on `one of "a", "b", "c", "d"`.
pub fn accepted<K: Keyed>() -> String {
    let keys: Vec<String> = K::ALL.iter().map(|v| format!("{:?}", v.key())).collect();
    match keys.as_slice() {
        [] => String::new(),
        [one] => one.clone(),
        [init @ .., last] if keys.len() <= 3 => format!("{} or {last}", init.join(", ")),
        all => format!("one of {}", all.join(", ")),
    }
}

/// The message for an unknown `key` of `K`: `unknown law "pid", expected one of "lvfg", ...`.
pub fn unknown<K: Keyed>(key: &str) -> String {
    format!("unknown {} {key:?}, expected {}", K::WHAT, accepted::<K>())
}

impl Keyed for OrbitDirection {
    const WHAT: &'static str = "direction";
    const ALL: &'static [Self] = &[Self::Ccw, Self::Cw];

    fn key(self) -> &'static str {
        match self {
            Self::Ccw => "ccw",
            Self::Cw => "cw",
        }
    }
}

impl Keyed for TangentAim {
    const WHAT: &'static str = "tangent aim";
    /// The default (the paper's) first.
    const ALL: &'static [Self] = &[Self::TangentPoint, Self::ChordMidpoint];

    fn key(self) -> &'static str {
        match self {
            Self::TangentPoint => "tangent-point",
            Self::ChordMidpoint => "chord-midpoint",
            // An aim `standoff-guidance` added after `ALL` (the enum is `#[non_exhaustive]`):
            // never decoded from a file, so never written either.
            _ => "unknown",
        }
    }
}

impl Keyed for InfeasibleOrbit {
    const WHAT: &'static str = "choice";
    /// The default first.
    const ALL: &'static [Self] = &[Self::RecedingHorizon, Self::TurnLimited, Self::AdaptRadius];

    fn key(self) -> &'static str {
        match self {
            Self::RecedingHorizon => "receding-horizon",
            Self::TurnLimited => "turn-limited",
            Self::AdaptRadius => "adapt-radius",
            // A choice `standoff-guidance` added after `ALL` (the enum is
            // `#[non_exhaustive]`): never decoded from a file, so never written either.
            _ => "unknown",
        }
    }
}

impl Keyed for crate::scenario::Search {
    const WHAT: &'static str = "search";
    /// The default first.
    const ALL: &'static [Self] = &[Self::Horizon, Self::OneCycle];

    fn key(self) -> &'static str {
        match self {
            Self::Horizon => "horizon",
            Self::OneCycle => "one-cycle",
        }
    }
}

impl Keyed for ReachableModel {
    const WHAT: &'static str = "reachable model";
    /// The default first.
    const ALL: &'static [Self] = &[Self::HeadingThenMove, Self::ConstantTurnRate];

    fn key(self) -> &'static str {
        match self {
            Self::HeadingThenMove => "heading-then-move",
            Self::ConstantTurnRate => "constant-turn-rate",
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn messages_list_every_key() {
        assert_eq!(
            unknown::<OrbitDirection>("up"),
            r#"unknown direction "up", expected "ccw" or "cw""#
        );
        assert_eq!(
            accepted::<InfeasibleOrbit>(),
            r#""receding-horizon", "turn-limited" or "adapt-radius""#
        );
        for v in InfeasibleOrbit::ALL {
            assert_eq!(InfeasibleOrbit::from_key(v.key()), Some(*v));
        }
        assert_eq!(ReachableModel::from_key("Heading-then-move"), None);
    }
}
