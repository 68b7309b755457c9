//! The engine-facing GPU renderer: created with the engine's device, it records the four
//! passes into the engine's encoder and draws into the engine's texture view.

use super::super::gpu_layout::{FrameUniform, LightParameters, RasterUniform, RAY_BYTES};
use super::super::gpu_table::GpuTable;
use super::domain_interpolation_stage::DomainInterpolationStage;
use super::frame_buffers::{BufferSizes, PerGhostBuffers};
use super::ghost_raster_stage::GhostRasterStage;
use super::grid_evaluation_stage::GridEvaluationStage;
use super::quad_setup_stage::QuadSetupStage;
use super::slot_batch::{slot_batches, SlotBatch};
use super::{MAX_WORKGROUPS, WORKGROUP};
use crate::flare_table::FlareTable;
use crate::grid_evaluation::check_grid_size;
use crate::light::Light;
use crate::prepared_light::{prepare_lights, PreparedLight};
use crate::render_settings::RenderSettings;
use crate::runtime_error::RuntimeError;
use crate::spectral_weights::SpectralWeights;
use crate::zone_interpolation::InterpolationMode;

/// How a [`GpuFlareRenderer`] is built.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GpuRendererConfig {
    /// Rays per side of every grid, G.
    pub grid_size: usize,
    /// Most lights per frame (buffers are sized for it).
    pub max_lights: usize,
    /// Format of the HDR texture drawn into (`Rgba16Float`; `Rgba32Float` needs the device
    /// feature `FLOAT32_BLENDABLE`).
    pub target_format: wgpu::TextureFormat,
    /// Zone blend of the coefficients.
    pub interpolation: InterpolationMode,
    /// Largest ray buffer to allocate, bytes (`None`: the device's storage binding limit);
    /// grids that do not fit are evaluated and drawn in batches by
    /// [`GpuFlareRenderer::record_frame`].
    pub max_ray_buffer_bytes: Option<u64>,
}

impl GpuRendererConfig {
    /// `grid_size` rays per side, `max_lights` lights, drawing into `target_format`, linear
    /// zone blend, ray buffer up to the device limit.
    pub fn new(
        grid_size: usize,
        max_lights: usize,
        target_format: wgpu::TextureFormat,
    ) -> GpuRendererConfig {
        GpuRendererConfig {
            grid_size,
            max_lights,
            target_format,
            interpolation: InterpolationMode::default(),
            max_ray_buffer_bytes: None,
        }
    }
}

/// The table on the GPU, the buffers the stages share and the four stages.
pub struct GpuFlareRenderer {
    /// The uploaded table, held for the buffers the stages' bind groups read.
    _uploaded_table: GpuTable,
    config: GpuRendererConfig,
    ghost_count: u32,
    wavelength_count: u32,
    zone_count: u32,
    zone_angles_deg: Vec<f32>,
    spectral: SpectralWeights,
    buffers: PerGhostBuffers,
    interpolation: DomainInterpolationStage,
    evaluation: GridEvaluationStage,
    quad_setup: QuadSetupStage,
    raster: GhostRasterStage,
    batches: Vec<SlotBatch>,
    batch_slots: u32,
    active_lights: u32,
}

impl GpuFlareRenderer {
    /// Uploads `table` and builds the pipelines on `device`.
    pub fn new(
        device: &wgpu::Device,
        table: &FlareTable,
        config: GpuRendererConfig,
    ) -> Result<GpuFlareRenderer, RuntimeError> {
        check_grid_size(config.grid_size)?;
        if config.max_lights == 0 {
            return Err(RuntimeError::setting("max_lights", 0, "must be at least 1"));
        }
        let uploaded = GpuTable::upload(device, table)?;
        let ghost_count = table.ghosts().len() as u32;
        let wavelength_count = table.wavelength_count() as u32;
        let slots = ghost_count as u64 * wavelength_count as u64;
        let batch_slots = batch_slots(device, &config, ghost_count, slots)?;
        let batches = slot_batches(slots, batch_slots);
        let spectral = SpectralWeights::new(&table.header().wavelengths_nm);
        let buffers = PerGhostBuffers::new(
            device,
            &spectral,
            &BufferSizes {
                grid_size: config.grid_size as u64,
                lights: config.max_lights as u64,
                ghosts: ghost_count as u64,
                batch_slots,
                batch_count: batches.len() as u64,
            },
        );
        Ok(GpuFlareRenderer {
            interpolation: DomainInterpolationStage::new(device, &buffers, &uploaded),
            evaluation: GridEvaluationStage::new(device, &buffers, &uploaded, &batches),
            quad_setup: QuadSetupStage::new(device, &buffers, &batches),
            raster: GhostRasterStage::new(device, &buffers, &batches, config.target_format),
            _uploaded_table: uploaded,
            config,
            ghost_count,
            wavelength_count,
            zone_count: table.header().zone_count() as u32,
            zone_angles_deg: table.header().zone_angles_deg.clone(),
            spectral,
            buffers,
            batches,
            batch_slots: batch_slots as u32,
            active_lights: 0,
        })
    }

