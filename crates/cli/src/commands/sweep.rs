//! `standoff sweep SCENARIO --out DIR [--shard K/N]` and `standoff sweep-merge DIR...
//! --out DIR`: Monte Carlo campaigns over a scenario's `[sweep]` grid (see
//! docs/campaigns.md and `standoff_sim::sweep`).

use std::io::IsTerminal;
use std::path::{Path, PathBuf};

use clap::Args;
use indicatif::{ProgressBar, ProgressStyle};
use standoff_sim::sweep::{Shard, SweepError, SweepResults, merge_shards, plan_sweep, run_sweep};

use crate::commands::read_text;
use crate::error::CliError;
use crate::output::{eprint_line, print_stdout};

/// Most runs one `standoff sweep` process holds (its rows stay in memory until written).
const MAX_RUNS_PER_SHARD: u64 = 10_000_000;

/// Arguments of `standoff sweep`.
#[derive(Debug, Args)]
pub struct SweepArgs {
    /// Scenario file (TOML) with a [sweep] table: `seeds = N` (or a list of seeds) and,
    /// per swept key, its values by dotted path, e.g. `"uavs[0].speed_m_s" = [12.0, 14.0]`.
    pub scenario: PathBuf,
    /// Write runs.csv (one row per run: swept values, seed, flags as 0/1, every metric in SI
    /// units),
    /// stats.csv (mean, std, 95 % interval per grid point and metric; only for a whole
    /// sweep) and sweep.json (the manifest) into DIR, atomically.
    #[arg(long, value_name = "DIR")]
    pub out: PathBuf,
    /// Run only shard K of N (K from 0): every N-th run from run K, so slow and fast grid
    /// points spread over all shards. `--shard N` takes K
    /// from SLURM_ARRAY_TASK_ID (minus SLURM_ARRAY_TASK_MIN when set) or
    /// JOB_COMPLETION_INDEX. Join the shards' folders with `standoff sweep-merge`.
    #[arg(long, value_name = "K/N")]
    pub shard: Option<String>,
}

/// Arguments of `standoff sweep-merge`.
#[derive(Debug, Args)]
pub struct SweepMergeArgs {
    /// The shards' output folders (each with sweep.json and runs.csv), in any order.
    #[arg(required = true, value_name = "DIR")]
    pub shards: Vec<PathBuf>,
    /// Write the merged runs.csv, stats.csv and sweep.json into DIR, atomically: the same
    /// bytes one unsharded `standoff sweep` writes.
    #[arg(long, value_name = "DIR")]
    pub out: PathBuf,
}

/// Runs `standoff sweep`.
pub fn sweep(args: &SweepArgs) -> Result<(), CliError> {
    let shard = match &args.shard {
        None => Shard::WHOLE,
        Some(spec) => parse_shard(spec, &|k| std::env::var(k).ok())?,
    };
    crate::commands::check_out_dir(&args.out)?;
    let text = read_text(&args.scenario, standoff_sim::limits::MAX_SCENARIO_BYTES)?;
    let plan = plan_sweep(&text, &args.scenario).map_err(sweep_error)?;
    let warnings = plan.warnings();
    for w in warnings.iter().take(10) {
        eprint_line(&format!("warning: {w}"));
    }
    if warnings.len() > 10 {
        eprint_line(&format!("warning: ... and {} more", warnings.len() - 10));
    }
    let runs = shard.run_count(plan.total_runs());
    if runs > MAX_RUNS_PER_SHARD {
        let shards = plan.total_runs().div_ceil(MAX_RUNS_PER_SHARD);
        return Err(CliError::BadInput(format!(
            "{}: {runs} runs in one process are more than the limit of {MAX_RUNS_PER_SHARD} \
             (their rows are kept in memory): split the sweep with --shard K/N, N >= {shards}",
            args.scenario.display(),
        )));
    }
    let bar = progress_bar(runs);
    let results = run_sweep(&plan, shard, &|| bar.inc(1));
    bar.finish_and_clear();
    let written = write_results(&args.out, &results)?;
    print_stdout(&format!(
        "shard {}/{}: {} of {} runs ({} grid points x {} seeds); wrote {written}\n",
        shard.index(),
        shard.count(),
        results.len(),
        plan.total_runs(),
        plan.grid_points(),
        plan.seed_count(),
    ))
}

/// Runs `standoff sweep-merge`.
pub fn sweep_merge(args: &SweepMergeArgs) -> Result<(), CliError> {
    crate::commands::check_out_dir(&args.out)?;
    let mut parts = Vec::with_capacity(args.shards.len());
    for dir in &args.shards {
        let manifest = read_text(&dir.join("sweep.json"), u64::MAX)?;
        let runs = read_text(&dir.join("runs.csv"), u64::MAX)?;
        parts.push((manifest, runs));
    }
    let merged = merge_shards(&parts).map_err(|e| match e {
        // Name the folder instead of the shard's position.
        SweepError::Merge(m) => CliError::BadInput(name_shard_dirs(&m, &args.shards)),
        other => sweep_error(other),
    })?;
    let written = write_results(&args.out, &merged)?;
    print_stdout(&format!(
        "merged {} shards ({} runs); wrote {written}\n",
        args.shards.len(),
        merged.len()
    ))
}

