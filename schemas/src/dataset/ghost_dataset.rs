//! All training rays of one ghost, and its file form
//! `b"FLRFDAT\0" | version u32 | payload length u64 | payload | CRC-32` (see `codec`).

use std::path::Path;

use serde::{Deserialize, Serialize};

use super::dataset_block::DatasetBlock;
use super::dataset_error::DatasetError;
use crate::atomic_write::write_atomically;
use crate::codec::{self, BoundedReadError, FrameKind, FRAME_OVERHEAD_BYTES};
use crate::coefficient_table::{
    require, require_length, validate_wavelengths, validate_zone_angles, ValidationProblem,
};

/// Magic bytes and format version of ghost dataset files.
pub const DATASET_FRAME: FrameKind = FrameKind {
    magic: *b"FLRFDAT\0",
    // 2: eight outputs per sample (squared rim ratios rho_sq_1, rho_sq_2, rho_sq_rest replace rho).
    version: 2,
};

/// Largest payload a ghost dataset file may declare (16 GiB; one ghost at the reference
/// defaults, 241 zones × 3 wavelengths × 80² rays, is about 0.5 GB).
pub const MAX_DATASET_PAYLOAD_BYTES: u64 = 1 << 34;

/// File name extension of ghost dataset files.
pub const DATASET_FILE_EXTENSION: &str = "ffd";

/// Name used in errors for a dataset that has no file yet.
pub const IN_MEMORY_DATASET_NAME: &str = "in-memory dataset";

/// Training data of one ghost: one block per zone and wavelength.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct GhostDataset {
    /// Name of the lens prescription.
    pub lens_name: String,
    /// SHA-256 of the lens prescription file's bytes.
    pub lens_hash: [u8; 32],
    /// Reflecting interfaces `[a, b]`, `a > b`, 0-based lens-file indices counting the stop.
    pub interfaces: [u16; 2],
    /// The interface each dedicated rim-ratio output (`rho_sq_1`, `rho_sq_2`) of the samples
    /// reports, as [`crate::coefficient_table::GhostTable::rim_interfaces`].
    pub rim_interfaces: [u16; crate::coefficient_table::DEDICATED_RIM_COUNT],
    /// Wavelengths, nm, distinct.
    pub wavelengths_nm: Vec<f32>,
    /// Zone centre angles of incidence, degrees, strictly increasing, in [0, 90).
    pub zone_angles_deg: Vec<f32>,
    /// `zones × wavelengths` blocks, ordered by zone, then wavelength: block `i` has
    /// `zone = i / wavelengths`, `wavelength = i % wavelengths`.
    pub blocks: Vec<DatasetBlock>,
}

impl GhostDataset {
    /// Standard file name of this ghost's dataset, `ghost_AAA_BBB.ffd`.
    pub fn file_name(&self) -> String {
        ghost_file_name(self.interfaces)
    }

    /// The block of `zone` at `wavelength`.
    pub fn block(&self, zone: usize, wavelength: usize) -> Option<&DatasetBlock> {
        if wavelength >= self.wavelengths_nm.len() {
            return None;
        }
        self.blocks
            .get(zone * self.wavelengths_nm.len() + wavelength)
    }

    /// Reads, checks and validates the dataset at `path`.
    pub fn load(path: impl AsRef<Path>) -> Result<GhostDataset, DatasetError> {
        let path = path.as_ref();
        let file = path.display().to_string();
        let bytes = read_dataset_file(path, &file)?;
        GhostDataset::from_bytes(&bytes, &file)
    }

    /// Checks the container of `bytes`, decodes the payload and validates the dataset;
    /// errors name `name_for_errors`.
    pub fn from_bytes(bytes: &[u8], name_for_errors: &str) -> Result<GhostDataset, DatasetError> {
        let file = || name_for_errors.to_string();
        let payload =
            codec::unframe(DATASET_FRAME, bytes, MAX_DATASET_PAYLOAD_BYTES).map_err(|frame| {
                DatasetError::Frame {
                    file: file(),
                    frame,
                }
            })?;
        let dataset: GhostDataset =
            codec::decode(payload).map_err(|error| DatasetError::Decode {
                file: file(),
                message: error.to_string(),
            })?;
        dataset.validate(name_for_errors)?;
        Ok(dataset)
    }