    /// Resolves `lights` (at most `max_lights`; angles outside the zones are clamped and
    /// reported in the result) and writes this frame's parameters with `queue`; `settings`
    /// must describe the texture later drawn into.
    pub fn prepare(
        &mut self,
        queue: &wgpu::Queue,
        lights: &[Light],
        settings: &RenderSettings,
    ) -> Result<Vec<PreparedLight>, RuntimeError> {
        settings.validate()?;
        if lights.len() > self.config.max_lights {
            return Err(RuntimeError::setting(
                "lights",
                lights.len(),
                format!("more than max_lights = {}", self.config.max_lights),
            ));
        }
        let prepared = prepare_lights(lights, &self.zone_angles_deg, self.config.interpolation)?;
        let parameters: Vec<LightParameters> = prepared
            .iter()
            .map(|light| {
                let [cos, sin] = light.rotation();
                let c = light.light.colour;
                LightParameters {
                    zones: light.weights.zones,
                    weights: light.weights.weights.map(|w| w as f32),
                    fallback_weights: light.weights.fallback_weights.map(|w| w as f32),
                    domain_zones: light.weights.domain_zones,
                    domain_weights: light.weights.domain_weights.map(|w| w as f32),
                    rotation: [cos as f32, sin as f32],
                    entrance_irradiance: light.entrance_irradiance() as f32,
                    padding: 0.0,
                    colour: [c[0], c[1], c[2], 0.0],
                }
            })
            .collect();
        if !parameters.is_empty() {
            queue.write_buffer(&self.buffers.lights, 0, bytemuck::cast_slice(&parameters));
        }
        for (index, batch) in self.batches.iter().enumerate() {
            let frame = FrameUniform {
                light_count: prepared.len() as u32,
                ghost_count: self.ghost_count,
                wavelength_count: self.wavelength_count,
                grid_size: self.config.grid_size as u32,
                zone_count: self.zone_count,
                unused: 0,
                slot_count: self.ghost_count * self.wavelength_count,
                min_quad_area_mm2: settings.min_quad_area_mm2(),
                slot_base: batch.slot_base,
                batch_slot_count: batch.slot_count,
                padding: [0; 2],
            };
            queue.write_buffer(
                &self.buffers.frame,
                index as u64 * self.buffers.frame_stride,
                bytemuck::bytes_of(&frame),
            );
        }
        let masks = settings.masks();
        let raster = RasterUniform {
            size_px: [settings.width as f32, settings.height as f32],
            centre_px: settings.mapping.centre_px,
            mm_per_pixel: settings.mapping.mm_per_pixel,
            blades: masks.blades,
            rotation_rad: masks.rotation_rad,
            roundness: masks.roundness,
            opening: masks.opening,
            iris_softness: masks.iris_softness,
            rho_fade_width: masks.rho_fade_width,
            padding: 0.0,
        };
        queue.write_buffer(&self.buffers.raster, 0, bytemuck::bytes_of(&raster));
        self.active_lights = prepared.len() as u32;
        Ok(prepared)
    }

    /// Records the whole frame into `encoder`: stage 1, then for each batch of grids
    /// stages 2–3 and stage 4 drawing additively into `target` (of the configured format
    /// and the size given to [`GpuFlareRenderer::prepare`]), cleared to black first when
    /// `clear` is set.
    pub fn record_frame(
        &self,
        encoder: &mut wgpu::CommandEncoder,
        target: &wgpu::TextureView,
        clear: bool,
    ) {
        self.record_interpolation(encoder);
        for index in 0..self.batches.len() {
            self.record_batch_evaluation(encoder, index);
            self.record_batch_rasterization(encoder, index, target, clear && index == 0);
        }
    }

