//! `standoff figures`: regenerate the paper's figures (an SVG and the CSV of the plotted
//! data per figure), computed by running the library, never from stored numbers.
//!
//! Figures are computed in parallel (rayon); every sweep collects its results in input
//! order and seeds its randomness per point, so the files are the same whatever the thread
//! count. A progress bar is drawn on stderr only when stderr is a terminal.

mod coverage;
mod csv;
mod efficiency;
mod fields;
mod prop3;
mod scenarios;
mod sims;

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
}

/// Every figure, in order.
pub const FIGURES: &[Figure] = &[
    Figure {
        id: "fig02",
        about: "LVFG vector fields, CW and CCW, R = 30 m",
        make: fields::fig02,
    },
    Figure {
        id: "fig03",
        about: "TVFG vector fields, CW and CCW, R = 30 m",
        make: fields::fig03,
    },
    Figure {
        id: "fig05",
        about: "example trajectories at rho = 0 and pi, LVFG and TVFG",
        make: scenarios::fig05,
    },
    Figure {
        id: "fig06",
        about: "distance and time efficiency vs relative heading, TVFG and LVFG",
        make: efficiency::fig06,
    },
    Figure {
        id: "fig07",
        about: "Prop. 3 average steady-state bias vs radius, closed forms and simulation",
        make: prop3::fig07,
    },
    Figure {
        id: "fig08",
        about: "Prop. 4 coverage probability vs distance, closed form and Monte Carlo",
        make: coverage::fig08,
    },
    Figure {
        id: "fig11",
        about: "T+LVFG with four target models",
        make: scenarios::fig11,
    },
    Figure {
        id: "fig12",
        about: "stationary target in wind, LVFG vs T+LVFG",
        make: scenarios::fig12,
    },
    Figure {
        id: "fig13",
        about: "moving targets with and without wind, LVFG vs T+LVFG",
        make: scenarios::fig13,
    },
    Figure {
        id: "fig14",
        about: "particle-filter tracking on road maps",
        make: scenarios::fig14,
    },
    Figure {
        id: "fig15",
        about: "obstacle avoidance",
        make: scenarios::fig15,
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
    let mut report = String::new();
    for (fig, out) in selected.iter().zip(outputs) {
        let out = out?;
        if out.files.is_empty() {
            for note in &out.notes {
                crate::output::eprint_line(&format!("warning: {}: {note}", fig.id));
            }
            continue;
        }
        let files: Vec<(&str, &[u8])> = out
            .files
            .iter()
            .map(|(n, c)| (n.as_str(), c.as_bytes()))
            .collect();
        standoff_sim::write_outputs_atomic(&args.out, &files).map_err(|e| {
            CliError::Failure(format!(
                "{}: cannot write {}: {e}",
                args.out.display(),
                fig.id
            ))
        })?;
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
