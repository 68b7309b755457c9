//! Every on-disk format of flarefit as serde types: lens prescription, training dataset,
//! coefficient table, fit config, scene and batch manifest. Each format is versioned and validated, and its
//! errors name the file, the field and the value.

pub mod atomic_write;
pub mod batch_manifest;
pub mod codec;
pub mod coefficient_table;
pub mod dataset;
pub mod error_text;
pub mod file_name_rule;
pub mod fit_config;
pub mod fixed_array;
pub mod input_limits;
pub mod lens;
pub mod located_error;
pub mod rule_violation;
pub mod scene;
pub mod source_location;
pub mod validated_toml;

#[cfg(test)]
mod fuzz_harness;
#[cfg(test)]
mod test_sequence;
