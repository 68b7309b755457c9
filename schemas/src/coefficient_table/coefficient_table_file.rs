//! The whole table: header plus ghosts, and its file form
//! `b"FLRFTBL\0" | version u32 | payload length u64 | payload | CRC-32` (see `codec`).

use std::collections::BTreeMap;
use std::path::Path;

use serde::{Deserialize, Serialize};

use super::ghost_table::GhostTable;
use super::table_error::TableError;
use super::table_header::TableHeader;
use super::validation_problem::{require, ValidationProblem};
use crate::atomic_write::write_atomically;
use crate::codec::{self, BoundedReadError, FrameKind, FramedReadError, FRAME_OVERHEAD_BYTES};

/// Magic bytes and format version of coefficient table files.
pub const TABLE_FRAME: FrameKind = FrameKind {
    magic: *b"FLRFTBL\0",
    // 3: eight outputs per ghost (squared rim ratios rho_sq_1, rho_sq_2, rho_sq_rest replace
    // rho) and the rims they stand for. 4: zone gaps may be the spacing halved (refined
    // zones); the coefficient stream is Rice-coded in blocks of 16 zones instead of LEB128,
    // and rmse, zone_condition (bfloat16) and valid_fraction (IEEE half) take 16 bits each.
    // 5: quantized integers up to 2⁵² instead of 2²² (a coefficient too large for its step
    // keeps its f32 value instead of coarsening its output's step); same layout.
    version: 5,
};

/// Largest payload a table file may declare (1 GiB; a 312-ghost table at the reference
/// defaults is about 35 MB).
pub const MAX_TABLE_PAYLOAD_BYTES: u64 = 1 << 30;

/// Usual file name extension of a coefficient table.
pub const TABLE_FILE_EXTENSION: &str = "fft";

/// Name used in errors for a table that has no file yet.
pub const IN_MEMORY_TABLE_NAME: &str = "in-memory table";

/// A fitted coefficient table: one header, and one [`GhostTable`] per ghost with distinct
/// interface pairs.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CoefficientTable {
    /// What the ghosts share.
    pub header: TableHeader,
    /// The ghosts, in the order the fitter wrote them.
    pub ghosts: Vec<GhostTable>,
}

impl CoefficientTable {
    /// Reads, checks and validates the table at `path`.
    pub fn load(path: impl AsRef<Path>) -> Result<CoefficientTable, TableError> {
        let path = path.as_ref();
        let file_name = path.display().to_string();
        let bytes = read_bounded(path, &file_name)?;
        CoefficientTable::from_bytes(&bytes, &file_name)
    }

    /// Checks the container of `bytes` (magic, version, length, CRC), decodes the payload
    /// and validates the table; errors name `name_for_errors`.
    pub fn from_bytes(bytes: &[u8], name_for_errors: &str) -> Result<CoefficientTable, TableError> {
        let file = || name_for_errors.to_string();
        let payload =
            codec::unframe(TABLE_FRAME, bytes, MAX_TABLE_PAYLOAD_BYTES).map_err(|frame| {
                TableError::Frame {
                    file: file(),
                    frame,
                }
            })?;
        let table: CoefficientTable =
            codec::decode(payload).map_err(|error| TableError::Decode {
                file: file(),
                message: error.to_string(),
            })?;
        table.validate(name_for_errors)?;
        Ok(table)
    }

    /// Validates and encodes the table into its file bytes.
    pub fn to_bytes(&self) -> Result<Vec<u8>, TableError> {
        self.validate(IN_MEMORY_TABLE_NAME)?;
        self.encode_unchecked(IN_MEMORY_TABLE_NAME)
    }

    /// Validates the table and writes it to `path` atomically: on error an existing file
    /// is unchanged.
    pub fn save(&self, path: impl AsRef<Path>) -> Result<(), TableError> {
        let path = path.as_ref();
        let file_name = path.display().to_string();
        self.validate(&file_name)?;
        let bytes = self.encode_unchecked(&file_name)?;
        write_atomically(path, &bytes).map_err(|error| TableError::Write {
            file: file_name,
            error,
        })
    }

    /// Size of the file [`CoefficientTable::to_bytes`] writes, in bytes.
    pub fn byte_size(&self) -> Result<usize, TableError> {
        let payload = codec::encoded_size(self).map_err(|error| TableError::Encode {
            file: IN_MEMORY_TABLE_NAME.to_string(),
            message: error.to_string(),
        })?;
        Ok(payload + FRAME_OVERHEAD_BYTES)
    }

    /// The ghost reflecting at interfaces `a` then `b`.
    pub fn ghost(&self, a: u16, b: u16) -> Option<&GhostTable> {
        self.ghosts.iter().find(|ghost| ghost.interfaces == [a, b])
    }

    /// Checks the header, every ghost against it, and that no interface pair repeats.
    pub fn validate(&self, name_for_errors: &str) -> Result<(), TableError> {
        self.find_problem().map_err(|problem| TableError::Invalid {
            file: name_for_errors.to_string(),
            problem,
        })
    }

    fn find_problem(&self) -> Result<(), ValidationProblem> {
        self.header.validate()?;
        let mut first_index_of = BTreeMap::new();
        for (index, ghost) in self.ghosts.iter().enumerate() {
            let first_index = *first_index_of.entry(ghost.interfaces).or_insert(index);
            require(
                first_index == index,
                || format!("ghosts[{index}].interfaces"),
                || format!("{:?} repeats ghosts[{first_index}]", ghost.interfaces),
            )?;
            ghost.validate(&self.header)?;
        }
        Ok(())
    }

    /// Frame and payload bytes of the table, without validating it first.
    pub(crate) fn encode_unchecked(&self, file_name: &str) -> Result<Vec<u8>, TableError> {
        let payload = codec::encode(self).map_err(|error| TableError::Encode {
            file: file_name.to_string(),
            message: error.to_string(),
        })?;
        Ok(codec::frame(TABLE_FRAME, &payload))
    }
}

/// The file's bytes, refusing before reading a file that is not a regular file, is larger
/// than any valid table, or is shorter than the payload its header claims.
fn read_bounded(path: &Path, file_name: &str) -> Result<Vec<u8>, TableError> {
    codec::read_framed_file(path, TABLE_FRAME, MAX_TABLE_PAYLOAD_BYTES).map_err(|error| match error
    {
        FramedReadError::Read(BoundedReadError::Io(error)) => TableError::Read {
            file: file_name.to_string(),
            error,
        },
        FramedReadError::Read(BoundedReadError::TooLarge { bytes, limit }) => {
            TableError::FileTooLarge {
                file: file_name.to_string(),
                bytes,
                limit,
            }
        }
        FramedReadError::Frame(frame) => TableError::Frame {
            file: file_name.to_string(),
            frame,
        },
    })
}
