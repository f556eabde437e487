//! The run summary and its JSON form (`summary.json`, `standoff run --json`).

use serde::Serialize;

use crate::RunResult;
use crate::metrics::Metrics;
use crate::scenario::Flag;

/// One UAV's part of the summary.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[non_exhaustive]
pub struct UavSummary {
    /// UAV name.
    pub name: String,
    /// Guidance law key (`lvfg`, `tvfg`, `tlvfg`, `tlvfg-plus`, `npfg`, `l1`).
    pub law: String,
    /// Standoff radius R (m).
    pub standoff_radius_m: f64,
    /// Doubtful conditions for this UAV (see [`Flag`]).
    pub flags: Vec<Flag>,
    /// The metrics (null where one does not apply).
    pub metrics: Metrics,
}

/// What a run reports, in the field names of the JSON summary contract (`docs/scenario-format.md`).
///
/// JSON shape: `name`, `steps`, `duration_s`, `dt_s`, `seed`, `target_model`, `flags` (all
/// UAVs' flags, sorted, no repeats), `warnings`, then `metrics` (only when the scenario has
/// exactly one UAV: the same object as `uavs[0].metrics`), `uavs` (always: one
/// [`UavSummary`] per UAV, scenario order) and `team` (only with `[team]`).
#[derive(Debug, Clone, PartialEq, Serialize)]
#[non_exhaustive]
pub struct Summary {
    /// Scenario name.
    pub name: String,
    /// Number of steps run (samples recorded: `steps + 1`).
    pub steps: u64,
    /// Simulated time `steps * dt_s` (s).
    pub duration_s: f64,
    /// Sample period (s).
    pub dt_s: f64,
    /// Seed of the run.
    pub seed: u64,
    /// Target model key.
    pub target_model: String,
    /// Flags of all UAVs.
    pub flags: Vec<Flag>,
    /// Validation warnings, as [`crate::Scenario::warnings`].
    pub warnings: Vec<String>,
    /// The single UAV's metrics (absent with several UAVs).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub metrics: Option<Metrics>,
    /// Every UAV.
    pub uavs: Vec<UavSummary>,
    /// With `[team]`: the team's metrics.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub team: Option<crate::team::metrics::TeamSummary>,
}

/// The summary as pretty-printed JSON with a final newline.
///
/// Deterministic (fixed field order, shortest round-trip number format); never contains
/// NaN or infinity (metrics that do not apply or are not finite are `null`).
pub fn summary_json(result: &RunResult) -> String {
    // Serialising plain structs of strings, integers, finite floats and options cannot fail.
    let mut s = serde_json::to_string_pretty(&result.summary)
        .unwrap_or_else(|e| format!("{{\"error\": {:?}}}", e.to_string()));
    s.push('\n');
    s
}