    /// Records stages 1–3 (domain interpolation, grid evaluation, quad setup) into `encoder`,
    /// leaving every ray grid in [`GpuFlareRenderer::ray_buffer`]; needs a single batch
    /// ([`GpuFlareRenderer::batch_count`] = 1), else use [`GpuFlareRenderer::record_frame`].
    pub fn record_evaluation(
        &self,
        encoder: &mut wgpu::CommandEncoder,
    ) -> Result<(), RuntimeError> {
        self.single_batch()?;
        self.record_interpolation(encoder);
        self.record_batch_evaluation(encoder, 0);
        Ok(())
    }

    /// Records stage 4 after [`GpuFlareRenderer::record_evaluation`] (single batch only).
    pub fn record_rasterization(
        &self,
        encoder: &mut wgpu::CommandEncoder,
        target: &wgpu::TextureView,
        clear: bool,
    ) -> Result<(), RuntimeError> {
        self.single_batch()?;
        self.record_batch_rasterization(encoder, 0, target, clear);
        Ok(())
    }

    /// Records stages 1–3 of every batch, without drawing: what evaluation costs per frame
    /// (benchmarks); the ray buffer then holds the last batch only.
    pub fn record_evaluation_of_every_batch(&self, encoder: &mut wgpu::CommandEncoder) {
        self.record_interpolation(encoder);
        for index in 0..self.batches.len() {
            self.record_batch_evaluation(encoder, index);
        }
    }

    /// Number of batches the grids are evaluated and drawn in (1 when every grid of every
    /// light fits one storage binding).
    pub fn batch_count(&self) -> usize {
        self.batches.len()
    }

    fn single_batch(&self) -> Result<(), RuntimeError> {
        match self.batches.as_slice() {
            [_] => Ok(()),
            _ => Err(RuntimeError::GpuCapacity {
                what: "grids per storage binding (use record_frame, which draws in batches)"
                    .to_string(),
                value: (self.ghost_count * self.wavelength_count) as u64,
                limit: self.batch_slots as u64,
            }),
        }
    }

    fn record_interpolation(&self, encoder: &mut wgpu::CommandEncoder) {
        encoder.clear_buffer(&self.buffers.counters, 0, None);
        if self.active_lights == 0 {
            return;
        }
        self.interpolation
            .record(encoder, self.ghost_count, self.active_lights);
    }

    /// Records stages 1 and 2 (interpolation, grid evaluation) of the single batch, for the
    /// tiled frame that replaces stages 3 and 4.
    pub(crate) fn record_ray_evaluation(&self, encoder: &mut wgpu::CommandEncoder) {
        self.record_interpolation(encoder);
        if let (Some(batch), true) = (self.batches.first(), self.active_lights > 0) {
            let mut pass = evaluation_pass(encoder);
            self.evaluation.record(
                &mut pass,
                0,
                batch,
                self.config.grid_size as u32,
                self.active_lights,
            );
        }
    }

    fn record_batch_evaluation(&self, encoder: &mut wgpu::CommandEncoder, index: usize) {
        if self.active_lights == 0 {
            return;
        }
        let (batch, n) = (&self.batches[index], self.config.grid_size as u32);
        let mut pass = evaluation_pass(encoder);
        self.evaluation
            .record(&mut pass, index, batch, n, self.active_lights);
        self.quad_setup
            .record(&mut pass, index, batch, n, self.active_lights);
    }

    fn record_batch_rasterization(
        &self,
        encoder: &mut wgpu::CommandEncoder,
        index: usize,
        target: &wgpu::TextureView,
        clear: bool,
    ) {
        self.raster.record(
            encoder,
            index,
            &self.batches[index],
            self.config.grid_size as u32,
            self.active_lights,
            target,
            clear,
        );
    }

    /// The ray buffer: `Ray { sensor_mm: vec2, stop: vec2, tau, rho }` (24 bytes) per ray,
    /// in the order of [`crate::RayGrid`].
    pub fn ray_buffer(&self) -> &wgpu::Buffer {
        &self.buffers.rays
    }

