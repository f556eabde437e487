//! `sweep.json`: the manifest of a sweep or shard, and the campaign fingerprint (FNV-1a 64
//! of the scenario text).

use serde::{Deserialize, Serialize};

use super::shard::Shard;

/// `sweep.json`: which campaign, which shard, which columns.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct Manifest {
    /// Scenario name.
    pub(super) scenario: String,
    /// [`fingerprint`] of the scenario text.
    pub(super) fingerprint: String,
    /// Runs of the whole sweep.
    pub(super) total_runs: u64,
    /// Grid points of the whole sweep.
    pub(super) grid_points: u64,
    /// Seeds per grid point.
    pub(super) seeds: u64,
    /// This shard's index (0 for a whole or merged sweep).
    pub(super) shard: u64,
    /// The number of shards (1 for a whole or merged sweep).
    pub(super) shards: u64,
    /// Runs this shard holds (`r % shards == shard`).
    pub(super) shard_runs: u64,
    /// The swept keys, in grid order.
    pub(super) keys: Vec<String>,
    /// The flag columns of `runs.csv`.
    pub(super) flag_columns: Vec<String>,
    /// The metric columns of `runs.csv`.
    pub(super) metric_columns: Vec<String>,
}

impl Manifest {
    /// The shard this manifest describes (`None` for an inconsistent manifest).
    pub(super) fn shard(&self) -> Option<Shard> {
        Shard::new(self.shard, self.shards)
    }

    /// `runs.csv` columns: `run,point,<keys>,seed,<flags>,<metrics>`.
    pub(super) fn columns(&self) -> Vec<String> {
        ["run", "point"]
            .into_iter()
            .map(str::to_owned)
            .chain(self.keys.iter().cloned())
            .chain(["seed".to_owned()])
            .chain(self.flag_columns.iter().cloned())
            .chain(self.metric_columns.iter().cloned())
            .collect()
    }

    /// Pretty JSON with a final newline.
    pub(super) fn json(&self) -> String {
        // Plain strings and integers: serialising cannot fail.
        let mut s = serde_json::to_string_pretty(self)
            .unwrap_or_else(|e| format!("{{\"error\": {:?}}}", e.to_string()));
        s.push('\n');
        s
    }
}

/// The campaign fingerprint of a scenario text: FNV-1a 64, 16 hex digits (stable across
/// machines and versions).
pub(super) fn fingerprint(text: &str) -> String {
    format!("{:016x}", fnv1a64(text.as_bytes()))
}

/// FNV-1a 64-bit hash.
fn fnv1a64(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325, |h, &b| {
        (h ^ u64::from(b)).wrapping_mul(0x0100_0000_01b3)
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fingerprint_is_fnv1a() {
        // Published FNV-1a 64 test vectors.
        assert_eq!(fnv1a64(b""), 0xcbf2_9ce4_8422_2325);
        assert_eq!(fnv1a64(b"a"), 0xaf63_dc4c_8601_ec8c);
        assert_eq!(fingerprint("a"), "af63dc4c8601ec8c");
    }
}