/// `K/N`, or `N` with K from the job-array environment (`env` looks a variable up).
fn parse_shard(spec: &str, env: &dyn Fn(&str) -> Option<String>) -> Result<Shard, CliError> {
    let bad = |m: String| CliError::BadInput(format!("--shard {spec}: {m}"));
    let int = |s: &str, what: &str| {
        s.trim()
            .parse::<u64>()
            .map_err(|_| bad(format!("{what} must be a whole number >= 0, got {s:?}")))
    };
    let (k, n) = match spec.split_once('/') {
        Some((k, n)) => (int(k, "K")?, int(n, "N")?),
        None => {
            let n = int(spec, "N")?;
            let k = if let Some(id) = env("SLURM_ARRAY_TASK_ID") {
                let id = int(&id, "SLURM_ARRAY_TASK_ID")?;
                match env("SLURM_ARRAY_TASK_MIN") {
                    Some(min) => id
                        .checked_sub(int(&min, "SLURM_ARRAY_TASK_MIN")?)
                        .ok_or_else(|| {
                            bad("SLURM_ARRAY_TASK_ID is below SLURM_ARRAY_TASK_MIN".into())
                        })?,
                    None => id,
                }
            } else if let Some(index) = env("JOB_COMPLETION_INDEX") {
                int(&index, "JOB_COMPLETION_INDEX")?
            } else {
                return Err(bad(
                    "no shard index: give --shard K/N, or set SLURM_ARRAY_TASK_ID or \
                     JOB_COMPLETION_INDEX"
                        .into(),
                ));
            };
            (k, n)
        }
    };
    Shard::new(k, n)
        .ok_or_else(|| bad(format!("needs N >= 1 and 0 <= K < N, got K = {k}, N = {n}")))
}

/// Writes runs.csv, sweep.json and (when complete) stats.csv; returns their paths.
fn write_results(dir: &Path, results: &SweepResults) -> Result<String, CliError> {
    let runs = results.runs_csv();
    let manifest = results.manifest_json();
    let stats = results.stats_csv();
    let mut files: Vec<(&str, &[u8])> = vec![
        ("runs.csv", runs.as_bytes()),
        ("sweep.json", manifest.as_bytes()),
    ];
    if let Some(s) = &stats {
        files.push(("stats.csv", s.as_bytes()));
    }
    standoff_sim::write_outputs_atomic(dir, &files).map_err(|e| {
        CliError::Failure(format!("{}: cannot write the outputs: {e}", dir.display()))
    })?;
    Ok(files
        .iter()
        .map(|(name, _)| dir.join(name).display().to_string())
        .collect::<Vec<_>>()
        .join(", "))
}

/// Sweep errors are all bad input except an unreadable scenario that is not its fault.
fn sweep_error(e: SweepError) -> CliError {
    match e {
        SweepError::Scenario(s) => crate::commands::scenario_error(s),
        other => CliError::BadInput(other.to_string()),
    }
}

/// Replaces `shard i:` (1-based position) in a merge message by the folder's name.
fn name_shard_dirs(message: &str, dirs: &[PathBuf]) -> String {
    for (i, dir) in dirs.iter().enumerate() {
        let tag = format!("shard {}:", i + 1);
        if message.contains(&tag) {
            return message.replacen(&tag, &format!("{}:", dir.display()), 1);
        }
    }
    message.to_owned()
}

/// A progress bar on stderr when it is a terminal, hidden otherwise.
fn progress_bar(len: u64) -> ProgressBar {
    if !std::io::stderr().is_terminal() {
        return ProgressBar::hidden();
    }
    let bar = ProgressBar::new(len);
    if let Ok(style) =
        ProgressStyle::with_template("sweep {bar:30} {pos}/{len} runs {elapsed} (eta {eta})")
    {
        bar.set_style(style);
    }
    bar
}

#[cfg(test)]
mod tests {
    use super::*;

    fn env_of(vars: &[(&str, &str)]) -> impl Fn(&str) -> Option<String> {
        let vars: Vec<(String, String)> = vars
            .iter()
            .map(|(k, v)| ((*k).to_owned(), (*v).to_owned()))
            .collect();
        move |k| vars.iter().find(|(n, _)| n == k).map(|(_, v)| v.clone())
    }

    #[test]
    fn shard_specs() {
        let none = env_of(&[]);
        assert_eq!(
            parse_shard("2/5", &none).unwrap(),
            Shard::new(2, 5).unwrap()
        );
        assert!(parse_shard("5/5", &none).is_err());
        assert!(parse_shard("0/0", &none).is_err());
        assert!(parse_shard("a/2", &none).is_err());
        let e = parse_shard("4", &none).unwrap_err().to_string();
        assert!(e.contains("no shard index"), "{e}");
        let slurm = env_of(&[("SLURM_ARRAY_TASK_ID", "3"), ("JOB_COMPLETION_INDEX", "1")]);
        assert_eq!(parse_shard("4", &slurm).unwrap(), Shard::new(3, 4).unwrap());
        let one_based = env_of(&[("SLURM_ARRAY_TASK_ID", "4"), ("SLURM_ARRAY_TASK_MIN", "1")]);
        assert_eq!(
            parse_shard("4", &one_based).unwrap(),
            Shard::new(3, 4).unwrap()
        );
        let k8s = env_of(&[("JOB_COMPLETION_INDEX", "0")]);
        assert_eq!(parse_shard("4", &k8s).unwrap(), Shard::new(0, 4).unwrap());
        assert!(parse_shard("4", &env_of(&[("JOB_COMPLETION_INDEX", "4")])).is_err());
        // An explicit K wins over the environment.
        assert_eq!(
            parse_shard("1/4", &slurm).unwrap(),
            Shard::new(1, 4).unwrap()
        );
    }

    #[test]
    fn merge_messages_name_the_folder() {
        let dirs = [PathBuf::from("out/a"), PathBuf::from("out/b")];
        assert_eq!(
            name_shard_dirs("cannot merge the shards: shard 2: bad", &dirs),
            "cannot merge the shards: out/b: bad"
        );
    }
}