    /// The quad gain buffer: 1 / sensor area (mm⁻²) per quad, 0 when culled.
    pub fn gain_buffer(&self) -> &wgpu::Buffer {
        &self.buffers.gains
    }

    /// The quad counters: quads, drawn, degenerate, folded, culled (5 × u32).
    pub fn counter_buffer(&self) -> &wgpu::Buffer {
        &self.buffers.counters
    }

    /// Bytes of the rays of the lights of the last [`GpuFlareRenderer::prepare`] in the
    /// ray buffer (every grid when there is one batch, else the last batch's).
    pub fn active_ray_bytes(&self) -> u64 {
        let n = self.config.grid_size as u64;
        let slots = self.batches.last().map_or(0, |batch| batch.slot_count) as u64;
        self.active_lights as u64 * slots * n * n * RAY_BYTES
    }

    /// The configuration.
    pub fn config(&self) -> &GpuRendererConfig {
        &self.config
    }

    /// The RGB weights of the table's wavelengths.
    pub fn spectral_weights(&self) -> &SpectralWeights {
        &self.spectral
    }

    /// The spectral weight buffer (kept alive for the bind groups).
    pub fn spectral_buffer(&self) -> &wgpu::Buffer {
        &self.buffers.spectral_rgb
    }

    /// Ghosts × wavelengths: the grids of one light.
    pub fn slot_count(&self) -> u32 {
        self.ghost_count * self.wavelength_count
    }

    /// The per-batch `Frame` uniforms (batch k at k × the uniform offset alignment).
    pub(crate) fn frame_buffer(&self) -> &wgpu::Buffer {
        &self.buffers.frame
    }

    /// The `Raster` uniform (image size, sensor mapping, iris).
    pub(crate) fn raster_buffer(&self) -> &wgpu::Buffer {
        &self.buffers.raster
    }

    /// The `LightParameters` of the prepared lights.
    pub(crate) fn light_buffer(&self) -> &wgpu::Buffer {
        &self.buffers.lights
    }

    /// The blended domain buffer (stage 1's output): `(x_min, x_max, y_min, y_max)` mm per
    /// light and ghost, `[light][ghost]`.
    pub fn blended_domain_buffer(&self) -> &wgpu::Buffer {
        &self.buffers.blended_domains
    }
}

fn evaluation_pass(encoder: &mut wgpu::CommandEncoder) -> wgpu::ComputePass<'_> {
    encoder.begin_compute_pass(&wgpu::ComputePassDescriptor {
        label: Some("flarefit grid evaluation"),
        timestamp_writes: None,
    })
}

/// Grids per batch: as many as the ray buffer of every light holds under the device's
/// storage binding limit (and `config.max_ray_buffer_bytes`), after checking every
/// dispatch against the per-dimension workgroup limit.
fn batch_slots(
    device: &wgpu::Device,
    config: &GpuRendererConfig,
    ghost_count: u32,
    slots: u64,
) -> Result<u64, RuntimeError> {
    let n = config.grid_size as u64;
    let lights = config.max_lights as u64;
    let limits = device.limits();
    let dispatch_checks = [
        ("ghosts", ghost_count as u64),
        ("ghosts × wavelengths", slots),
        ("lights", lights),
        ("workgroups of one grid", (n * n).div_ceil(WORKGROUP as u64)),
    ];
    for (what, value) in dispatch_checks {
        if value > MAX_WORKGROUPS as u64 {
            return Err(RuntimeError::GpuCapacity {
                what: what.to_string(),
                value,
                limit: MAX_WORKGROUPS as u64,
            });
        }
    }
    let limit = limits
        .max_storage_buffer_binding_size
        .min(limits.max_buffer_size);
    let bytes_per_slot = lights * n * n * RAY_BYTES;
    let ray_limit = config
        .max_ray_buffer_bytes
        .map_or(limit, |cap| cap.min(limit));
    let batch_slots = (ray_limit / bytes_per_slot).min(slots);
    if batch_slots == 0 {
        return Err(RuntimeError::GpuCapacity {
            what: "ray buffer bytes of one grid for every light".to_string(),
            value: bytes_per_slot,
            limit: ray_limit,
        });
    }
    Ok(batch_slots)
}
