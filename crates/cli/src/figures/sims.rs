//! Running generated scenarios for the sweeps: TOML text in, the summary JSON value out.

use std::path::Path;

use serde_json::Value;
use standoff_sim::{RunResult, Scenario};

use crate::commands::scenario_error;
use crate::error::CliError;

/// Parses and runs a generated scenario (`name` names it in error messages).
pub fn run_text(text: &str, name: &str) -> Result<(Scenario, RunResult), CliError> {
    let scenario = standoff_sim::parse_scenario(text, Path::new(name)).map_err(scenario_error)?;
    let result = standoff_sim::run(&scenario);
    Ok((scenario, result))
}

/// The summary of a run as a JSON value.
pub fn summary(result: &RunResult) -> Result<Value, CliError> {
    serde_json::from_str(&standoff_sim::summary_json(result))
        .map_err(|e| CliError::Failure(format!("internal error: summary is not JSON: {e}")))
}

/// The metrics object of UAV `i` (top-level `metrics` for one UAV, `uavs[i].metrics` for
/// several).
pub fn uav_metrics(summary: &Value, i: usize) -> Option<&Value> {
    match summary.get("uavs").and_then(Value::as_array) {
        Some(uavs) => uavs.get(i).and_then(|u| u.get("metrics")),
        None if i == 0 => summary.get("metrics"),
        None => None,
    }
}

/// Metric `key` of UAV `i` as a number (`None` when absent or null).
pub fn metric(summary: &Value, i: usize, key: &str) -> Option<f64> {
    uav_metrics(summary, i)?.get(key)?.as_f64()
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde_json::json;

    #[test]
    fn metrics_of_one_and_several_uavs() {
        let one = json!({"metrics": {"asb_m": 1.5}});
        assert_eq!(metric(&one, 0, "asb_m"), Some(1.5));
        assert_eq!(metric(&one, 1, "asb_m"), None);
        let two = json!({"uavs": [{"metrics": {"asb_m": 1.0}}, {"metrics": {"asb_m": null}}]});
        assert_eq!(metric(&two, 0, "asb_m"), Some(1.0));
        assert_eq!(metric(&two, 1, "asb_m"), None);
    }
}
