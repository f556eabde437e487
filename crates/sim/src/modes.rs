//! Guidance modes in outputs: each mode's key (`trajectory.csv`'s `uav{i}_mode`, Python's
//! `MODES`) and the tally of a run's modes with its summary sentence.

use standoff_guidance::GuidanceMode;

/// The keys of the guidance modes, in the order of their codes (Python's `MODES`).
pub const MODE_KEYS: [&str; 5] = [
    "nominal",
    "radius-adapted",
    "turn-limited",
    "station-keeping",
    "minimum-drift",
];

/// The key of `mode` in outputs: one of [`MODE_KEYS`], or `other` for a mode that
/// `standoff-guidance` added after this list (`GuidanceMode` is `#[non_exhaustive]`).
///
/// ```
/// use standoff_guidance::GuidanceMode;
/// assert_eq!(standoff_sim::mode_key(GuidanceMode::StationKeeping), "station-keeping");
/// ```
pub fn mode_key(mode: GuidanceMode) -> &'static str {
    match mode {
        GuidanceMode::Nominal => MODE_KEYS[0],
        GuidanceMode::RadiusAdapted { .. } => MODE_KEYS[1],
        GuidanceMode::TurnLimited { .. } => MODE_KEYS[2],
        GuidanceMode::StationKeeping => MODE_KEYS[3],
        GuidanceMode::MinimumDrift => MODE_KEYS[4],
        _ => "other",
    }
}

/// Per-mode sample counts of one UAV's run, with the largest adapted (or smallest exactly
/// flyable) radius seen.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub(crate) struct ModeTally {
    /// Samples in [`GuidanceMode::Nominal`].
    pub(crate) nominal: u64,
    /// Samples in [`GuidanceMode::RadiusAdapted`].
    radius_adapted: u64,
    /// Samples in [`GuidanceMode::TurnLimited`].
    turn_limited: u64,
    /// Samples in [`GuidanceMode::StationKeeping`].
    station_keeping: u64,
    /// Samples in [`GuidanceMode::MinimumDrift`].
    minimum_drift: u64,
    /// Samples in a mode without a key here (see [`mode_key`]).
    other: u64,
    /// Largest adapted radius seen (m); 0 if none.
    max_adapted_radius_m: f64,
    /// Largest smallest-exactly-flyable circle radius seen in turn-limited samples (m);
    /// 0 if none.
    max_min_circle_radius_m: f64,
}

impl ModeTally {
    /// Counts one sample's mode.
    pub(crate) fn record(&mut self, mode: GuidanceMode) {
        match mode {
            GuidanceMode::Nominal => self.nominal += 1,
            GuidanceMode::RadiusAdapted { radius_m } => {
                self.radius_adapted += 1;
                if radius_m.is_finite() {
                    self.max_adapted_radius_m = self.max_adapted_radius_m.max(radius_m);
                }
            }
            GuidanceMode::TurnLimited {
                min_circle_radius_m,
            } => {
                self.turn_limited += 1;
                if min_circle_radius_m.is_finite() {
                    self.max_min_circle_radius_m =
                        self.max_min_circle_radius_m.max(min_circle_radius_m);
                }
            }
            GuidanceMode::StationKeeping => self.station_keeping += 1,
            GuidanceMode::MinimumDrift => self.minimum_drift += 1,
            _ => self.other += 1,
        }
    }

    /// Samples recorded.
    pub(crate) fn total(&self) -> u64 {
        self.nominal
            + self.radius_adapted
            + self.turn_limited
            + self.station_keeping
            + self.minimum_drift
            + self.other
    }

    /// One sentence for a summary's warnings, naming UAV `name` and the requested radius:
    /// that the orbit was infeasible and what the law did instead, with the share of
    /// samples in each fallback. `None` when every sample was nominal (or none recorded).
    pub(crate) fn sentence(&self, name: &str, radius_m: f64) -> Option<String> {
        let total = self.total();
        if total == self.nominal {
            return None;
        }
        let pct = |n: u64| 100.0 * n as f64 / total as f64;
        let mut did = Vec::new();
        if self.radius_adapted > 0 {
            did.push(format!(
                "flew the smallest feasible orbit, radius up to {:.2} m ({:.0}% of samples)",
                self.max_adapted_radius_m,
                pct(self.radius_adapted)
            ));
        }
        if self.turn_limited > 0 {
            did.push(format!(
                "flew a turn-limited pattern about it, wider on the downwind side (the smallest circle flyable exactly: {:.2} m) ({:.0}% of samples)",
                self.max_min_circle_radius_m,
                pct(self.turn_limited)
            ));
        }
        if self.station_keeping > 0 {
            did.push(format!(
                "held station upwind of the target on the circle, airspeed matched to the drift ({:.0}% of samples)",
                pct(self.station_keeping)
            ));
        }
        if self.minimum_drift > 0 {
            did.push(format!(
                "headed into the drift at maximum speed, drifting away at the minimum rate ({:.0}% of samples)",
                pct(self.minimum_drift)
            ));
        }
        if self.other > 0 {
            did.push(format!(
                "flew another fallback ({:.0}% of samples)",
                pct(self.other)
            ));
        }
        Some(format!(
            "{name}: the {radius_m} m orbit was infeasible (heading rate above the turn limit, or drift above the airspeed band); tlvfg-plus {}",
            did.join("; ")
        ))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sentence_names_every_fallback_used() {
        let mut t = ModeTally::default();
        for _ in 0..3 {
            t.record(GuidanceMode::RadiusAdapted { radius_m: 42.97 });
        }
        t.record(GuidanceMode::MinimumDrift);
        t.record(GuidanceMode::RadiusAdapted { radius_m: f64::NAN });
        t.record(GuidanceMode::TurnLimited {
            min_circle_radius_m: 39.95,
        });
        assert_eq!(t.total(), 6);
        let s = t.sentence("plus", 30.0).unwrap();
        assert!(s.starts_with("plus: the 30 m orbit was infeasible"), "{s}");
        assert!(s.contains("42.97 m (67% of samples)"), "{s}");
        assert!(s.contains("exactly: 39.95 m) (17% of samples)"), "{s}");
        assert!(s.contains("minimum rate (17% of samples)"), "{s}");
        assert!(!s.contains("another fallback"), "{s}");
        let mut nominal = ModeTally::default();
        assert_eq!(nominal.sentence("x", 30.0), None); // nothing recorded
        nominal.record(GuidanceMode::Nominal);
        assert_eq!(nominal.sentence("x", 30.0), None);
        let mut hold = ModeTally::default();
        hold.record(GuidanceMode::Nominal);
        hold.record(GuidanceMode::StationKeeping);
        let s = hold.sentence("uav0", 30.0).unwrap();
        assert!(s.contains("matched to the drift (50% of samples)"), "{s}");
    }

    #[test]
    fn every_mode_key_is_listed_once() {
        let modes = [
            GuidanceMode::Nominal,
            GuidanceMode::RadiusAdapted { radius_m: 1.0 },
            GuidanceMode::TurnLimited {
                min_circle_radius_m: 1.0,
            },
            GuidanceMode::StationKeeping,
            GuidanceMode::MinimumDrift,
        ];
        let keys: Vec<&str> = modes.iter().map(|m| mode_key(*m)).collect();
        assert_eq!(keys, MODE_KEYS);
    }
}
