//! `standoff validate SCENARIO`: load and check a scenario, simulate nothing.

use crate::cli::ValidateArgs;
use crate::error::CliError;
use crate::output::print_stdout;

/// Validates the scenario; prints `<file>: ok (<name>)` on success (warnings on stderr).
pub fn validate(args: &ValidateArgs) -> Result<(), CliError> {
    let scenario = super::load(&args.scenario)?;
    print_stdout(&format!(
        "{}: ok ({})\n",
        args.scenario.display(),
        scenario.name
    ))
}
