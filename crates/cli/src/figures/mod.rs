//! `standoff figures`: regenerate the paper's figures (an SVG and the CSV of the plotted
//! data per figure), computed by running the library, never from stored numbers.
//!
//! Figures are computed in parallel (rayon); every sweep collects its results in input
//! order and seeds its randomness per point, so the files are the same whatever the thread
//! count. A progress bar is drawn on stderr only when stderr is a terminal.

mod baselines;
mod coverage;
mod csv;
mod efficiency;
mod fields;
mod prop3;
mod scenarios;
mod sims;
mod team;

use std::io::IsTerminal;
use std::path::PathBuf;

use indicatif::{ProgressBar, ProgressStyle};
use rayon::prelude::*;

use crate::cli::FiguresArgs;
use crate::error::CliError;
use crate::output::print_stdout;

/// What one figure produces: files (name, contents) and notes printed on stdout.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct FigureOutput {
    /// Files to write into the output folder, e.g. `("fig07.svg", svg)`.
    pub files: Vec<(String, String)>,
    /// One-line findings, e.g. the fig06 mean efficiency ratio.
    pub notes: Vec<String>,
}

/// Inputs shared by every figure.
#[derive(Debug, Clone)]
pub struct Ctx {
    /// Folder of the scenario files the trajectory figures run.
    pub scenarios_dir: PathBuf,
}

/// A figure: its id, what it shows, and the function that computes it.
pub struct Figure {
    /// `fig02`, `fig03`, ...
    pub id: &'static str,
    /// One line on what it shows.
    pub about: &'static str,
    /// Computes the figure.
    pub make: fn(&Ctx) -> Result<FigureOutput, CliError>,
    /// Whether it runs scenario files of the scenarios folder.
    pub runs_scenarios: bool,
}

/// Every figure, in order.
pub const FIGURES: &[Figure] = &[
    Figure {
        id: "baselines",
        about: "every law in six scenarios under six conditions (issue 18), heat map",
        make: baselines::baselines,
        runs_scenarios: false,
    },
    Figure {
        id: "fig02",
        about: "LVFG vector fields, CW and CCW, R = 30 m",
        make: fields::fig02,
        runs_scenarios: false,
    },
    Figure {
        id: "fig03",
        about: "TVFG vector fields, CW and CCW, R = 30 m",
        make: fields::fig03,
        runs_scenarios: false,
    },
    Figure {
        id: "fig05",
        about: "example trajectories at rho = 0 and pi, LVFG and TVFG",
        make: scenarios::fig05,
        runs_scenarios: true,
    },
    Figure {
        id: "fig06",
        about: "distance and time efficiency vs relative heading, TVFG and LVFG",
        make: efficiency::fig06,
        runs_scenarios: false,
    },
    Figure {
        id: "fig07",
        about: "Prop. 3 average steady-state bias vs radius, closed forms and simulation",
        make: prop3::fig07,
        runs_scenarios: false,
    },
    Figure {
        id: "fig08",
        about: "Prop. 4 coverage probability vs distance, closed form and Monte Carlo",
        make: coverage::fig08,
        runs_scenarios: false,
    },
    Figure {
        id: "fig11",
        about: "T+LVFG with four target models",
        make: scenarios::fig11,
        runs_scenarios: true,
    },
    Figure {
        id: "fig12",
        about: "stationary target in wind, LVFG vs T+LVFG",
        make: scenarios::fig12,
        runs_scenarios: true,
    },
    Figure {
        id: "fig13",
        about: "moving targets with and without wind, LVFG vs T+LVFG",
        make: scenarios::fig13,
        runs_scenarios: true,
    },
    Figure {
        id: "fig14",
        about: "particle-filter tracking on road maps",
        make: scenarios::fig14,
        runs_scenarios: true,
    },
    Figure {
        id: "fig15",
        about: "obstacle avoidance",
        make: scenarios::fig15,
        runs_scenarios: true,
    },
    Figure {
        id: "team",
        about: "a team of four in a 5 m/s wind: tracks and phase gaps, phase law against DCF",
        make: team::team,
        runs_scenarios: true,
    },
];