    /// Validates and encodes the dataset into its file bytes.
    pub fn to_bytes(&self) -> Result<Vec<u8>, DatasetError> {
        self.validate(IN_MEMORY_DATASET_NAME)?;
        self.encode_unchecked(IN_MEMORY_DATASET_NAME)
    }

    /// Validates the dataset and writes it to `path` atomically; returns the bytes written
    /// (for the manifest entry).
    pub fn save(&self, path: impl AsRef<Path>) -> Result<Vec<u8>, DatasetError> {
        let path = path.as_ref();
        let file = path.display().to_string();
        self.validate(&file)?;
        let bytes = self.encode_unchecked(&file)?;
        write_atomically(path, &bytes).map_err(|error| DatasetError::Write { file, error })?;
        Ok(bytes)
    }

    /// Checks lens, interfaces, wavelengths, zones, the block order and every block.
    pub fn validate(&self, name_for_errors: &str) -> Result<(), DatasetError> {
        self.find_problem()
            .map_err(|problem| DatasetError::Invalid {
                file: name_for_errors.to_string(),
                problem,
            })
    }

    fn find_problem(&self) -> Result<(), ValidationProblem> {
        require(
            !self.lens_name.is_empty(),
            || "dataset.lens_name".into(),
            || "is empty".into(),
        )?;
        require(
            self.interfaces[0] > self.interfaces[1],
            || "dataset.interfaces".into(),
            || {
                format!(
                    "first interface {} must be after the second {}",
                    self.interfaces[0], self.interfaces[1]
                )
            },
        )?;
        validate_wavelengths("dataset", &self.wavelengths_nm)?;
        validate_zone_angles("dataset", &self.zone_angles_deg)?;
        let zones = self.zone_angles_deg.len();
        let wavelengths = self.wavelengths_nm.len();
        require_length(
            self.blocks.len(),
            zones * wavelengths,
            || "dataset.blocks".into(),
            || format!("zones {zones} × wavelengths {wavelengths}"),
        )?;
        for (index, block) in self.blocks.iter().enumerate() {
            let label = format!("dataset.blocks[{index}]");
            let (zone, wavelength) = (index / wavelengths, index % wavelengths);
            require(
                block.zone as usize == zone && block.wavelength as usize == wavelength,
                || label.clone(),
                || {
                    format!(
                        "is zone {} wavelength {}, expected zone {zone} wavelength {wavelength} (blocks go by zone, then wavelength)",
                        block.zone, block.wavelength
                    )
                },
            )?;
            block.validate(&label)?;
        }
        Ok(())
    }

    /// Frame and payload bytes, without validating first.
    pub(crate) fn encode_unchecked(&self, file: &str) -> Result<Vec<u8>, DatasetError> {
        let payload = codec::encode(self).map_err(|error| DatasetError::Encode {
            file: file.to_string(),
            message: error.to_string(),
        })?;
        Ok(codec::frame(DATASET_FRAME, &payload))
    }
}

/// Standard file name of the dataset of ghost `[a, b]`: `ghost_AAA_BBB.ffd`, so that names
/// sort in interface order.
pub fn ghost_file_name(interfaces: [u16; 2]) -> String {
    format!(
        "ghost_{:03}_{:03}.{DATASET_FILE_EXTENSION}",
        interfaces[0], interfaces[1]
    )
}

/// The bytes of a dataset file, refusing before reading a file larger than any valid one.
pub(crate) fn read_dataset_file(path: &Path, file: &str) -> Result<Vec<u8>, DatasetError> {
    let limit = MAX_DATASET_PAYLOAD_BYTES + FRAME_OVERHEAD_BYTES as u64;
    codec::read_file_at_most(path, limit).map_err(|error| match error {
        BoundedReadError::Io(error) => DatasetError::Read {
            file: file.to_string(),
            error,
        },
        BoundedReadError::TooLarge { bytes, limit } => DatasetError::FileTooLarge {
            file: file.to_string(),
            bytes,
            limit,
        },
    })
}
