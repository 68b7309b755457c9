//! Why a coefficient table could not be read, validated or written. Every message starts
//! with the file: "table `x.fft`: ...".

use std::io;

use super::validation_problem::ValidationProblem;
use crate::codec::FrameError;

/// A coefficient table error, naming the file (or `in-memory table`).
#[derive(Debug, thiserror::Error)]
pub enum TableError {
    /// The file could not be read.
    #[error("table `{file}`: cannot read: {error}")]
    Read {
        /// The file.
        file: String,
        /// The I/O error.
        error: io::Error,
    },
    /// The file could not be written; an existing file is unchanged.
    #[error("table `{file}`: cannot write: {error}")]
    Write {
        /// The file.
        file: String,
        /// The I/O error.
        error: io::Error,
    },
    /// The file is larger than any valid table.
    #[error("table `{file}`: file is {bytes} bytes, more than the {limit}-byte limit for a table")]
    FileTooLarge {
        /// The file.
        file: String,
        /// Its size.
        bytes: u64,
        /// The largest valid table.
        limit: u64,
    },
    /// The container (magic, version, length, checksum) is wrong.
    #[error("table `{file}`: {frame}")]
    Frame {
        /// The file.
        file: String,
        /// What is wrong with the container.
        frame: FrameError,
    },
    /// The payload passed its checksum but is not a table body.
    #[error("table `{file}`: payload does not decode as a coefficient table: {message}")]
    Decode {
        /// The file.
        file: String,
        /// The decoder's description.
        message: String,
    },
    /// The table could not be encoded.
    #[error("table `{file}`: cannot encode: {message}")]
    Encode {
        /// The file.
        file: String,
        /// The encoder's description.
        message: String,
    },
    /// The table decoded but breaks a rule of the format.
    #[error("table `{file}`: {problem}")]
    Invalid {
        /// The file.
        file: String,
        /// The broken rule.
        problem: ValidationProblem,
    },
}
