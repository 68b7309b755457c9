//! The versioned training-data format written by `flarefit dataset LENS --out DIR`: one
//! file per ghost (`ghost_AAA_BBB.ffd`, so generation streams ghost by ghost) and a
//! `manifest.json` listing them.
//!
//! Ghost file layout: `b"FLRFDAT\0" | format version u32 (1) | payload length u64 |
//! payload | CRC-32 u32` of everything before it, little endian; the payload is the bincode
//! encoding (see [`crate::codec`]) of [`GhostDataset`]. Numbers stay f64: the data feeds
//! the f64 fitter. Loading follows the coefficient table's discipline: size, magic,
//! version, length, CRC, bounded decode, then semantic validation, each failure a
//! [`DatasetError`] naming the file and field.

mod dataset_block;
mod dataset_error;
mod dataset_manifest;
mod dataset_sample;
mod ghost_dataset;

#[cfg(test)]
mod test_datasets;
#[cfg(test)]
mod tests_dataset;
#[cfg(test)]
mod tests_dataset_corruption;
#[cfg(test)]
mod tests_manifest;

pub use crate::coefficient_table::SamplingDomain;
pub use dataset_block::{DatasetBlock, INPUT_TOLERANCE};
pub use dataset_error::DatasetError;
pub use dataset_manifest::{
    DatasetManifest, ManifestGhost, MANIFEST_FILE_NAME, MANIFEST_FORMAT, MANIFEST_VERSION,
    MAX_MANIFEST_BYTES,
};
pub use dataset_sample::{DatasetSample, InvalidReason, SampleClass};
pub use ghost_dataset::{
    ghost_file_name, GhostDataset, DATASET_FILE_EXTENSION, DATASET_FRAME, IN_MEMORY_DATASET_NAME,
    MAX_DATASET_PAYLOAD_BYTES,
};
