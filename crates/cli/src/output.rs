//! Writing to stdout/stderr without panicking (a closed pipe is not a crash).

use std::io::{self, Write};

use crate::error::CliError;

/// Writes `text` to stdout and flushes. A closed pipe (`standoff run --json | head -c1`)
/// is not an error: the reader has what it wanted. Other write errors are failures.
pub fn print_stdout(text: &str) -> Result<(), CliError> {
    let mut out = io::stdout().lock();
    match out.write_all(text.as_bytes()).and_then(|()| out.flush()) {
        Ok(()) => Ok(()),
        Err(e) if e.kind() == io::ErrorKind::BrokenPipe => Ok(()),
        Err(e) => Err(CliError::Failure(format!("cannot write to stdout: {e}"))),
    }
}

/// Writes one line to stderr, ignoring write errors (there is nowhere left to report them).
pub fn eprint_line(text: &str) {
    let _ = writeln!(io::stderr().lock(), "{text}");
}
