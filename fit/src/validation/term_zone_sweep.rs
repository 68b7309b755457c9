//! Error against run time: refit the brightest few ghosts of a lens at several term budgets
//! (at most k terms per output) and several zone spacings, and for each refit report the
//! held-out error and the ns/ray of polynomial evaluation beside the exact tracer's, then
//! mark the Pareto front of (CPU f32 ns/ray, pooled sensor RMSE in pixels).

use std::time::Instant;

use anyhow::Result;
use flarefit_runtime::gpu::HeadlessGpu;
use flarefit_runtime::{FlareTable, Light};
use flarefit_schemas::coefficient_table::CoefficientTable;
use flarefit_schemas::fit_config::FitConfig;
use indicatif::ProgressBar;
use serde::Serialize;

use super::evaluation_timing::{time_evaluation, EvaluationTiming};
use super::ghost_subset_fit::fit_ghost_subset;
use super::held_out_error::{measure_held_out_error, GhostHeldOutError, HeldOutOptions};
use super::held_out_sampling::held_out_angles_deg;
use super::pareto_front::pareto_front;
use crate::lens_argument::ResolvedLens;

/// What the sweeps refit and how they measure.
#[derive(Debug, Clone)]
pub struct SweepOptions {
    /// The config each point starts from (the table's own); points change `max_terms` or
    /// the zone count.
    pub base_config: FitConfig,
    /// Ghosts refitted, (a, b) (the brightest by energy rank).
    pub ghosts: Vec<[u16; 2]>,
    /// Training grid of the refits (rays per side).
    pub grid: usize,
    /// Term budgets of the term sweep (at most k terms per output).
    pub term_budgets: Vec<usize>,
    /// Zone counts of the zone sweep (over the base config's angle range).
    pub zone_counts: Vec<usize>,
    /// Held-out random angles per point (besides the midpoints), pupil samples, seed and
    /// resolution of the error measurement (`angles_deg` is replaced per point).
    pub held_out: HeldOutOptions,
    /// Random held-out angles added to each point's zone midpoints.
    pub random_angles: usize,
    /// Grid of the timing (rays per side) and its repeats.
    pub timing_grid: usize,
    /// Repeats of each timing.
    pub timing_repeats: usize,
}

/// Which parameter a point varies.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum SweepKind {
    /// The term budget.
    Terms,
    /// The zone spacing.
    Zones,
}

/// One refit and what it measured.
#[derive(Debug, Clone, Serialize)]
pub struct SweepPoint {
    /// What varied.
    pub kind: SweepKind,
    /// Largest number of terms per output.
    pub max_terms: usize,
    /// Zones and their spacing, degrees.
    pub zone_count: usize,
    /// Spacing between zone centres, degrees.
    pub zone_spacing_deg: f64,
    /// Mean terms per output over the refitted ghosts.
    pub mean_terms_per_output: f64,
    /// Bytes of the refitted table.
    pub table_bytes: usize,
    /// Sensor RMSE in pixels pooled over every held-out ray of the refitted ghosts.
    pub sensor_px_rmse: f64,
    /// The largest per-ghost p99 sensor error, pixels.
    pub sensor_px_p99: f64,
    /// τ relative RMSE pooled over the ghosts.
    pub tau_relative_rmse: f64,
    /// Evaluation and tracer ns/ray, side by side.
    pub timing: EvaluationTiming,
    /// Fit wall time, seconds.
    pub fit_seconds: f64,
    /// On the Pareto front of (CPU f32 ns/ray, sensor_px_rmse).
    pub on_pareto_front: bool,
}

