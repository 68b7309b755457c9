//! `manifest.json`: the index of a dataset directory written by
//! `flarefit dataset LENS --out DIR`, one entry per ghost file.

use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};

use super::dataset_error::DatasetError;
use super::ghost_dataset::{read_dataset_file, GhostDataset};
use crate::atomic_write::write_atomically;
use crate::codec::{self, BoundedReadError};
use crate::coefficient_table::{
    require, validate_wavelengths, validate_zone_angles, ValidationProblem,
};

/// File name of the manifest inside a dataset directory.
pub const MANIFEST_FILE_NAME: &str = "manifest.json";

/// Value of the manifest's `format` field.
pub const MANIFEST_FORMAT: &str = "flarefit dataset manifest";

/// Manifest version this build writes and reads.
pub const MANIFEST_VERSION: u32 = 1;

/// Largest manifest accepted, bytes.
pub const MAX_MANIFEST_BYTES: u64 = 64 << 20;

/// The manifest of a dataset directory. Hashes are written as 64 hexadecimal characters.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DatasetManifest {
    /// Always [`MANIFEST_FORMAT`].
    pub format: String,
    /// Always [`MANIFEST_VERSION`].
    pub format_version: u32,
    /// Name of the lens prescription.
    pub lens_name: String,
    /// SHA-256 of the lens prescription file's bytes.
    #[serde(with = "hex_hash")]
    pub lens_hash: [u8; 32],
    /// The dataset configuration used, as TOML text.
    pub config_toml: String,
    /// SHA-256 of `config_toml`'s bytes.
    #[serde(with = "hex_hash")]
    pub config_hash: [u8; 32],
    /// Tool and version that wrote the dataset.
    pub generator: String,
    /// Wavelengths, nm, shared by every ghost file.
    pub wavelengths_nm: Vec<f32>,
    /// Zone centre angles, degrees, shared by every ghost file.
    pub zone_angles_deg: Vec<f32>,
    /// The ghost files, sorted by interfaces.
    pub ghosts: Vec<ManifestGhost>,
}

/// One ghost file of a dataset directory.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ManifestGhost {
    /// Reflecting interfaces `[a, b]`, `a > b`.
    pub interfaces: [u16; 2],
    /// File name inside the directory (no path separators).
    pub file: String,
    /// Size of the file, bytes.
    pub bytes: u64,
    /// The CRC-32 stored at the end of the file.
    pub crc32: u32,
}

impl DatasetManifest {
    /// An empty manifest; `config_hash` is computed from `config_toml`.
    pub fn new(
        lens_name: String,
        lens_hash: [u8; 32],
        config_toml: String,
        generator: String,
        wavelengths_nm: Vec<f32>,
        zone_angles_deg: Vec<f32>,
    ) -> DatasetManifest {
        DatasetManifest {
            format: MANIFEST_FORMAT.to_string(),
            format_version: MANIFEST_VERSION,
            lens_name,
            lens_hash,
            config_hash: codec::content_hash(config_toml.as_bytes()),
            config_toml,
            generator,
            wavelengths_nm,
            zone_angles_deg,
            ghosts: Vec::new(),
        }
    }

    /// `directory/manifest.json`.
    pub fn path_in(directory: &Path) -> PathBuf {
        directory.join(MANIFEST_FILE_NAME)
    }

    /// Reads and validates `directory/manifest.json`.
    pub fn load(directory: impl AsRef<Path>) -> Result<DatasetManifest, DatasetError> {
        let path = DatasetManifest::path_in(directory.as_ref());
        let file = path.display().to_string();
        let bytes =
            codec::read_file_at_most(&path, MAX_MANIFEST_BYTES).map_err(|error| match error {
                BoundedReadError::Io(error) => DatasetError::Read {
                    file: file.clone(),
                    error,
                },
                BoundedReadError::TooLarge { bytes, limit } => DatasetError::FileTooLarge {
                    file: file.clone(),
                    bytes,
                    limit,
                },
            })?;
        DatasetManifest::from_json(&bytes, &file)
    }

    /// Parses and validates manifest JSON; errors name `name_for_errors`.
    pub fn from_json(bytes: &[u8], name_for_errors: &str) -> Result<DatasetManifest, DatasetError> {
        let manifest: DatasetManifest =
            serde_json::from_slice(bytes).map_err(|error| DatasetError::ManifestSyntax {
                file: name_for_errors.to_string(),
                message: error.to_string(),
            })?;
        manifest.validate(name_for_errors)?;
        Ok(manifest)
    }

