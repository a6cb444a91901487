//! What every subcommand shares: errors with exit codes, and writing lines to stdout.

use std::fmt::Display;
use std::io::{self, BufWriter, Write};
use std::process::ExitCode;

/// A failed command: a bad argument (exit 2) or an output error (exit 1).
#[derive(Debug)]
pub enum CliError {
    /// A value the command cannot use, with a one-line reason.
    Usage(String),
    /// Writing the output failed.
    Io(io::Error),
}

impl CliError {
    /// A usage error from any displayable reason.
    pub fn usage(reason: impl Display) -> Self {
        Self::Usage(reason.to_string())
    }

    /// Prints the reason on one line and gives the exit code. A closed pipe (`| head`) is
    /// not an error worth reporting.
    pub fn report(self) -> ExitCode {
        match self {
            Self::Usage(reason) => {
                eprintln!("error: {}", reason.replace('\n', " "));
                ExitCode::from(2)
            }
            Self::Io(error) if error.kind() == io::ErrorKind::BrokenPipe => ExitCode::SUCCESS,
            Self::Io(error) => {
                eprintln!("error: writing the output failed: {error}");
                ExitCode::from(1)
            }
        }
    }
}

impl From<io::Error> for CliError {
    fn from(error: io::Error) -> Self {
        Self::Io(error)
    }
}

/// Buffered, locked standard output.
pub fn stdout() -> BufWriter<io::StdoutLock<'static>> {
    BufWriter::new(io::stdout().lock())
}

/// Writes `value` as one line of JSON.
pub fn json_line(out: &mut impl Write, value: &serde_json::Value) -> Result<(), CliError> {
    serde_json::to_writer(&mut *out, value).map_err(io::Error::from)?;
    writeln!(out)?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use icepole::agents::RewardsLine;

    /// Against the lines NumPy itself printed (scripts/gymnasium_golden.py).
    #[test]
    fn formats_like_the_golden_numpy_lines() {
        let text = include_str!("../../icepole/tests/golden/frozenlake_qlearning.json");
        let root: serde_json::Value = serde_json::from_str(text).unwrap();
        for case in root["cases"].as_array().unwrap() {
            let counts: Vec<usize> = case["goal_counts"]
                .as_array()
                .unwrap()
                .iter()
                .map(|c| c.as_u64().unwrap() as usize)
                .collect();
            let line = RewardsLine(&counts).to_string();
            assert_eq!(line, case["rewards_line"].as_str().unwrap());
        }
    }
}
