//! The tables the benchmarks time: a table the user gave for a lens (matched by lens name
//! and zoom position), else one fitted now with a small timing config (5 zones over
//! 0–40°, 24² grid). Timing depends on a table's term structure, not on its accuracy.

use anyhow::Result;
use flarefit_runtime::FlareTable;
use flarefit_schemas::fit_config::{FitConfig, ZoneConfig, ZoneRefinementConfig};

use super::frame_timing::timed;
use crate::fitting::{fit_lens, FitProgress};
use crate::lens_argument::ResolvedLens;

/// The lenses of `bench render` and `bench all`.
pub const BENCH_LENSES: [&str; 3] = ["heliar-tronnier", "itoh-zoom@mid", "canon-zoom@long"];

/// The small config of tables fitted only for timing.
pub fn timing_config() -> FitConfig {
    let mut config = FitConfig::quick_preset();
    config.zones = ZoneConfig {
        min_deg: 0.0,
        max_deg: 40.0,
        count: 5,
        // Tables fitted only to time the evaluator need no added zones.
        refine: ZoneRefinementConfig {
            max_added_zones: 0,
            ..ZoneRefinementConfig::default()
        },
    };
    config.grid = 24;
    config.probe_grid = 24;
    config.search.selection_zones = 3;
    config.search.selection_samples = 400;
    config
}

/// The table among `loaded` fitted from `lens` (same name and position), or else a table
/// fitted now with [`timing_config`], with the seconds that fit took.
pub fn loaded_or_timing_table(
    loaded: &[FlareTable],
    lens: &ResolvedLens,
) -> Result<(FlareTable, Option<f64>)> {
    if let Some(table) = loaded.iter().find(|t| {
        t.header().lens_name == lens.file.name && t.header().lens_position == lens.position
    }) {
        return Ok((table.clone(), None));
    }
    let ((table, _), seconds) = timed(|| {
        Ok(fit_lens(
            &lens.file,
            lens.position.as_deref(),
            &lens.system,
            &timing_config(),
            None,
            &FitProgress::hidden(),
        )?)
    })?;
    Ok((FlareTable::new(table)?, Some(seconds)))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_timing_config_is_small_and_valid() {
        let config = timing_config();
        assert!(config.validate().is_ok());
        assert_eq!((config.zones.count, config.grid), (5, 24));
    }
}
