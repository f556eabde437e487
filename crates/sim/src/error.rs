//! Scenario errors: every problem of a scenario, one per line, naming file, key and line.

use std::fmt;
use std::io;
use std::path::PathBuf;

/// One problem found in a scenario (or in a file it refers to, such as a road map).
///
/// Displays as `<file>: <key.path>: <what is wrong>`, followed by ` (line N)` when the
/// TOML text locates it, e.g. `scenarios/x.toml: uavs[0].speed_m_s: must be > 0, got -3
/// (line 12)`. Problems of the whole document (a syntax error before any key) have an empty
/// key and display as `<file>: <what is wrong>`.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Problem {
    /// The scenario file, as the caller named it.
    pub file: PathBuf,
    /// 1-based line in `file`, where known.
    pub line: Option<usize>,
    /// Key path of the bad value, e.g. `uavs[0].speed_m_s`; empty for the whole document.
    pub key: String,
    /// What is wrong, e.g. `must be > 0, got -3`.
    pub message: String,
}

impl fmt::Display for Problem {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}: ", self.file.display())?;
        if !self.key.is_empty() {
            write!(f, "{}: ", self.key)?;
        }
        write!(f, "{}", self.message)?;
        if let Some(line) = self.line {
            write!(f, " (line {line})")?;
        }
        Ok(())
    }
}

/// Why a scenario could not be loaded.
///
/// [`ScenarioError::is_bad_input`] tells a caller whether the user's input is at fault (the
/// CLI exits 2) or something else failed (exit 1).
#[derive(Debug, thiserror::Error)]
pub enum ScenarioError {
    /// The scenario file itself could not be read.
    #[error("{}: cannot read the scenario file: {source}", path.display())]
    Read {
        /// The file as the caller named it.
        path: PathBuf,
        /// The IO error.
        #[source]
        source: io::Error,
    },
    /// The scenario is invalid: every problem found, in file order where known.
    #[error("{}", ProblemList(.0))]
    Invalid(Vec<Problem>),
}

impl ScenarioError {
    /// The problems of an invalid scenario (empty for [`ScenarioError::Read`]).
    pub fn problems(&self) -> &[Problem] {
        match self {
            Self::Read { .. } => &[],
            Self::Invalid(p) => p,
        }
    }

    /// Whether the input is at fault: every invalid scenario, and a scenario file that does
    /// not exist, is not permitted, is a directory or is not UTF-8. Other read failures (a
    /// failing disk, an interrupted read) are not the input's fault.
    pub fn is_bad_input(&self) -> bool {
        match self {
            Self::Invalid(_) => true,
            Self::Read { source, .. } => matches!(
                source.kind(),
                io::ErrorKind::NotFound
                    | io::ErrorKind::PermissionDenied
                    | io::ErrorKind::IsADirectory
                    | io::ErrorKind::NotADirectory
                    | io::ErrorKind::InvalidData
                    | io::ErrorKind::InvalidInput
                    | io::ErrorKind::InvalidFilename
            ),
        }
    }

    /// The CLI exit code for this error: 2 for bad input, 1 otherwise.
    pub fn exit_code(&self) -> i32 {
        if self.is_bad_input() { 2 } else { 1 }
    }
}

/// Displays problems one per line.
struct ProblemList<'a>(&'a [Problem]);

impl fmt::Display for ProblemList<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        for (i, p) in self.0.iter().enumerate() {
            if i > 0 {
                writeln!(f)?;
            }
            write!(f, "{p}")?;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn problem(line: Option<usize>, key: &str) -> Problem {
        Problem {
            file: PathBuf::from("scenarios/x.toml"),
            line,
            key: key.into(),
            message: "must be > 0, got -3".into(),
        }
    }

    #[test]
    fn problem_display_with_and_without_line_and_key() {
        assert_eq!(
            problem(Some(12), "uavs[0].speed_m_s").to_string(),
            "scenarios/x.toml: uavs[0].speed_m_s: must be > 0, got -3 (line 12)"
        );
        assert_eq!(
            problem(None, "").to_string(),
            "scenarios/x.toml: must be > 0, got -3"
        );
    }

    #[test]
    fn invalid_lists_one_problem_per_line_and_is_bad_input() {
        let e = ScenarioError::Invalid(vec![problem(Some(1), "a"), problem(None, "b")]);
        assert_eq!(e.to_string().lines().count(), 2);
        assert!(e.is_bad_input());
        assert_eq!(e.exit_code(), 2);
        assert_eq!(e.problems().len(), 2);
    }

    #[test]
    fn read_errors_split_by_kind() {
        let missing = ScenarioError::Read {
            path: "a.toml".into(),
            source: io::Error::from(io::ErrorKind::NotFound),
        };
        assert!(missing.is_bad_input());
        let disk = ScenarioError::Read {
            path: "a.toml".into(),
            source: io::Error::other("disk on fire"),
        };
        assert!(!disk.is_bad_input());
        assert_eq!(disk.exit_code(), 1);
    }
}
