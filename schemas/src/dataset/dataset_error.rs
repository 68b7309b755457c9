//! Why a training dataset or its manifest could not be read, validated or written. Every
//! message starts with the file: "dataset `ghost_007_002.ffd`: ...".

use std::io;

use crate::codec::FrameError;
use crate::coefficient_table::ValidationProblem;

/// A dataset error, naming the file.
#[derive(Debug, thiserror::Error)]
pub enum DatasetError {
    /// The file could not be read.
    #[error("dataset `{file}`: cannot read: {error}")]
    Read {
        /// The file.
        file: String,
        /// The I/O error.
        error: io::Error,
    },
    /// The file could not be written; an existing file is unchanged.
    #[error("dataset `{file}`: cannot write: {error}")]
    Write {
        /// The file.
        file: String,
        /// The I/O error.
        error: io::Error,
    },
    /// The file is larger than any valid dataset file.
    #[error("dataset `{file}`: file is {bytes} bytes, more than the {limit}-byte limit")]
    FileTooLarge {
        /// The file.
        file: String,
        /// Its size.
        bytes: u64,
        /// The largest valid file.
        limit: u64,
    },
    /// The container (magic, version, length, checksum) is wrong.
    #[error("dataset `{file}`: {frame}")]
    Frame {
        /// The file.
        file: String,
        /// What is wrong with the container.
        frame: FrameError,
    },
    /// The payload passed its checksum but is not a ghost dataset.
    #[error("dataset `{file}`: payload does not decode as a ghost dataset: {message}")]
    Decode {
        /// The file.
        file: String,
        /// The decoder's description.
        message: String,
    },
    /// The dataset or manifest could not be encoded.
    #[error("dataset `{file}`: cannot encode: {message}")]
    Encode {
        /// The file.
        file: String,
        /// The encoder's description.
        message: String,
    },
    /// The manifest is not valid JSON of the expected shape.
    #[error("dataset `{file}`: manifest does not parse: {message}")]
    ManifestSyntax {
        /// The manifest file.
        file: String,
        /// serde_json's description, with line and column.
        message: String,
    },
    /// The dataset or manifest decoded but breaks a rule of the format.
    #[error("dataset `{file}`: {problem}")]
    Invalid {
        /// The file.
        file: String,
        /// The broken rule.
        problem: ValidationProblem,
    },
    /// A ghost file disagrees with the manifest that lists it.
    #[error("dataset `{file}`: does not match the manifest: {problem}")]
    ManifestMismatch {
        /// The ghost file.
        file: String,
        /// The disagreement.
        problem: String,
    },
}