/// Runs `standoff figures`.
pub fn figures(args: &FiguresArgs) -> Result<(), CliError> {
    let selected: Vec<&Figure> = match &args.only {
        Some(id) => {
            let id = id.trim().to_ascii_lowercase();
            let fig = FIGURES.iter().find(|f| f.id == id).ok_or_else(|| {
                let ids: Vec<&str> = FIGURES.iter().map(|f| f.id).collect();
                CliError::BadInput(format!(
                    "--only: unknown figure '{id}'; known figures: {}",
                    ids.join(", ")
                ))
            })?;
            vec![fig]
        }
        None => FIGURES.iter().collect(),
    };
    // Everything that can be checked is checked before anything is computed or written.
    crate::commands::check_out_dir(&args.out)?;
    if selected.iter().any(|f| f.runs_scenarios) {
        std::fs::read_dir(&args.scenarios).map_err(|e| {
            CliError::BadInput(format!(
                "--scenarios {}: cannot list the scenarios ({e}); run `standoff figures` from \
                 the repository root or give --scenarios DIR; nothing was written",
                args.scenarios.display()
            ))
        })?;
    }
    let ctx = Ctx {
        scenarios_dir: args.scenarios.clone(),
    };
    let bar = progress_bar(selected.len() as u64);
    let outputs: Vec<Result<FigureOutput, CliError>> = selected
        .par_iter()
        .map(|f| {
            let out = (f.make)(&ctx).map_err(|e| prefix(f.id, e));
            bar.inc(1);
            out
        })
        .collect();
    bar.finish_and_clear();
    // Any failed figure fails the command before a file is written.
    let outputs: Vec<FigureOutput> = outputs.into_iter().collect::<Result<_, _>>()?;
    let mut report = String::new();
    let mut files: Vec<(&str, &[u8])> = Vec::new();
    for (fig, out) in selected.iter().zip(&outputs) {
        if out.files.is_empty() {
            for note in &out.notes {
                crate::output::eprint_line(&format!("warning: {}: {note}", fig.id));
            }
            continue;
        }
        files.extend(out.files.iter().map(|(n, c)| (n.as_str(), c.as_bytes())));
        let names: Vec<&str> = out.files.iter().map(|(n, _)| n.as_str()).collect();
        report.push_str(&format!(
            "{}: {} ({})\n",
            fig.id,
            names.join(", "),
            fig.about
        ));
        for note in &out.notes {
            report.push_str(&format!("  {note}\n"));
        }
    }
    standoff_sim::write_outputs_atomic(&args.out, &files).map_err(|e| {
        CliError::Failure(format!(
            "{}: cannot write the figures: {e}",
            args.out.display()
        ))
    })?;
    print_stdout(&report)
}

/// Adds the figure id to an error message, keeping its kind.
fn prefix(id: &str, e: CliError) -> CliError {
    match e {
        CliError::BadInput(m) => CliError::BadInput(format!("{id}: {m}")),
        CliError::Failure(m) => CliError::Failure(format!("{id}: {m}")),
    }
}

/// A progress bar on stderr when it is a terminal, hidden otherwise.
fn progress_bar(len: u64) -> ProgressBar {
    if !std::io::stderr().is_terminal() {
        return ProgressBar::hidden();
    }
    let bar = ProgressBar::new(len);
    if let Ok(style) = ProgressStyle::with_template("figures {bar:30} {pos}/{len} {elapsed}") {
        bar.set_style(style);
    }
    bar
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn figure_ids_are_unique_and_sorted() {
        let ids: Vec<&str> = FIGURES.iter().map(|f| f.id).collect();
        let mut sorted = ids.clone();
        sorted.sort_unstable();
        sorted.dedup();
        assert_eq!(ids, sorted);
    }
}
