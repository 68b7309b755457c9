//! `flarefit bench fit [LENS...]`: whole-lens fit time at the reference defaults (or the
//! given config), with the table size per ghost and the median sensor RMSE, side by side.

use anyhow::Result;
use clap::Args;
use flarefit_schemas::coefficient_table::GhostTable;

use super::fit_command::FitOptions;
use crate::fitting::fit_lens_with_tracer;
use crate::lens_argument::resolve_lens_argument;
use crate::training::TrainingTracer;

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
    /// Also fit each lens tracing ray by ray with the scalar tracer first (the baseline, in
    /// the same run), and check that both tables are the same bytes.
    #[arg(long)]
    pub scalar_baseline: bool,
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
        "fit benchmark: {} zones over {}–{}°, {} wavelengths, {}² grid, ≤{} terms per output (x_s, y_s ≤{}, rho_sq_rest ≤{}), {threads} threads",
        config.zones.count, config.zones.min_deg, config.zones.max_deg, config.wavelengths_nm.len(), config.grid, config.search.max_terms, config.search.max_sensor_terms, config.search.max_rest_rim_terms
    );
    println!(
        "{:<24} {:>7} {:>10} {:>11} {:>12} {:>16} {:>9} {:>18}",
        "lens",
        "ghosts",
        "fit s",
        "s / ghost",
        "KB / ghost",
        "median RMSE mm",
        "px@1920",
        "90%-energy px@1920"
    );
    let mut tracers = vec![TrainingTracer::fastest()];
    if arguments.scalar_baseline {
        tracers.insert(0, TrainingTracer::Scalar);
    }
    for lens in &lenses {
        let resolved = resolve_lens_argument(lens)?;
        let mut baseline: Option<(Vec<u8>, f64)> = None;
        for &tracer in &tracers {
            let progress = arguments.options.progress(&resolved.system.name);
            let (table, report) = fit_lens_with_tracer(
                &resolved.file,
                resolved.position.as_deref(),
                &resolved.system,
                &config,
                None,
                &progress,
                tracer,
            )?;
            let encode_start = std::time::Instant::now();
            let encoded = table.to_bytes()?;
            let mut phases = report.phases;
            phases.write_s = encode_start.elapsed().as_secs_f64();
            let bytes = encoded.len();
            let ghosts = table.ghosts.len().max(1);
            let median = report.median_sensor_rmse_mm();
            let bright = brightest_ghosts_carrying(&table.ghosts, ENERGY_SHARE);
            let bright_worst_median_mm = report
                .ghosts
                .iter()
                .filter(|(interfaces, _)| bright.contains(interfaces))
                .map(|(_, ghost)| ghost.median_sensor_rmse_mm)
                .fold(0.0, f64::max);
            let label = match tracer {
                TrainingTracer::Scalar => format!("{} (scalar)", resolved.system.name),
                TrainingTracer::Packets(lanes) => {
                    format!("{} ({})", resolved.system.name, lanes.name())
                }
            };
            println!(
                "{:<24} {:>7} {:>10.1} {:>11.2} {:>12.1} {:>16.3e} {:>9.3} {:>18.3}",
                label,
                table.ghosts.len(),
                report.seconds,
                report.seconds / ghosts as f64,
                bytes as f64 / ghosts as f64 / 1000.0,
                median,
                median / (resolved.system.sensor_size_mm[0] / 1920.0),
                bright_worst_median_mm / (resolved.system.sensor_size_mm[0] / 1920.0)
            );
            println!(
                "  phases: {} (write = encode only)",
                phases.summary(threads)
            );
            match &baseline {
                Some((baseline_bytes, baseline_seconds)) => {
                    if *baseline_bytes != encoded {
                        anyhow::bail!(
                            "{}: the packet tracer's table differs from the scalar tracer's",
                            resolved.system.name
                        );
                    }
                    println!(
                        "  same table bytes as the scalar baseline; fit {:.2}x faster",
                        baseline_seconds / report.seconds
                    );
                }
                None => baseline = Some((encoded, report.seconds)),
            }
        }
    }
    println!(
        "90%-energy px: the worst per-ghost median sensor RMSE among the brightest ghosts that \
         together carry {:.0} % of the energy rank",
        ENERGY_SHARE * 100.0
    );
    Ok(())
}

/// Share of the summed energy rank that the accuracy target is stated on.
pub const ENERGY_SHARE: f64 = 0.9;

/// The interfaces of the fewest brightest ghosts whose energy ranks sum to at least
/// `share` of the total (all ghosts when the total is 0).
pub fn brightest_ghosts_carrying(ghosts: &[GhostTable], share: f64) -> Vec<[u16; 2]> {
    let mut order: Vec<&GhostTable> = ghosts.iter().collect();
    order.sort_by(|a, b| {
        b.energy_rank
            .total_cmp(&a.energy_rank)
            .then(a.interfaces.cmp(&b.interfaces))
    });
    let total: f64 = order.iter().map(|g| g.energy_rank as f64).sum();
    if total <= 0.0 {
        return order.iter().map(|g| g.interfaces).collect();
    }
    let mut carried = 0.0;
    let mut chosen = Vec::new();
    for ghost in order {
        if carried >= share * total {
            break;
        }
        carried += ghost.energy_rank as f64;
        chosen.push(ghost.interfaces);
    }
    chosen
}
