//! ns/ray of polynomial evaluation (CPU f64, CPU f32, GPU when an adapter exists) and of
//! the exact tracer for the same rays, measured side by side in one call so that their
//! ratios are meaningful. CPU figures are single thread; the GPU figure is the evaluation
//! stages of one frame (wall clock around a submit and a blocking poll) over the rays of
//! that frame. Software adapters (lavapipe) give ratios only. The clocks are
//! `crate::rendering::frame_timing`'s, shared with the bench commands.

use anyhow::Result;
use flarefit_runtime::gpu::HeadlessGpu;
use flarefit_runtime::{
    evaluate_ray_grids, evaluate_ray_grids_by, FlareTable, InterpolationMode, Light, PreparedLight,
    RenderSettings, RowEvaluation,
};
use serde::Serialize;

use crate::lens_argument::ResolvedLens;
use crate::rendering::frame_timing::{
    mean, repeat_measurement, run_seconds, GpuFrameTimer, WarmUp,
};
use crate::rendering::{RayGridSource, TracedSource};

/// ns per ray of each evaluator.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct EvaluationTiming {
    /// CPU evaluator in f64, one thread.
    pub cpu_f64_ns: f64,
    /// CPU evaluator in f32, one thread.
    pub cpu_f32_ns: f64,
    /// CPU evaluator in f32, one thread, one ray at a time (the reference the packets of
    /// SIMD lanes are measured against; same bits).
    pub cpu_f32_one_ray_ns: f64,
    /// GPU evaluation stages, when an adapter was found and the table fits it.
    pub gpu_ns: Option<f64>,
    /// The exact tracer over the same domains and grid, one thread.
    pub tracer_ns: f64,
    /// Why the GPU figure is missing when an adapter was given but failed.
    pub gpu_skipped: Option<String>,
}

impl EvaluationTiming {
    /// Exact tracer time over CPU f32 polynomial time.
    pub fn tracer_over_f32(&self) -> f64 {
        self.tracer_ns / self.cpu_f32_ns
    }
}

/// The angle halfway between the two zone centres of `zone_angles_deg` (increasing) around
/// `near_deg`, degrees: where the runtime blends zones (at a centre it evaluates one). The
/// even spacing alone does not find it on a refined table, whose added zones sit at the
/// even grid's midpoints. One zone: its centre; none: `near_deg`.
pub fn between_zone_centres_deg(zone_angles_deg: &[f32], near_deg: f64) -> f64 {
    match zone_angles_deg.len() {
        0 => near_deg,
        1 => zone_angles_deg[0] as f64,
        count => {
            let above = zone_angles_deg.partition_point(|&centre| (centre as f64) <= near_deg);
            let upper = above.clamp(1, count - 1);
            0.5 * (zone_angles_deg[upper - 1] as f64 + zone_angles_deg[upper] as f64)
        }
    }
}

/// Times every evaluator on `grid`² rays per ghost and wavelength of `table` for `light`
/// under the zone blend `mode`, `repeats` times each after one warm-up.
pub fn time_evaluation(
    lens: &ResolvedLens,
    table: &FlareTable,
    light: &Light,
    mode: InterpolationMode,
    grid: usize,
    repeats: usize,
    gpu: Option<&HeadlessGpu>,
) -> Result<EvaluationTiming> {
    let repeats = repeats.max(1);
    let prepared = PreparedLight::new(light, &table.header().zone_angles_deg, mode)?;
    let rays = (table.ghosts().len() * table.wavelength_count() * grid * grid).max(1) as f64;
    let single = rayon::ThreadPoolBuilder::new().num_threads(1).build()?;
    let ns_per_ray = |f: &(dyn Fn() -> Result<()> + Sync)| -> Result<f64> {
        single.install(|| {
            let seconds = run_seconds(repeats, WarmUp::OneRun, f)?;
            Ok(mean(&seconds) * 1e9 / rays)
        })
    };
    let lights = std::slice::from_ref(&prepared);
    let cpu_f64_ns = ns_per_ray(&|| Ok(drop(evaluate_ray_grids::<f64>(table, lights, grid)?)))?;
    let cpu_f32_ns = ns_per_ray(&|| Ok(drop(evaluate_ray_grids::<f32>(table, lights, grid)?)))?;
    let cpu_f32_one_ray_ns = ns_per_ray(&|| {
        Ok(drop(evaluate_ray_grids_by::<f32>(
            table,
            lights,
            grid,
            RowEvaluation::OneRayAtATime,
        )?))
    })?;
    let source = TracedSource::new(
        ResolvedLens {
            file: lens.file.clone(),
            position: lens.position.clone(),
            system: lens.system.clone(),
        },
        Some(table.clone()),
    )?;
    let tracer_ns = ns_per_ray(&|| Ok(drop(source.ray_grid(&prepared, grid)?)))?;
    let (gpu_ns, gpu_skipped) =
        match gpu.map(|g| time_gpu_evaluation(g, table, light, grid, repeats)) {
            Some(Ok(ns)) => (Some(ns / rays), None),
            Some(Err(error)) => (None, Some(format!("{error:#}"))),
            None => (None, None),
        };
    Ok(EvaluationTiming {
        cpu_f64_ns,
        cpu_f32_ns,
        cpu_f32_one_ray_ns,
        gpu_ns,
        tracer_ns,
        gpu_skipped,
    })
}

/// Mean ns of the GPU evaluation stages of one frame (every batch), after one warm-up.
pub fn time_gpu_evaluation(
    gpu: &HeadlessGpu,
    table: &FlareTable,
    light: &Light,
    grid: usize,
    repeats: usize,
) -> Result<f64> {
    let sensor = [
        table.header().sensor_width_mm,
        table.header().sensor_height_mm,
    ];
    let settings = RenderSettings::new(640, 360, sensor);
    let timer = GpuFrameTimer::new(gpu, table, light, grid, &settings)?;
    let milliseconds = repeat_measurement(repeats, WarmUp::OneRun, || timer.evaluation_ms())?;
    Ok(mean(&milliseconds) * 1e6)
}

/// Mean ms of one whole GPU frame (evaluation and rasterization, no read-back) at
/// `settings`' size, after one warm-up.
pub fn time_gpu_frame(
    gpu: &HeadlessGpu,
    table: &FlareTable,
    light: &Light,
    grid: usize,
    settings: &RenderSettings,
    repeats: usize,
) -> Result<f64> {
    let timer = GpuFrameTimer::new(gpu, table, light, grid, settings)?;
    let milliseconds = repeat_measurement(repeats, WarmUp::OneRun, || timer.frame_ms())?;
    Ok(mean(&milliseconds))
}

#[cfg(test)]
mod tests {
    use super::between_zone_centres_deg;

    /// The midpoint of the gap around the angle, refined gaps included; one zone is its
    /// own centre; past the ends, the end gap.
    #[test]
    fn the_timed_angle_lies_between_two_centres() {
        let zones = [0.0f32, 0.25, 0.375, 0.5, 1.0];
        assert_eq!(between_zone_centres_deg(&zones, 0.3), 0.3125);
        assert_eq!(between_zone_centres_deg(&zones, 0.375), 0.4375);
        assert_eq!(between_zone_centres_deg(&zones, 0.1), 0.125);
        assert_eq!(between_zone_centres_deg(&zones, 7.0), 0.75);
        assert_eq!(between_zone_centres_deg(&zones, -1.0), 0.125);
        assert_eq!(between_zone_centres_deg(&[3.0], 9.0), 3.0);
        assert_eq!(between_zone_centres_deg(&[], 9.0), 9.0);
    }
}