    /// Validates the manifest and writes it atomically to `directory/manifest.json`.
    pub fn save(&self, directory: impl AsRef<Path>) -> Result<PathBuf, DatasetError> {
        let path = DatasetManifest::path_in(directory.as_ref());
        let file = path.display().to_string();
        self.validate(&file)?;
        let mut text =
            serde_json::to_string_pretty(self).map_err(|error| DatasetError::Encode {
                file: file.clone(),
                message: error.to_string(),
            })?;
        text.push('\n');
        write_atomically(&path, text.as_bytes())
            .map_err(|error| DatasetError::Write { file, error })?;
        Ok(path)
    }

    /// Saves `dataset` atomically as `directory/ghost_AAA_BBB.ffd` and records it, replacing
    /// an entry with the same interfaces; entries stay sorted by interfaces whatever order
    /// ghosts arrive in. The dataset must have this manifest's lens and sampling.
    pub fn write_ghost(
        &mut self,
        directory: impl AsRef<Path>,
        dataset: &GhostDataset,
    ) -> Result<ManifestGhost, DatasetError> {
        let file_name = dataset.file_name();
        let path = directory.as_ref().join(&file_name);
        if let Some(problem) = self.disagreement_with(dataset) {
            return Err(DatasetError::ManifestMismatch {
                file: path.display().to_string(),
                problem,
            });
        }
        let bytes = dataset.save(&path)?;
        let entry = ManifestGhost {
            interfaces: dataset.interfaces,
            file: file_name,
            bytes: bytes.len() as u64,
            crc32: stored_crc32(&bytes),
        };
        match self
            .ghosts
            .binary_search_by_key(&entry.interfaces, |ghost| ghost.interfaces)
        {
            Ok(index) => self.ghosts[index] = entry.clone(),
            Err(index) => self.ghosts.insert(index, entry.clone()),
        }
        Ok(entry)
    }

    /// Loads the ghost file recorded for `interfaces`, checking its size, CRC-32, lens and
    /// sampling against the manifest.
    pub fn load_ghost(
        &self,
        directory: impl AsRef<Path>,
        interfaces: [u16; 2],
    ) -> Result<GhostDataset, DatasetError> {
        let directory = directory.as_ref();
        let Some(entry) = self
            .ghosts
            .iter()
            .find(|ghost| ghost.interfaces == interfaces)
        else {
            return Err(DatasetError::ManifestMismatch {
                file: DatasetManifest::path_in(directory).display().to_string(),
                problem: format!("no ghost ({},{}) is listed", interfaces[0], interfaces[1]),
            });
        };
        let path = directory.join(&entry.file);
        let file = path.display().to_string();
        let mismatch = |problem: String| DatasetError::ManifestMismatch {
            file: file.clone(),
            problem,
        };
        let bytes = read_dataset_file(&path, &file)?;
        if bytes.len() as u64 != entry.bytes {
            return Err(mismatch(format!(
                "file is {} bytes, manifest says {}",
                bytes.len(),
                entry.bytes
            )));
        }
        let crc = stored_crc32(&bytes);
        if crc != entry.crc32 {
            return Err(mismatch(format!(
                "CRC-32 is {crc:#010x}, manifest says {:#010x}",
                entry.crc32
            )));
        }
        let dataset = GhostDataset::from_bytes(&bytes, &file)?;
        if dataset.interfaces != entry.interfaces {
            return Err(mismatch(format!(
                "holds ghost {:?}, manifest lists {:?}",
                dataset.interfaces, entry.interfaces
            )));
        }
        if let Some(problem) = self.disagreement_with(&dataset) {
            return Err(mismatch(problem));
        }
        Ok(dataset)
    }

    /// Checks format, version, lens, config hash, sampling, and the ghost entries (plain,
    /// distinct file names; interfaces `a > b`, strictly increasing).
    pub fn validate(&self, name_for_errors: &str) -> Result<(), DatasetError> {
        self.find_problem()
            .map_err(|problem| DatasetError::Invalid {
                file: name_for_errors.to_string(),
                problem,
            })
    }

