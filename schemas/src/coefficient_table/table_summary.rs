//! The human-readable JSON summary written beside a table (`<table file name>.json`). It
//! names the SHA-256 of the table file it describes (`table_file_sha256`).

use std::path::{Path, PathBuf};

use serde_json::{json, Map, Value};

use super::coefficient_table_file::IN_MEMORY_TABLE_NAME;
use super::coefficient_table_file::{CoefficientTable, TABLE_FRAME};
use super::ghost_table::{GhostTable, NO_RIM_INTERFACE};
use super::outputs::{Output, OUTPUT_NAMES};
use super::table_error::TableError;
use crate::atomic_write::write_atomically;
use crate::codec::{content_hash, hash_to_hex};

impl CoefficientTable {
    /// Summary of the table: lens, format, zones, wavelengths, bytes, and per ghost its
    /// bytes, terms per output, RMSE statistics (mean and max over zones, output units),
    /// zone flag counts and brightness. Keys are fixed, so the same table gives the same
    /// JSON.
    pub fn to_summary_json(&self) -> Result<Value, TableError> {
        let header = &self.header;
        let mut ghosts = Vec::with_capacity(self.ghosts.len());
        for ghost in &self.ghosts {
            ghosts.push(ghost_summary(ghost)?);
        }
        Ok(json!({
            "format": "flarefit coefficient table",
            "format_version": TABLE_FRAME.version,
            "generator": header.generator,
            "lens": {
                "name": header.lens_name,
                "position": header.lens_position,
                "hash_sha256": hash_to_hex(&header.lens_hash),
            },
            "fit_config_hash_sha256": hash_to_hex(&header.fit_config_hash),
            "table_file_sha256": hash_to_hex(&content_hash(&self.encode_unchecked(IN_MEMORY_TABLE_NAME)?)),
            "bytes": self.byte_size()?,
            "zones": {
                "count": header.zone_count(),
                "range_deg": header.zone_range_deg.map(short_f32),
                "spacing_deg": short_f32(header.zone_spacing_deg),
                "added_deg": header.added_zone_angles_deg().into_iter().map(short_f32).collect::<Vec<_>>(),
            },
            "wavelengths_nm": header.wavelengths_nm.iter().copied().map(short_f32).collect::<Vec<_>>(),
            "outputs": OUTPUT_NAMES,
            "ghost_count": self.ghosts.len(),
            "rmse_max_over_ghosts": rmse_max_over_ghosts(&self.ghosts),
            "ghosts": ghosts,
        }))
    }

    /// Writes [`CoefficientTable::sidecar_text`] atomically to
    /// [`sidecar_path`]`(table_path)` and returns that path.
    pub fn write_sidecar(&self, table_path: impl AsRef<Path>) -> Result<PathBuf, TableError> {
        let path = sidecar_path(table_path.as_ref());
        let file = path.display().to_string();
        let text = self.sidecar_text(&file)?;
        write_atomically(&path, text.as_bytes())
            .map_err(|error| TableError::Write { file, error })?;
        Ok(path)
    }

    /// The sidecar's exact text: [`CoefficientTable::to_summary_json`], pretty printed,
    /// with a final line break. It is derived from the table alone, so a missing or stale
    /// sidecar can always be rewritten; `file` names it in errors.
    pub fn sidecar_text(&self, file: &str) -> Result<String, TableError> {
        let summary = self.to_summary_json()?;
        let mut text =
            serde_json::to_string_pretty(&summary).map_err(|error| TableError::Encode {
                file: file.to_string(),
                message: error.to_string(),
            })?;
        text.push('\n');
        Ok(text)
    }
}

/// The summary's path: the table's full file name with `.json` appended
/// (`heliar.fft` → `heliar.fft.json`), so it never replaces a lens file `heliar.json`.
pub fn sidecar_path(table_path: &Path) -> PathBuf {
    let mut name = table_path.as_os_str().to_os_string();
    name.push(".json");
    PathBuf::from(name)
}

fn ghost_summary(ghost: &GhostTable) -> Result<Value, TableError> {
    let bytes = ghost.byte_size().map_err(|error| TableError::Encode {
        file: IN_MEMORY_TABLE_NAME.to_string(),
        message: error.to_string(),
    })?;
    let mut terms = Map::new();
    let mut rmse = Map::new();
    for output in Output::ALL {
        let term_count = ghost.output_terms.get(output.index()).map_or(0, Vec::len);
        terms.insert(output.name().into(), json!(term_count));
        let (mean, max) = rmse_mean_and_max(ghost, output);
        rmse.insert(
            output.name().into(),
            json!({ "mean": short_f32(mean as f32), "max": short_f32(max) }),
        );
    }
    let mut flags = Map::new();
    for name in [
        "ok",
        "few_valid_samples",
        "ill_conditioned",
        "used_neighbour",
        "regularized",
    ] {
        let count = ghost
            .zone_flags
            .iter()
            .filter(|flag| flag.name() == name)
            .count();
        flags.insert(name.into(), json!(count));
    }
    let min_valid = ghost
        .valid_fraction
        .iter()
        .copied()
        .fold(f32::INFINITY, f32::min);
    let max_condition = ghost.zone_condition.iter().copied().fold(0.0f32, f32::max);
    Ok(json!({
        "interfaces": ghost.interfaces,
        "bytes": bytes,
        "monomials": ghost.monomials.len(),
        "rim_interfaces": ghost.rim_interfaces.map(|i| (i != NO_RIM_INTERFACE).then_some(i)),
        "terms_per_output": terms,
        "rmse": rmse,
        "zone_flags": flags,
        "min_valid_fraction": if min_valid.is_finite() { short_f32(min_valid) } else { Value::Null },
        "max_zone_condition": short_f32(max_condition),
        "peak_tau": short_f32(ghost.peak_tau),
        "energy_rank": short_f32(ghost.energy_rank),
    }))
}

/// Mean (f64, in zone order) and largest RMSE of `output` over the ghost's zones.
fn rmse_mean_and_max(ghost: &GhostTable, output: Output) -> (f64, f32) {
    let values: Vec<f32> = (0..ghost.zone_count())
        .filter_map(|zone| ghost.rmse_of(zone, output.index()))
        .collect();
    let max = values.iter().copied().fold(0.0f32, f32::max);
    let mean = if values.is_empty() {
        0.0
    } else {
        values.iter().map(|&value| value as f64).sum::<f64>() / values.len() as f64
    };
    (mean, max)
}

/// Per output: the largest RMSE of any ghost and zone, and the ghost it belongs to.
fn rmse_max_over_ghosts(ghosts: &[GhostTable]) -> Value {
    let mut by_output = Map::new();
    for output in Output::ALL {
        let mut worst: Option<(f32, [u16; 2])> = None;
        for ghost in ghosts {
            let (_, max) = rmse_mean_and_max(ghost, output);
            if worst.is_none_or(|(largest, _)| max > largest) {
                worst = Some((max, ghost.interfaces));
            }
        }
        let entry = match worst {
            Some((max, interfaces)) => json!({ "max": short_f32(max), "ghost": interfaces }),
            None => Value::Null,
        };
        by_output.insert(output.name().into(), entry);
    }
    Value::Object(by_output)
}

/// An f32 as the JSON number with its shortest decimal spelling (0.1, not
/// 0.10000000149011612); non-finite values become null.
fn short_f32(value: f32) -> Value {
    value
        .to_string()
        .parse::<f64>()
        .ok()
        .and_then(serde_json::Number::from_f64)
        .map_or(Value::Null, Value::Number)
}
