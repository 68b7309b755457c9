//! Error types and the documented exit codes of the `barytrack` binary.

use std::path::{Path, PathBuf};

/// Exit code for success.
pub const EXIT_SUCCESS: i32 = 0;
/// Exit code for an I/O failure, a recording failure or any other runtime error.
pub const EXIT_RUNTIME: i32 = 1;
/// Exit code for a command line that does not parse (wrong flag, bad value).
pub const EXIT_USAGE: i32 = 2;
/// Exit code for invalid input data: a file, line and value are named in the message.
pub const EXIT_INVALID_INPUT: i32 = 3;
/// Exit code of `locate --strict` when a frame fails the consistency check.
pub const EXIT_INCONSISTENT: i32 = 4;

/// A problem in an input file, located by file and line (1-based; 0 when the
/// problem concerns the whole file).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{}:{line}: {message}", file.display())]
pub struct InputError {
    pub file: PathBuf,
    pub line: usize,
    pub message: String,
}

impl InputError {
    pub fn new(file: impl AsRef<Path>, line: usize, message: impl Into<String>) -> Self {
        InputError {
            file: file.as_ref().to_path_buf(),
            line,
            message: message.into(),
        }
    }
}

/// Every failure the library reports.
#[derive(Debug, thiserror::Error)]
pub enum BarytrackError {
    #[error(transparent)]
    Input(#[from] InputError),
    #[error("{}: {source}", path.display())]
    Io {
        path: PathBuf,
        #[source]
        source: std::io::Error,
    },
    #[error("invalid option: {0}")]
    Usage(String),
    #[error("{0}")]
    Runtime(String),
    /// `--strict`: an estimate failed the consistency check (file, line and frame named).
    #[error("{0}")]
    Inconsistent(String),
}

impl BarytrackError {
    /// Wraps an I/O error with the path it concerns.
    pub fn io(path: impl AsRef<Path>, source: std::io::Error) -> Self {
        BarytrackError::Io {
            path: path.as_ref().to_path_buf(),
            source,
        }
    }

    /// The process exit code documented for this kind of failure.
    pub fn exit_code(&self) -> i32 {
        match self {
            BarytrackError::Input(_) => EXIT_INVALID_INPUT,
            BarytrackError::Usage(_) => EXIT_USAGE,
            BarytrackError::Inconsistent(_) => EXIT_INCONSISTENT,
            BarytrackError::Io { .. } | BarytrackError::Runtime(_) => EXIT_RUNTIME,
        }
    }

    /// Whether this error stops a stream of frames part way for a reason in
    /// the data (so the frames before it are worth keeping).
    pub fn stops_a_stream(&self) -> bool {
        matches!(
            self,
            BarytrackError::Input(_) | BarytrackError::Inconsistent(_)
        )
    }

    /// The same error with `note` appended to its message (after `; `).
    pub fn with_note(self, note: &str) -> Self {
        match self {
            BarytrackError::Input(mut input) => {
                input.message = format!("{}; {note}", input.message);
                BarytrackError::Input(input)
            }
            BarytrackError::Inconsistent(message) => {
                BarytrackError::Inconsistent(format!("{message}; {note}"))
            }
            BarytrackError::Usage(message) => BarytrackError::Usage(format!("{message}; {note}")),
            BarytrackError::Runtime(message) => {
                BarytrackError::Runtime(format!("{message}; {note}"))
            }
            io @ BarytrackError::Io { .. } => io,
        }
    }
}

/// Most characters of an input value echoed in a message; longer values are
/// cut there and end in `…`, so a 30 MB field never floods the terminal.
pub const MAX_ECHOED_CHARS: usize = 80;

/// `text` as echoed in an error message: at most [`MAX_ECHOED_CHARS`]
/// characters, followed by `…` when it was cut.
pub fn echo(text: &str) -> std::borrow::Cow<'_, str> {
    match text.char_indices().nth(MAX_ECHOED_CHARS) {
        Some((cut, _)) => std::borrow::Cow::Owned(format!("{}…", &text[..cut])),
        None => std::borrow::Cow::Borrowed(text),
    }
}

/// A message from another library (TOML parser, argument parser) with every
/// quoted value (between a pair of `"`, `'` or `` ` ``) capped by [`echo`].
pub fn cap_quoted_values(message: &str) -> String {
    let mut out = String::with_capacity(message.len().min(1024));
    let mut rest = message;
    while let Some(open) = rest.find(['"', '\'', '`']) {
        let quote = rest[open..].chars().next().unwrap_or('"');
        let after = &rest[open + 1..];
        let Some(close) = after.find(quote) else {
            break;
        };
        out.push_str(&rest[..=open]);
        out.push_str(&echo(&after[..close]));
        out.push(quote);
        rest = &after[close + 1..];
    }
    out.push_str(&echo(rest));
    out
}

pub type Result<T, E = BarytrackError> = std::result::Result<T, E>;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn echoed_values_are_capped_at_80_characters() {
        assert_eq!(echo("NaN"), "NaN");
        let exact = "x".repeat(MAX_ECHOED_CHARS);
        assert_eq!(echo(&exact), exact);
        let long = "é".repeat(30_000);
        let echoed = echo(&long);
        assert_eq!(echoed.chars().count(), MAX_ECHOED_CHARS + 1);
        assert!(echoed.ends_with('…'));
        assert!(echoed.starts_with("éé"));
        let message = format!("invalid type: string \"{long}\", expected `f64` and 'x'");
        let capped = cap_quoted_values(&message);
        assert!(capped.len() < 300, "{capped}");
        assert!(capped.ends_with("…\", expected `f64` and 'x'"), "{capped}");
    }
}
