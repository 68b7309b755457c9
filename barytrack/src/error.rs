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
            BarytrackError::Io { .. } | BarytrackError::Runtime(_) => EXIT_RUNTIME,
        }
    }
}

pub type Result<T, E = BarytrackError> = std::result::Result<T, E>;
