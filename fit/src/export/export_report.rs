//! What `flarefit export` did, for people (printed) and for tools (JSON written next to
//! the asset): what was dropped and why, the sizes and counts before and after, and the
//! budget check with the reference it used. Deterministic: no timings, no paths beyond
//! those given.

use std::path::Path;

use anyhow::{Context, Result};
use flarefit_schemas::atomic_write::write_atomically;
use flarefit_schemas::coefficient_table::CoefficientTable;
use flarefit_schemas::fit_config::{FitConfig, RimRefitConfig};
use serde::Serialize;

use super::budget_validation::GhostBudgetError;
use super::ghost_selection::DropReason;

/// Counts of a table.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct TableCounts {
    /// File bytes.
    pub bytes: usize,
    /// Ghosts.
    pub ghosts: usize,
    /// Zones.
    pub zones: usize,
    /// Wavelengths.
    pub wavelengths: usize,
    /// Terms of every output of every ghost together.
    pub terms: usize,
}

impl TableCounts {
    /// The counts of `table`.
    pub fn of(table: &CoefficientTable) -> Result<TableCounts> {
        Ok(TableCounts {
            bytes: table.byte_size()?,
            ghosts: table.ghosts.len(),
            zones: table.header.zone_count(),
            wavelengths: table.header.wavelength_count(),
            terms: table.ghosts.iter().map(|g| g.total_terms()).sum(),
        })
    }
}

/// The rim-crossing reweighting the cut squared rim ratios are refitted with: the table's
/// own `[rim_refit]` settings when its stored fit config parses, else today's defaults.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RimRefitUsed {
    /// The settings.
    pub config: RimRefitConfig,
    /// `table fit config`, or `defaults` and why the table's config was not used.
    pub source: String,
}

impl RimRefitUsed {
    /// The settings of `table`'s stored fit config.
    pub fn of_table(table: &CoefficientTable) -> RimRefitUsed {
        match FitConfig::from_toml_str(&table.header.fit_config_toml, "the table's fit config") {
            Ok(config) => RimRefitUsed {
                config: config.rim_refit,
                source: "table fit config".into(),
            },
            Err(error) => RimRefitUsed {
                config: RimRefitConfig::default(),
                source: format!("defaults ({error})"),
            },
        }
    }
}

/// One ghost of the source table.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct GhostExportEntry {
    /// Reflecting interfaces.
    pub ghost: [u16; 2],
    /// Peak energy over the scene's angles predicted by the table, τ · mm².
    pub table_energy: f64,
    /// The same traced exactly (with `--lens`).
    pub traced_energy: Option<f64>,
    /// Why it was dropped; `None` when it ships.
    pub dropped: Option<DropReason>,
    /// Terms per output before.
    pub terms_before: Vec<usize>,
    /// Terms per output in the asset (empty when dropped).
    pub terms_after: Vec<usize>,
    /// Quantization step per output in the asset (0 = exact f32).
    pub coefficient_steps: Vec<f32>,
    /// Whether its cut failed the budget check and it ships with all its terms.
    pub shipped_uncut: bool,
    /// Its measured error in the asset.
    pub error: Option<GhostBudgetError>,
}

/// The whole report.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ExportReport {
    /// Scene name.
    pub scene: String,
    /// Lens and position of the table.
    pub lens: String,
    /// What the budget was checked against: `exact tracer` or `full table`.
    pub check: String,
    /// Whether the tracer confirmed the ghost energies (`--lens`).
    pub energy_confirmed_by_tracer: bool,
    /// Whether the table's estimate alone would have dropped the same ghosts.
    pub table_estimate_agrees: Option<bool>,
    /// The scene's light angles, degrees.
    pub angle_range_deg: [f64; 2],
    /// How far the scene's widest aperture opens the stop, stop semi-apertures (the
    /// energies count only rays inside it).
    pub iris_open_fraction: f64,
    /// Whether that came from the lens's f-number (`--lens`); otherwise the full stop.
    pub iris_from_lens: bool,
    /// The light angles of the budget check, degrees.
    pub validation_angles_deg: Vec<f64>,
    /// Kept zone centres, degrees.
    pub kept_zone_angles_deg: Vec<f32>,
    /// Dropped zone centres, degrees.
    pub dropped_zone_angles_deg: Vec<f32>,
    /// Kept wavelengths, nm.
    pub kept_wavelengths_nm: Vec<f32>,
    /// Dropped wavelengths, nm.
    pub dropped_wavelengths_nm: Vec<f32>,
    /// The energy threshold, τ · mm².
    pub threshold_energy: f64,
    /// The brightest ghost's peak energy, τ · mm².
    pub brightest_energy: f64,
    /// Summed peak energy of the ghosts dropped below the threshold, τ · mm².
    pub dropped_energy: f64,
    /// The scene's budget: sensor pixels, relative τ.
    pub budget_sensor_px: f64,
    /// See `budget_sensor_px`.
    pub budget_tau_relative: f64,
    /// Largest RMS sensor error of a shipped ghost, pixels.
    pub worst_sensor_px_rmse: f64,
    /// Largest RMS relative τ error of a shipped ghost.
    pub worst_tau_relative_rmse: f64,
    /// The source table.
    pub before: TableCounts,
    /// Bytes of the asset before quantization (every cut applied, coefficients as the
    /// table stored them).
    pub after_cutting_bytes: usize,
    /// The asset.
    pub after: TableCounts,
    /// Every ghost of the source table, in its order.
    pub ghosts: Vec<GhostExportEntry>,
    /// How cut squared rim ratios were refitted towards their rim.
    pub rim_refit: RimRefitUsed,
}

