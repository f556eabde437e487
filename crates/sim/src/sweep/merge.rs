//! [`merge_shards`]: shards' `sweep.json` and `runs.csv` joined into the results of the
//! whole sweep, checked to be one campaign with every run exactly once.

use super::SweepError;
use super::manifest::Manifest;
use super::results::{RunRow, SweepResults};
use super::table::read_records;

/// Joins shards, each given as its (`sweep.json`, `runs.csv`) texts, into the results one
/// machine would have produced.
///
/// Errors ([`SweepError::Merge`], naming the shard by its position in `shards`, from 1): a
/// manifest or CSV that does not parse, shards of different campaigns (fingerprint, run
/// count, columns), a row that is not its shard's, a run in two shards, a missing run.
pub fn merge_shards(shards: &[(String, String)]) -> Result<SweepResults, SweepError> {
    let mut first: Option<Manifest> = None;
    let mut rows: Vec<RunRow> = Vec::new();
    for (i, (manifest_text, runs_text)) in shards.iter().enumerate() {
        let err = |m: String| SweepError::Merge(format!("shard {}: {m}", i + 1));
        let m: Manifest = serde_json::from_str(manifest_text)
            .map_err(|e| err(format!("sweep.json does not parse: {e}")))?;
        let shard = m
            .shard()
            .ok_or_else(|| err(format!("sweep.json: shard {} of {}", m.shard, m.shards)))?;
        if let Some(f) = &first {
            for (what, a, b) in [
                ("fingerprint", &f.fingerprint, &m.fingerprint),
                ("scenario", &f.scenario, &m.scenario),
            ] {
                if a != b {
                    return Err(err(format!("{what} {b:?} differs from {a:?}")));
                }
            }
            if (f.total_runs, f.grid_points, f.seeds) != (m.total_runs, m.grid_points, m.seeds)
                || f.columns() != m.columns()
            {
                return Err(err(
                    "a different sweep (runs, grid or columns differ)".into()
                ));
            }
        }
        let columns = m.columns();
        let records = read_records(runs_text).map_err(|e| err(format!("runs.csv: {e}")))?;
        let mut records = records.into_iter();
        match records.next() {
            Some((_, h)) if h == columns => {}
            _ => return Err(err("runs.csv header differs from sweep.json".into())),
        }
        let (n_keys, n_flags) = (m.keys.len(), m.flag_columns.len());
        for (line, rec) in records {
            let bad = |what: &str| err(format!("runs.csv line {line}: {what}"));
            if rec.len() != columns.len() {
                return Err(bad("wrong number of fields"));
            }
            let num = |s: &str| s.parse::<u64>().map_err(|_| bad("not an integer"));
            let run = num(&rec[0])?;
            if run >= m.total_runs || !shard.holds(run) {
                return Err(bad("a run that is not this shard's"));
            }
            let seed_at = 2 + n_keys;
            rows.push(RunRow {
                run,
                point: num(&rec[1])?,
                values: rec[2..seed_at].to_vec(),
                seed: num(&rec[seed_at])?,
                flags: rec[seed_at + 1..seed_at + 1 + n_flags].to_vec(),
                metrics: rec[seed_at + 1 + n_flags..].to_vec(),
            });
        }
        first.get_or_insert(m);
    }
    let Some(mut manifest) = first else {
        return Err(SweepError::Merge("no shard given".into()));
    };
    rows.sort_by_key(|r| r.run);
    for (expected, r) in rows.iter().enumerate() {
        if r.run != expected as u64 {
            let what = if r.run < expected as u64 {
                "is in two shards"
            } else {
                "is missing"
            };
            let run = r.run.min(expected as u64);
            return Err(SweepError::Merge(format!("run {run} {what}")));
        }
    }
    if rows.len() as u64 != manifest.total_runs {
        return Err(SweepError::Merge(format!(
            "runs {} to {} are missing",
            rows.len(),
            manifest.total_runs.saturating_sub(1)
        )));
    }
    manifest.shard = 0;
    manifest.shards = 1;
    manifest.shard_runs = manifest.total_runs;
    Ok(SweepResults { manifest, rows })
}