    fn find_problem(&self) -> Result<(), ValidationProblem> {
        require(
            self.format == MANIFEST_FORMAT,
            || "manifest.format".into(),
            || format!("is {:?}, expected {MANIFEST_FORMAT:?}", self.format),
        )?;
        require(
            self.format_version == MANIFEST_VERSION,
            || "manifest.format_version".into(),
            || {
                format!(
                    "is {}, this build reads version {MANIFEST_VERSION}",
                    self.format_version
                )
            },
        )?;
        require(
            !self.lens_name.is_empty(),
            || "manifest.lens_name".into(),
            || "is empty".into(),
        )?;
        require(
            !self.generator.is_empty(),
            || "manifest.generator".into(),
            || "is empty".into(),
        )?;
        require(
            codec::content_hash(self.config_toml.as_bytes()) == self.config_hash,
            || "manifest.config_hash".into(),
            || "is not the SHA-256 of config_toml".into(),
        )?;
        validate_wavelengths("manifest", &self.wavelengths_nm)?;
        validate_zone_angles("manifest", &self.zone_angles_deg)?;
        let mut file_names = std::collections::BTreeSet::new();
        for (index, ghost) in self.ghosts.iter().enumerate() {
            let field = || format!("manifest.ghosts[{index}]");
            require(ghost.interfaces[0] > ghost.interfaces[1], field, || {
                format!(
                    "interfaces {:?}: the first must be after the second",
                    ghost.interfaces
                )
            })?;
            if index > 0 {
                let previous = self.ghosts[index - 1].interfaces;
                require(previous < ghost.interfaces, field, || {
                    format!(
                        "interfaces {:?} do not come after the previous entry's {previous:?}",
                        ghost.interfaces
                    )
                })?;
            }
            require(is_plain_file_name(&ghost.file), field, || {
                format!(
                    "file {:?} must be a plain file name inside the directory",
                    ghost.file
                )
            })?;
            require(file_names.insert(ghost.file.as_str()), field, || {
                format!("file {:?} is listed twice", ghost.file)
            })?;
        }
        Ok(())
    }

    /// How `dataset`'s lens or sampling differs from the manifest, if it does.
    fn disagreement_with(&self, dataset: &GhostDataset) -> Option<String> {
        if dataset.lens_name != self.lens_name {
            return Some(format!(
                "lens {:?}, manifest says {:?}",
                dataset.lens_name, self.lens_name
            ));
        }
        if dataset.lens_hash != self.lens_hash {
            return Some(format!(
                "lens hash {}, manifest says {}",
                codec::hash_to_hex(&dataset.lens_hash),
                codec::hash_to_hex(&self.lens_hash)
            ));
        }
        if dataset.wavelengths_nm != self.wavelengths_nm {
            return Some(format!(
                "wavelengths {:?} nm, manifest says {:?}",
                dataset.wavelengths_nm, self.wavelengths_nm
            ));
        }
        if dataset.zone_angles_deg != self.zone_angles_deg {
            return Some(format!(
                "{} zone angles from {:?}, manifest has {} from {:?}",
                dataset.zone_angles_deg.len(),
                dataset.zone_angles_deg.first(),
                self.zone_angles_deg.len(),
                self.zone_angles_deg.first()
            ));
        }
        None
    }
}

/// The CRC-32 in the last four bytes of framed file bytes (0 for fewer than four bytes).
fn stored_crc32(bytes: &[u8]) -> u32 {
    match bytes.len().checked_sub(4) {
        Some(start) => u32::from_le_bytes([
            bytes[start],
            bytes[start + 1],
            bytes[start + 2],
            bytes[start + 3],
        ]),
        None => 0,
    }
}

/// A non-empty name without path separators that is not `.`, `..` or the manifest.
fn is_plain_file_name(name: &str) -> bool {
    !name.is_empty()
        && name != "."
        && name != ".."
        && name != MANIFEST_FILE_NAME
        && !name.contains(['/', '\\', '\0'])
}

/// Serde for a SHA-256 as 64 hexadecimal characters.
mod hex_hash {
    use serde::{Deserialize, Deserializer, Serializer};

    use crate::codec::{hash_from_hex, hash_to_hex};

    pub fn serialize<S: Serializer>(hash: &[u8; 32], serializer: S) -> Result<S::Ok, S::Error> {
        serializer.serialize_str(&hash_to_hex(hash))
    }

    pub fn deserialize<'de, D: Deserializer<'de>>(deserializer: D) -> Result<[u8; 32], D::Error> {
        let text = String::deserialize(deserializer)?;
        hash_from_hex(&text).ok_or_else(|| {
            serde::de::Error::custom(format!(
                "{text:?} is not a SHA-256 in 64 hexadecimal characters"
            ))
        })
    }
}
