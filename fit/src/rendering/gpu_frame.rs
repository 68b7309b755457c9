//! One frame on the GPU: a fitted table uploaded once to the runtime's renderer on a
//! headless device; each frame is evaluated and rasterized there and read back as a
//! linear HDR image with the renderer's quad statistics. Where the device cannot blend
//! `Rgba32Float` (`FLOAT32_BLENDABLE`), the frame is the GPU-resident tiled one with the
//! per-ghost image's interpolation and no merging: it sums every pixel in f32 whatever the
//! target's format (the per-ghost draw would sum in `Rgba16Float` and lose a few percent of
//! the energy).

use anyhow::Result;
use flarefit_runtime::gpu::{
    create_hdr_target, read_texture, sized_tiled_frame, GpuFlareRenderer, GpuFrameReadback,
    HeadlessGpu,
};
use flarefit_runtime::tiled::QuadInterpolation;
use flarefit_runtime::wgpu;
use flarefit_runtime::{FlareTable, Light, RenderSettings, TiledSettings};

use super::rendered_frame::RenderedFrame;
use super::renderer_config::RendererConfigBuilder;

/// A fitted table on a headless GPU, rendering one light per frame.
pub struct GpuFrameRenderer<'gpu> {
    gpu: &'gpu HeadlessGpu,
    renderer: GpuFlareRenderer,
    format: wgpu::TextureFormat,
}

impl<'gpu> GpuFrameRenderer<'gpu> {
    /// Uploads `table` to `gpu` with `config` (one light per frame).
    pub fn new(
        gpu: &'gpu HeadlessGpu,
        table: &FlareTable,
        config: RendererConfigBuilder,
    ) -> Result<GpuFrameRenderer<'gpu>> {
        let config = config.max_lights(1).for_device(&gpu.device);
        let renderer = GpuFlareRenderer::new(&gpu.device, table, config)?;
        Ok(GpuFrameRenderer {
            gpu,
            renderer,
            format: config.target_format,
        })
    }

    /// Whether frames go through the GPU-resident tiled frame because the target format
    /// cannot blend in f32.
    pub fn sums_through_tiled_frame(&self) -> bool {
        self.format != wgpu::TextureFormat::Rgba32Float
    }

    /// Renders `light` at `settings`' size and reads the image and statistics back.
    pub fn render(&mut self, light: &Light, settings: &RenderSettings) -> Result<RenderedFrame> {
        let prepared =
            self.renderer
                .prepare(&self.gpu.queue, std::slice::from_ref(light), settings)?;
        let target = create_hdr_target(
            &self.gpu.device,
            settings.width,
            settings.height,
            self.format,
        );
        let view = target.create_view(&Default::default());
        if self.sums_through_tiled_frame() {
            let f32_accumulation = TiledSettings {
                interpolation: QuadInterpolation::TrianglePair,
                ..TiledSettings::default()
            };
            let (_, stages) = sized_tiled_frame(
                &self.gpu.device,
                &self.gpu.queue,
                &self.renderer,
                settings,
                &f32_accumulation,
                &view,
            )?;
            let image = read_texture(&self.gpu.device, &self.gpu.queue, &target)?;
            return Ok(RenderedFrame {
                image,
                stats: stages.stats,
                light: prepared[0],
                tiled: None,
            });
        }
        let mut encoder = self.gpu.device.create_command_encoder(&Default::default());
        self.renderer.record_frame(&mut encoder, &view, true);
        self.gpu.queue.submit([encoder.finish()]);
        let image = read_texture(&self.gpu.device, &self.gpu.queue, &target)?;
        let stats = self
            .renderer
            .read_stats(&self.gpu.device, &self.gpu.queue)?;
        Ok(RenderedFrame {
            image,
            stats,
            light: prepared[0],
            tiled: None,
        })
    }
}
