//! The one timing service of `bench raster`, `bench render`, `bench all` and the
//! evaluation timing of `flarefit validate`: wall-clock runs of a closure (seconds), their
//! mean and median, and [`GpuFrameTimer`], a fitted table prepared on a headless GPU whose
//! evaluation stages or whole frames are timed one submit and blocking poll at a time
//! (milliseconds; software adapters such as lavapipe give ratios only).

use std::time::Instant;

use anyhow::{anyhow, Result};
use flarefit_runtime::gpu::{create_hdr_target, GpuFlareRenderer, HeadlessGpu};
use flarefit_runtime::wgpu;
use flarefit_runtime::{FlareTable, Light, RenderSettings};

use super::renderer_config::RendererConfigBuilder;

/// Whether a timing runs its closure once, untimed, before the timed runs (first-run
/// costs: allocation, caches, pipeline creation).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum WarmUp {
    /// Time from the first run.
    None,
    /// One untimed run first.
    OneRun,
}

/// The value of `run` and its wall-clock time, seconds.
pub fn timed<T>(run: impl FnOnce() -> Result<T>) -> Result<(T, f64)> {
    let start = Instant::now();
    let value = run()?;
    Ok((value, start.elapsed().as_secs_f64()))
}

/// The values `measure` returns in each of `runs` runs (at least one), after `warm_up`:
/// for closures that take their own time (a GPU submit, a pass's own clock).
pub fn repeat_measurement(
    runs: usize,
    warm_up: WarmUp,
    mut measure: impl FnMut() -> Result<f64>,
) -> Result<Vec<f64>> {
    if warm_up == WarmUp::OneRun {
        measure()?;
    }
    (0..runs.max(1)).map(|_| measure()).collect()
}

/// Wall-clock seconds of each of `runs` runs of `run` (at least one), after `warm_up`.
pub fn run_seconds(
    runs: usize,
    warm_up: WarmUp,
    mut run: impl FnMut() -> Result<()>,
) -> Result<Vec<f64>> {
    repeat_measurement(runs, warm_up, || {
        timed(&mut run).map(|((), seconds)| seconds)
    })
}

/// The mean of `values` (0 for none).
pub fn mean(values: &[f64]) -> f64 {
    if values.is_empty() {
        return 0.0;
    }
    values.iter().sum::<f64>() / values.len() as f64
}

/// The median of `values` (the upper one of an even count; 0 for none).
pub fn median(values: &[f64]) -> f64 {
    let mut sorted = values.to_vec();
    sorted.sort_by(f64::total_cmp);
    sorted.get(sorted.len() / 2).copied().unwrap_or(0.0)
}

/// A fitted table on a headless GPU with one light prepared, drawing into a target of the
/// settings' size: what every GPU timing measures.
pub struct GpuFrameTimer<'gpu> {
    gpu: &'gpu HeadlessGpu,
    renderer: GpuFlareRenderer,
    view: wgpu::TextureView,
}

impl<'gpu> GpuFrameTimer<'gpu> {
    /// Uploads `table` (`grid` rays per side, linear zone blend) and prepares `light` at
    /// `settings`.
    pub fn new(
        gpu: &'gpu HeadlessGpu,
        table: &FlareTable,
        light: &Light,
        grid: usize,
        settings: &RenderSettings,
    ) -> Result<GpuFrameTimer<'gpu>> {
        let config = RendererConfigBuilder::new(grid).for_device(&gpu.device);
        let mut renderer = GpuFlareRenderer::new(&gpu.device, table, config)?;
        renderer.prepare(&gpu.queue, std::slice::from_ref(light), settings)?;
        let target = create_hdr_target(
            &gpu.device,
            settings.width,
            settings.height,
            config.target_format,
        );
        let view = target.create_view(&Default::default());
        Ok(GpuFrameTimer {
            gpu,
            renderer,
            view,
        })
    }

    /// Batches the frame is evaluated and drawn in (grids beyond the storage binding limit).
    pub fn batch_count(&self) -> usize {
        self.renderer.batch_count()
    }

    /// Milliseconds of the evaluation stages of every batch (domain interpolation,
    /// grid evaluation, quad setup), one submit.
    pub fn evaluation_ms(&self) -> Result<f64> {
        self.submit_ms(&|encoder| self.renderer.record_evaluation_of_every_batch(encoder))
    }

    /// Milliseconds of one whole frame (evaluation and rasterization, cleared first; no
    /// read-back), one submit.
    pub fn frame_ms(&self) -> Result<f64> {
        self.submit_ms(&|encoder| self.renderer.record_frame(encoder, &self.view, true))
    }

    /// Wall milliseconds of recording with `record`, submitting and waiting for the device.
    fn submit_ms(&self, record: &dyn Fn(&mut wgpu::CommandEncoder)) -> Result<f64> {
        let ((), seconds) = timed(|| {
            let mut encoder = self.gpu.device.create_command_encoder(&Default::default());
            record(&mut encoder);
            self.gpu.queue.submit([encoder.finish()]);
            self.gpu
                .device
                .poll(wgpu::PollType::wait_indefinitely())
                .map_err(|e| anyhow!("GPU poll: {e}"))?;
            Ok(())
        })?;
        Ok(seconds * 1e3)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn mean_and_median_of_known_values() {
        assert_eq!(mean(&[1.0, 2.0, 6.0]), 3.0);
        assert_eq!(median(&[5.0, 1.0, 3.0]), 3.0);
        assert_eq!(median(&[4.0, 1.0, 3.0, 2.0]), 3.0);
        assert_eq!(mean(&[]), 0.0);
        assert_eq!(median(&[]), 0.0);
    }

    #[test]
    fn runs_are_counted_with_and_without_a_warm_up() {
        let mut calls = 0;
        let times = run_seconds(3, WarmUp::OneRun, || {
            calls += 1;
            Ok(())
        })
        .unwrap();
        assert_eq!((times.len(), calls), (3, 4));
        let mut calls = 0;
        let times = run_seconds(0, WarmUp::None, || {
            calls += 1;
            Ok(())
        })
        .unwrap();
        assert_eq!((times.len(), calls), (1, 1));
        assert!(times.iter().all(|&s| s >= 0.0));
        assert!(run_seconds(2, WarmUp::None, || anyhow::bail!("stop")).is_err());
    }
}
