//! The subcommands: `run`, `validate`, `sweep` and `sweep-merge` (`figures` is its own
//! module tree).

pub mod run;
pub mod sweep;
pub mod validate;

use std::path::Path;

use standoff_sim::{Scenario, ScenarioError};

use crate::error::CliError;
use crate::output::eprint_line;

/// Loads and validates a scenario, printing its warnings on stderr. Invalid or unreadable
/// input is [`CliError::BadInput`] (exit 2) with every problem, one per line.
pub fn load(path: &Path) -> Result<Scenario, CliError> {
    let scenario = standoff_sim::load_scenario(path).map_err(scenario_error)?;
    for w in &scenario.warnings {
        eprint_line(&format!("warning: {w}"));
    }
    Ok(scenario)
}

/// Maps a scenario error to the CLI error with the right exit code.
pub fn scenario_error(e: ScenarioError) -> CliError {
    if e.is_bad_input() {
        CliError::BadInput(e.to_string())
    } else {
        CliError::Failure(e.to_string())
    }
}