impl ExportReport {
    /// Writes the report as pretty JSON, atomically.
    pub fn write_json(&self, path: &Path) -> Result<()> {
        let mut text = serde_json::to_string_pretty(self)?;
        text.push('\n');
        write_atomically(path, text.as_bytes())
            .with_context(|| format!("writing the export report {}", path.display()))
    }

    /// The lines `flarefit export` prints.
    pub fn summary_lines(&self) -> Vec<String> {
        let dropped = |reason: DropReason| {
            self.ghosts
                .iter()
                .filter(|g| g.dropped == Some(reason))
                .map(|g| format!("({},{})", g.ghost[0], g.ghost[1]))
                .collect::<Vec<_>>()
        };
        let below = dropped(DropReason::BelowThreshold);
        let capped = dropped(DropReason::OverGhostCap);
        let uncut = self.ghosts.iter().filter(|g| g.shipped_uncut).count();
        let (b, a) = (&self.before, &self.after);
        vec![
            format!(
                "{} for scene {}: light angles {:.2}°–{:.2}°",
                self.lens, self.scene, self.angle_range_deg[0], self.angle_range_deg[1]
            ),
            format!(
                "  zones: kept {} ({}°–{}°), dropped {}; wavelengths: kept {:?} nm, dropped {:?} nm",
                self.kept_zone_angles_deg.len(),
                self.kept_zone_angles_deg.first().copied().unwrap_or(0.0),
                self.kept_zone_angles_deg.last().copied().unwrap_or(0.0),
                self.dropped_zone_angles_deg.len(),
                self.kept_wavelengths_nm,
                self.dropped_wavelengths_nm
            ),
            format!(
                "  ghosts: dropped {} below the threshold {:.3e} (their summed peak energy {:.3e}; brightest {:.3e}, energies {}){}",
                below.len(),
                self.threshold_energy,
                self.dropped_energy,
                self.brightest_energy,
                if self.energy_confirmed_by_tracer { "traced" } else { "from the table" },
                if below.is_empty() { String::new() } else { format!(": {}", below.join(" ")) }
            ),
            format!(
                "  ghosts: dropped {} over the cap{}",
                capped.len(),
                if capped.is_empty() { String::new() } else { format!(": {}", capped.join(" ")) }
            ),
            format!(
                "  before: {} bytes, {} ghosts, {} zones, {} wavelengths, {} terms",
                b.bytes, b.ghosts, b.zones, b.wavelengths, b.terms
            ),
            format!(
                "  after:  {} bytes, {} ghosts, {} zones, {} wavelengths, {} terms ({:.1} % of the bytes; {} bytes with the cut ghosts stored exactly)",
                a.bytes,
                a.ghosts,
                a.zones,
                a.wavelengths,
                a.terms,
                100.0 * a.bytes as f64 / b.bytes.max(1) as f64,
                self.after_cutting_bytes
            ),
            format!(
                "  budget (against the {}): sensor RMSE worst {:.3} px of {} px, τ RMSE worst {:.4} of {} relative{}",
                self.check,
                self.worst_sensor_px_rmse,
                self.budget_sensor_px,
                self.worst_tau_relative_rmse,
                self.budget_tau_relative,
                if uncut == 0 { String::new() } else { format!("; {uncut} ghosts shipped uncut") }
            ),
        ]
    }
}