/// Runs the term sweep, then the zone sweep, ticking `progress` once per point.
pub fn run_sweeps(
    lens: &ResolvedLens,
    options: &SweepOptions,
    gpu: Option<&HeadlessGpu>,
    progress: &ProgressBar,
) -> Result<Vec<SweepPoint>> {
    progress.set_length((options.term_budgets.len() + options.zone_counts.len()) as u64);
    let mut points = Vec::new();
    for &budget in &options.term_budgets {
        let mut config = options.base_config.clone();
        // A budget bounds every output, the sensor position and rho_sq_rest included.
        config.search.max_terms = budget;
        config.search.max_sensor_terms = budget;
        config.search.max_rest_rim_terms = budget;
        config.grid = options.grid;
        progress.set_message(format!("≤{budget} terms"));
        points.push(sweep_point(lens, options, config, SweepKind::Terms, gpu)?);
        progress.inc(1);
    }
    for &zones in &options.zone_counts {
        let mut config = options.base_config.clone();
        config.zones.count = zones;
        config.search.selection_zones = config.search.selection_zones.min(zones);
        config.grid = options.grid;
        progress.set_message(format!("{zones} zones"));
        points.push(sweep_point(lens, options, config, SweepKind::Zones, gpu)?);
        progress.inc(1);
    }
    progress.finish_and_clear();
    let costs: Vec<(f64, f64)> = points
        .iter()
        .map(|p| (p.timing.cpu_f32_ns, p.sensor_px_rmse))
        .collect();
    for (point, on_front) in points.iter_mut().zip(pareto_front(&costs)) {
        point.on_pareto_front = on_front;
    }
    Ok(points)
}

fn sweep_point(
    lens: &ResolvedLens,
    options: &SweepOptions,
    config: FitConfig,
    kind: SweepKind,
    gpu: Option<&HeadlessGpu>,
) -> Result<SweepPoint> {
    let start = Instant::now();
    let table = fit_ghost_subset(lens, &options.ghosts, &config)?;
    let fit_seconds = start.elapsed().as_secs_f64();
    let held_out = HeldOutOptions {
        angles_deg: held_out_angles_deg(
            &table.header.zone_angles_deg,
            options.random_angles,
            options.held_out.seed,
        ),
        ..options.held_out.clone()
    };
    let errors = measure_held_out_error(&lens.system, &table, &held_out)?;
    let range = table.header.zone_range_deg;
    let light = Light::white(0.5 * (range[0] + range[1]) as f64, 0.0, 1.0);
    let table_bytes = table.byte_size()?;
    let mean_terms = mean_terms_per_output(&table);
    let zone_count = table.header.zone_count();
    let zone_spacing_deg = table.header.zone_spacing_deg as f64;
    let flare = FlareTable::new(table)?;
    let timing = time_evaluation(
        lens,
        &flare,
        &light,
        flarefit_runtime::InterpolationMode::default(),
        options.timing_grid,
        options.timing_repeats,
        gpu,
    )?;
    Ok(SweepPoint {
        kind,
        max_terms: config.search.max_terms,
        zone_count,
        zone_spacing_deg,
        mean_terms_per_output: mean_terms,
        table_bytes,
        sensor_px_rmse: pooled_rmse(&errors, |e| (e.sensor_px.rmse, e.sensor_px.samples)),
        sensor_px_p99: errors.iter().map(|e| e.sensor_px.p99).fold(0.0, f64::max),
        tau_relative_rmse: pooled_rmse(&errors, |e| (e.tau_relative.rmse, e.tau_relative.samples)),
        timing,
        fit_seconds,
        on_pareto_front: false,
    })
}

/// Mean number of terms per output over every ghost and output of `table`.
pub fn mean_terms_per_output(table: &CoefficientTable) -> f64 {
    let (terms, outputs) = table.ghosts.iter().fold((0usize, 0usize), |(t, o), g| {
        (
            t + g.output_terms.iter().map(Vec::len).sum::<usize>(),
            o + g.output_terms.len(),
        )
    });
    terms as f64 / outputs.max(1) as f64
}

/// RMSE pooled over ghosts: sqrt(Σ n_g · rmse_g² / Σ n_g).
pub fn pooled_rmse(
    errors: &[GhostHeldOutError],
    of: impl Fn(&GhostHeldOutError) -> (f64, usize),
) -> f64 {
    let (sum, count) = errors.iter().fold((0.0, 0usize), |(s, n), e| {
        let (rmse, samples) = of(e);
        (s + rmse * rmse * samples as f64, n + samples)
    });
    if count == 0 {
        0.0
    } else {
        (sum / count as f64).sqrt()
    }
}
