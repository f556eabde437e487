//! The flag and metric columns of `runs.csv`: their names (prefixed with the UAV name when
//! there are several UAVs) and one run's cells.

use crate::metrics::{Metrics, MetricsAcc};
use crate::scenario::{Flag, Scenario};
use crate::summary::Summary;

/// Every flag, in their order (the order of the summary's sorted `flags`).
const FLAGS: [Flag; 4] = [
    Flag::StandoffRadiusBelowTurnRadius,
    Flag::WindAtOrAboveAirspeed,
    Flag::OrbitInfeasible,
    Flag::ObstacleUnavoidable,
];

/// Does not compile when a flag is added without adding it to [`FLAGS`].
const _: fn(Flag) = |f| match f {
    Flag::StandoffRadiusBelowTurnRadius
    | Flag::WindAtOrAboveAirspeed
    | Flag::OrbitInfeasible
    | Flag::ObstacleUnavoidable => {}
};

/// The flag and metric column names of a scenario's runs.
#[derive(Debug, Clone, PartialEq, Eq)]
pub(super) struct Columns {
    /// One per UAV and flag: `orbit_infeasible`, or `<uav>.orbit_infeasible`.
    pub(super) flags: Vec<String>,
    /// One per UAV and metric: `asb_m`, or `<uav>.asb_m`.
    pub(super) metrics: Vec<String>,
}

impl Columns {
    /// The columns of `scenario`: bare names with one UAV, `<uav name>.<name>` with several.
    pub(super) fn of(scenario: &Scenario) -> Self {
        let uavs = scenario.uavs();
        let prefixed = |names: &[String]| -> Vec<String> {
            if uavs.len() == 1 {
                names.to_vec()
            } else {
                uavs.iter()
                    .flat_map(|u| names.iter().map(move |m| format!("{}.{m}", u.name)))
                    .collect()
            }
        };
        let flags: Vec<String> = FLAGS.iter().map(|f| f.name().to_owned()).collect();
        Self {
            flags: prefixed(&flags),
            metrics: prefixed(&metric_names()),
        }
    }
}

/// One run's cells: its flag cells (`1` raised, `0` not) and metric cells (shortest
/// round-trip numbers, empty for null), UAV by UAV as in [`Columns`].
pub(super) fn run_cells(summary: &Summary) -> (Vec<String>, Vec<String>) {
    let mut flags = Vec::with_capacity(summary.uavs.len() * FLAGS.len());
    let mut metrics = Vec::new();
    for uav in &summary.uavs {
        for f in FLAGS {
            flags.push(if uav.flags.contains(&f) { "1" } else { "0" }.to_owned());
        }
        for v in metric_values(&uav.metrics) {
            metrics.push(v.map(|x| x.to_string()).unwrap_or_default());
        }
    }
    (flags, metrics)
}

/// One UAV's metrics as (field name, value) in alphabetical order of the names (null and
/// non-finite -> `None`).
fn metric_pairs(metrics: &Metrics) -> Vec<(String, Option<f64>)> {
    let mut pairs: Vec<(String, Option<f64>)> = match serde_json::to_value(metrics) {
        Ok(serde_json::Value::Object(map)) => map
            .into_iter()
            .map(|(k, v)| (k, v.as_f64().filter(|x| x.is_finite())))
            .collect(),
        _ => Vec::new(),
    };
    pairs.sort_by(|a, b| a.0.cmp(&b.0));
    pairs
}

/// The metric field names, alphabetical (the order of `metric_values`).
fn metric_names() -> Vec<String> {
    let sample = MetricsAcc::new(1.0, 1.0, 0.0, 1.0).finish();
    metric_pairs(&sample).into_iter().map(|p| p.0).collect()
}

/// One UAV's metric values in `metric_names` order.
fn metric_values(metrics: &Metrics) -> Vec<Option<f64>> {
    metric_pairs(metrics).into_iter().map(|p| p.1).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn metric_names_match_the_values() {
        let m = MetricsAcc::new(1.0, 1.0, 0.0, 1.0).finish();
        assert_eq!(metric_names().len(), metric_values(&m).len());
        assert!(metric_names().iter().any(|n| n == "standoff_rms_m"));
    }

    #[test]
    fn flags_are_listed_in_their_order() {
        assert!(FLAGS.windows(2).all(|w| w[0] < w[1]));
    }
}
