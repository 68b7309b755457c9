//! `flarefit bench fit [LENS...]`: whole-lens fit time at the reference defaults (or the
//! given config), with the table size per ghost and the median sensor RMSE, side by side.

use anyhow::Result;
use clap::Args;

use super::fit_command::FitOptions;
use crate::fitting::fit_lens;
use crate::lens_argument::resolve_lens_argument;

/// The lenses of the benchmark.
pub const BENCH_FIT_LENSES: [&str; 4] = [
    "heliar-tronnier",
    "double-gauss-angenieux",
    "itoh-zoom@mid",
    "canon-zoom@long",
];

/// Arguments of `flarefit bench fit`.
#[derive(Debug, Args)]
pub struct BenchFitArguments {
    /// Lenses to fit (default: heliar-tronnier, double-gauss-angenieux, itoh-zoom@mid, canon-zoom@long).
    pub lenses: Vec<String>,
    /// Config and overrides (default preset: reference).
    #[command(flatten)]
    pub options: FitOptions,
}

/// Fits each lens and prints one row per lens.
pub fn run(arguments: &BenchFitArguments) -> Result<()> {
    let config = arguments.options.resolve(true)?;
    let lenses: Vec<String> = if arguments.lenses.is_empty() {
        BENCH_FIT_LENSES.iter().map(|s| s.to_string()).collect()
    } else {
        arguments.lenses.clone()
    };
    let threads = rayon::current_num_threads();
    println!(
        "fit benchmark: {} zones over {}–{}°, {} wavelengths, {}² grid, ≤{} terms, {threads} threads",
        config.zones.count, config.zones.min_deg, config.zones.max_deg, config.wavelengths_nm.len(), config.grid, config.search.max_terms
    );
    println!(
        "{:<24} {:>7} {:>10} {:>11} {:>12} {:>16} {:>9}",
        "lens", "ghosts", "fit s", "s / ghost", "KB / ghost", "median RMSE mm", "px@1920"
    );
    for lens in &lenses {
        let resolved = resolve_lens_argument(lens)?;
        let progress = arguments.options.progress(&resolved.system.name);
        let (table, report) = fit_lens(
            &resolved.file,
            resolved.position.as_deref(),
            &resolved.system,
            &config,
            None,
            &progress,
        )?;
        let bytes = table.to_bytes()?.len();
        let ghosts = table.ghosts.len().max(1);
        let median = report.median_sensor_rmse_mm();
        println!(
            "{:<24} {:>7} {:>10.1} {:>11.2} {:>12.1} {:>16.3e} {:>9.3}",
            resolved.system.name,
            table.ghosts.len(),
            report.seconds,
            report.seconds / ghosts as f64,
            bytes as f64 / ghosts as f64 / 1000.0,
            median,
            median / (resolved.system.sensor_size_mm[0] / 1920.0)
        );
    }
    Ok(())
}
