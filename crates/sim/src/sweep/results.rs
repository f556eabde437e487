//! [`SweepResults`]: the runs of a shard or of a whole sweep, and their texts `runs.csv`,
//! `stats.csv` and `sweep.json`.

use super::manifest::Manifest;
use super::stats::Stats;
use super::table::write_records;

/// The runs of one shard (or of the whole sweep), ready to be written.
#[derive(Debug, Clone, PartialEq)]
pub struct SweepResults {
    pub(super) manifest: Manifest,
    pub(super) rows: Vec<RunRow>,
}

/// One row of `runs.csv`, numbers kept as their CSV text.
#[derive(Debug, Clone, PartialEq)]
pub(super) struct RunRow {
    pub(super) run: u64,
    pub(super) point: u64,
    pub(super) values: Vec<String>,
    pub(super) seed: u64,
    pub(super) flags: Vec<String>,
    pub(super) metrics: Vec<String>,
}

impl RunRow {
    /// The row's cells, in the order of [`Manifest::columns`].
    fn cells(&self) -> Vec<String> {
        [self.run.to_string(), self.point.to_string()]
            .into_iter()
            .chain(self.values.iter().cloned())
            .chain([self.seed.to_string()])
            .chain(self.flags.iter().cloned())
            .chain(self.metrics.iter().cloned())
            .collect()
    }
}

impl SweepResults {
    /// Number of runs held.
    pub fn len(&self) -> usize {
        self.rows.len()
    }

    /// Whether no run is held (a shard of more shards than runs).
    pub fn is_empty(&self) -> bool {
        self.rows.is_empty()
    }

    /// Whether these are all runs of the sweep (shard 0 of 1, or a merge of all shards).
    pub fn is_complete(&self) -> bool {
        self.manifest.shards == 1
    }

    /// `runs.csv`: header and one row per run, in run order.
    pub fn runs_csv(&self) -> String {
        write_records(
            std::iter::once(self.manifest.columns()).chain(self.rows.iter().map(RunRow::cells)),
        )
    }

    /// `stats.csv` (see the module docs); `None` unless the results are complete.
    pub fn stats_csv(&self) -> Option<String> {
        if !self.is_complete() {
            return None;
        }
        let m = &self.manifest;
        let head: Vec<String> = ["point"]
            .into_iter()
            .map(str::to_owned)
            .chain(m.keys.iter().cloned())
            .chain(
                ["metric", "n", "mean", "std", "ci95_low", "ci95_high"]
                    .into_iter()
                    .map(str::to_owned),
            )
            .collect();
        let names: Vec<&String> = m.flag_columns.iter().chain(&m.metric_columns).collect();
        let mut records = vec![head];
        for group in self.rows.chunk_by(|a, b| a.point == b.point) {
            for (c, name) in names.iter().enumerate() {
                let xs: Vec<f64> = group
                    .iter()
                    .filter_map(|r| r.flags.iter().chain(&r.metrics).nth(c))
                    .filter_map(|s| s.parse::<f64>().ok())
                    .filter(|x| x.is_finite())
                    .collect();
                let s = Stats::of(&xs);
                let nums = [s.mean, s.std, s.ci95.map(|c| c.0), s.ci95.map(|c| c.1)]
                    .map(|v| v.map(|x| x.to_string()).unwrap_or_default());
                records.push(
                    [group[0].point.to_string()]
                        .into_iter()
                        .chain(group[0].values.iter().cloned())
                        .chain([(*name).clone(), xs.len().to_string()])
                        .chain(nums)
                        .collect(),
                );
            }
        }
        Some(write_records(records))
    }

    /// `sweep.json`: the manifest, pretty JSON with a final newline.
    pub fn manifest_json(&self) -> String {
        self.manifest.json()
    }
}
