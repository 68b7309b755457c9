//! The engine-facing GPU renderer: created with the engine's device, it records the four
//! passes into the engine's encoder and draws into the engine's texture view.

use std::borrow::Cow;

use wgpu::util::DeviceExt;

use super::gpu_layout::{FrameUniform, LightParameters, RasterUniform, RAY_BYTES};
use super::gpu_table::GpuTable;
use super::shader_sources;
use crate::cpu_evaluator::check_grid_size;
use crate::flare_table::FlareTable;
use crate::light::Light;
use crate::prepared_light::{prepare_lights, PreparedLight};
use crate::render_settings::RenderSettings;
use crate::runtime_error::RuntimeError;
use crate::spectral_weights::SpectralWeights;
use crate::zone_interpolation::InterpolationMode;

/// Invocations per workgroup of every compute stage.
const WORKGROUP: u32 = 64;
/// Most workgroups per dispatch dimension.
const MAX_WORKGROUPS: u32 = 65_535;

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
            interpolation: InterpolationMode::Linear,
            max_ray_buffer_bytes: None,
        }
    }
}

/// The table on the GPU and the pipelines of the four stages.
pub struct GpuFlareRenderer {
    table: GpuTable,
    config: GpuRendererConfig,
    ghost_count: u32,
    wavelength_count: u32,
    zone_count: u32,
    zone_angles_deg: Vec<f32>,
    spectral: SpectralWeights,
    frame: wgpu::Buffer,
    raster: wgpu::Buffer,
    lights: wgpu::Buffer,
    spectral_rgb: wgpu::Buffer,
    blended: wgpu::Buffer,
    blended_domains: wgpu::Buffer,
    rays: wgpu::Buffer,
    gains: wgpu::Buffer,
    counters: wgpu::Buffer,
    interpolation_pipeline: wgpu::ComputePipeline,
    evaluation_pipeline: wgpu::ComputePipeline,
    quad_pipeline: wgpu::ComputePipeline,
    raster_pipeline: wgpu::RenderPipeline,
    interpolation_group: wgpu::BindGroup,
    batches: Vec<SlotBatch>,
    batch_slots: u32,
    frame_stride: u64,
    active_lights: u32,
}

/// The grids (ghost × wavelength slots) evaluated and drawn together: as many as the ray
/// buffer holds under the device's storage binding limit.
struct SlotBatch {
    slot_base: u32,
    slot_count: u32,
    evaluation_group: wgpu::BindGroup,
    quad_group: wgpu::BindGroup,
    raster_group: wgpu::BindGroup,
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
        let n = config.grid_size as u64;
        let lights = config.max_lights as u64;
        let limits = device.limits();
        let dispatch_checks = [
            ("ghosts", ghost_count as u64),
            ("ghosts × wavelengths", slots),
            ("lights", lights),
            ("workgroups of one grid", (n * n).div_ceil(WORKGROUP as u64)),
            (
                "workgroups of one ghost's coefficients",
                (uploaded.largest_ghost_block as u64).div_ceil(WORKGROUP as u64),
            ),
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
        let sizes = [(
            "blended coefficient bytes",
            lights * uploaded.blended_stride as u64 * 4,
        )];
        for (what, value) in sizes {
            if value > limit {
                return Err(RuntimeError::GpuCapacity {
                    what: what.to_string(),
                    value,
                    limit,
                });
            }
        }
        let storage = |label: &str, size: u64, extra: wgpu::BufferUsages| {
            device.create_buffer(&wgpu::BufferDescriptor {
                label: Some(label),
                size: size.max(16),
                usage: wgpu::BufferUsages::STORAGE | extra,
                mapped_at_creation: false,
            })
        };
        let copy = wgpu::BufferUsages::COPY_SRC | wgpu::BufferUsages::COPY_DST;
        let batch_count = slots.div_ceil(batch_slots);
        let frame_stride = (std::mem::size_of::<FrameUniform>() as u64)
            .next_multiple_of(limits.min_uniform_buffer_offset_alignment as u64);
        let frame = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("flarefit frame"),
            size: frame_stride * batch_count,
            usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        let raster = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("flarefit raster"),
            size: std::mem::size_of::<RasterUniform>() as u64,
            usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        let light_buffer = storage(
            "flarefit lights",
            lights * std::mem::size_of::<LightParameters>() as u64,
            wgpu::BufferUsages::COPY_DST,
        );
        let spectral = SpectralWeights::new(&table.header().wavelengths_nm);
        let spectral_words: Vec<[f32; 4]> = spectral
            .rgb
            .iter()
            .map(|c| [c[0], c[1], c[2], 0.0])
            .collect();
        let spectral_rgb = device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
            label: Some("flarefit spectral weights"),
            contents: bytemuck::cast_slice(&spectral_words),
            usage: wgpu::BufferUsages::STORAGE,
        });
        let blended = storage(
            "flarefit blended coefficients",
            lights * uploaded.blended_stride as u64 * 4,
            copy,
        );
        let blended_domains = storage(
            "flarefit blended domains",
            lights * ghost_count as u64 * 16,
            copy,
        );
        let rays = storage(
            "flarefit rays",
            lights * batch_slots * n * n * RAY_BYTES,
            copy,
        );
        let gains = storage(
            "flarefit quad gains",
            lights * batch_slots * (n - 1) * (n - 1) * 4,
            copy,
        );
        let counters = storage("flarefit quad counters", 5 * 4, copy);

        let module = |label: &str, source: &'static str| {
            device.create_shader_module(wgpu::ShaderModuleDescriptor {
                label: Some(label),
                source: wgpu::ShaderSource::Wgsl(Cow::Borrowed(source)),
            })
        };
        let compute = |label: &str, source: &'static str| {
            let shader = module(label, source);
            device.create_compute_pipeline(&wgpu::ComputePipelineDescriptor {
                label: Some(label),
                layout: None,
                module: &shader,
                entry_point: Some("main"),
                compilation_options: Default::default(),
                cache: None,
            })
        };
        let interpolation_pipeline = compute(
            "flarefit coefficient interpolation",
            shader_sources::COEFFICIENT_INTERPOLATION,
        );
        let evaluation_pipeline =
            compute("flarefit grid evaluation", shader_sources::GRID_EVALUATION);
        let quad_pipeline = compute("flarefit quad setup", shader_sources::QUAD_SETUP);
        let raster_shader = module("flarefit ghost raster", shader_sources::GHOST_RASTER);
        let additive = wgpu::BlendComponent {
            src_factor: wgpu::BlendFactor::One,
            dst_factor: wgpu::BlendFactor::One,
            operation: wgpu::BlendOperation::Add,
        };
        let raster_pipeline = device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
            label: Some("flarefit ghost raster"),
            layout: None,
            vertex: wgpu::VertexState {
                module: &raster_shader,
                entry_point: Some("vertex_main"),
                compilation_options: Default::default(),
                buffers: &[],
            },
            primitive: wgpu::PrimitiveState {
                topology: wgpu::PrimitiveTopology::TriangleList,
                cull_mode: None,
                ..Default::default()
            },
            depth_stencil: None,
            multisample: wgpu::MultisampleState::default(),
            fragment: Some(wgpu::FragmentState {
                module: &raster_shader,
                entry_point: Some("fragment_main"),
                compilation_options: Default::default(),
                targets: &[Some(wgpu::ColorTargetState {
                    format: config.target_format,
                    blend: Some(wgpu::BlendState {
                        color: additive,
                        alpha: additive,
                    }),
                    write_mask: wgpu::ColorWrites::ALL,
                })],
            }),
            multiview_mask: None,
            cache: None,
        });
        let frame_size = wgpu::BufferSize::new(std::mem::size_of::<FrameUniform>() as u64);
        let frame_of = |batch: u64| {
            wgpu::BindingResource::Buffer(wgpu::BufferBinding {
                buffer: &frame,
                offset: batch * frame_stride,
                size: frame_size,
            })
        };
        let group =
            |label: &str, layout: wgpu::BindGroupLayout, batch: u64, buffers: &[&wgpu::Buffer]| {
                let entries: Vec<wgpu::BindGroupEntry> =
                    std::iter::once(wgpu::BindGroupEntry {
                        binding: 0,
                        resource: frame_of(batch),
                    })
                    .chain(buffers.iter().enumerate().map(|(binding, buffer)| {
                        wgpu::BindGroupEntry {
                            binding: binding as u32 + 1,
                            resource: buffer.as_entire_binding(),
                        }
                    }))
                    .collect();
                device.create_bind_group(&wgpu::BindGroupDescriptor {
                    label: Some(label),
                    layout: &layout,
                    entries: &entries,
                })
            };
        let t = &uploaded;
        let interpolation_group = group(
            "flarefit interpolation",
            interpolation_pipeline.get_bind_group_layout(0),
            0,
            &[
                &light_buffer,
                &t.ghost_words,
                &t.coefficients,
                &t.domains,
                &blended,
                &blended_domains,
            ],
        );
        let batches = (0..batch_count)
            .map(|batch| SlotBatch {
                slot_base: (batch * batch_slots) as u32,
                slot_count: (slots - batch * batch_slots).min(batch_slots) as u32,
                evaluation_group: group(
                    "flarefit evaluation",
                    evaluation_pipeline.get_bind_group_layout(0),
                    batch,
                    &[
                        &light_buffer,
                        &t.ghost_words,
                        &t.monomials,
                        &t.term_monomials,
                        &t.coefficients,
                        &rays,
                        &t.domains,
                    ],
                ),
                quad_group: group(
                    "flarefit quad setup",
                    quad_pipeline.get_bind_group_layout(0),
                    batch,
                    &[&rays, &gains, &counters],
                ),
                raster_group: group(
                    "flarefit raster",
                    raster_pipeline.get_bind_group_layout(0),
                    batch,
                    &[
                        &raster,
                        &light_buffer,
                        &rays,
                        &gains,
                        &blended_domains,
                        &spectral_rgb,
                    ],
                ),
            })
            .collect();
        Ok(GpuFlareRenderer {
            table: uploaded,
            config,
            ghost_count,
            wavelength_count,
            zone_count: table.header().zone_count() as u32,
            zone_angles_deg: table.header().zone_angles_deg.clone(),
            spectral,
            frame,
            raster,
            lights: light_buffer,
            spectral_rgb,
            blended,
            blended_domains,
            rays,
            gains,
            counters,
            interpolation_pipeline,
            evaluation_pipeline,
            quad_pipeline,
            raster_pipeline,
            interpolation_group,
            batches,
            batch_slots: batch_slots as u32,
            frame_stride,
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
            queue.write_buffer(&self.lights, 0, bytemuck::cast_slice(&parameters));
        }
        for (index, batch) in self.batches.iter().enumerate() {
            let frame = FrameUniform {
                light_count: prepared.len() as u32,
                ghost_count: self.ghost_count,
                wavelength_count: self.wavelength_count,
                grid_size: self.config.grid_size as u32,
                zone_count: self.zone_count,
                blended_stride: self.table.blended_stride as u32,
                slot_count: self.ghost_count * self.wavelength_count,
                min_quad_area_mm2: settings.min_quad_area_mm2(),
                slot_base: batch.slot_base,
                batch_slot_count: batch.slot_count,
                padding: [0; 2],
            };
            queue.write_buffer(
                &self.frame,
                index as u64 * self.frame_stride,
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
        queue.write_buffer(&self.raster, 0, bytemuck::bytes_of(&raster));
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
        for (index, batch) in self.batches.iter().enumerate() {
            self.record_batch_evaluation(encoder, batch);
            self.record_batch_rasterization(encoder, batch, target, clear && index == 0);
        }
    }

    /// Records stages 1–3 (interpolation, grid evaluation, quad setup) into `encoder`,
    /// leaving every ray grid in [`GpuFlareRenderer::ray_buffer`]; needs a single batch
    /// ([`GpuFlareRenderer::batch_count`] = 1), else use [`GpuFlareRenderer::record_frame`].
    pub fn record_evaluation(
        &self,
        encoder: &mut wgpu::CommandEncoder,
    ) -> Result<(), RuntimeError> {
        let batch = self.single_batch()?;
        self.record_interpolation(encoder);
        self.record_batch_evaluation(encoder, batch);
        Ok(())
    }

    /// Records stage 4 after [`GpuFlareRenderer::record_evaluation`] (single batch only).
    pub fn record_rasterization(
        &self,
        encoder: &mut wgpu::CommandEncoder,
        target: &wgpu::TextureView,
        clear: bool,
    ) -> Result<(), RuntimeError> {
        let batch = self.single_batch()?;
        self.record_batch_rasterization(encoder, batch, target, clear);
        Ok(())
    }

    /// Records stages 1–3 of every batch, without drawing: what evaluation costs per frame
    /// (benchmarks); the ray buffer then holds the last batch only.
    pub fn record_evaluation_of_every_batch(&self, encoder: &mut wgpu::CommandEncoder) {
        self.record_interpolation(encoder);
        for batch in &self.batches {
            self.record_batch_evaluation(encoder, batch);
        }
    }

    /// Number of batches the grids are evaluated and drawn in (1 when every grid of every
    /// light fits one storage binding).
    pub fn batch_count(&self) -> usize {
        self.batches.len()
    }

    fn single_batch(&self) -> Result<&SlotBatch, RuntimeError> {
        match self.batches.as_slice() {
            [batch] => Ok(batch),
            _ => Err(RuntimeError::GpuCapacity {
                what: "grids per storage binding (use record_frame, which draws in batches)"
                    .to_string(),
                value: (self.ghost_count * self.wavelength_count) as u64,
                limit: self.batch_slots as u64,
            }),
        }
    }

    fn record_interpolation(&self, encoder: &mut wgpu::CommandEncoder) {
        encoder.clear_buffer(&self.counters, 0, None);
        if self.active_lights == 0 {
            return;
        }
        let mut pass = encoder.begin_compute_pass(&wgpu::ComputePassDescriptor {
            label: Some("flarefit coefficient interpolation"),
            timestamp_writes: None,
        });
        pass.set_pipeline(&self.interpolation_pipeline);
        pass.set_bind_group(0, &self.interpolation_group, &[]);
        pass.dispatch_workgroups(
            (self.table.largest_ghost_block as u32)
                .div_ceil(WORKGROUP)
                .max(1),
            self.ghost_count,
            self.active_lights,
        );
    }

    /// Records stages 1 and 2 (interpolation, grid evaluation) of the single batch, for the
    /// tiled frame that replaces stages 3 and 4.
    pub(crate) fn record_ray_evaluation(&self, encoder: &mut wgpu::CommandEncoder) {
        self.record_interpolation(encoder);
        if let (Some(batch), true) = (self.batches.first(), self.active_lights > 0) {
            let n = self.config.grid_size as u32;
            let mut pass = encoder.begin_compute_pass(&wgpu::ComputePassDescriptor {
                label: Some("flarefit grid evaluation"),
                timestamp_writes: None,
            });
            pass.set_pipeline(&self.evaluation_pipeline);
            pass.set_bind_group(0, &batch.evaluation_group, &[]);
            pass.dispatch_workgroups(
                (n * n).div_ceil(WORKGROUP),
                batch.slot_count,
                self.active_lights,
            );
        }
    }

    fn record_batch_evaluation(&self, encoder: &mut wgpu::CommandEncoder, batch: &SlotBatch) {
        if self.active_lights == 0 {
            return;
        }
        let n = self.config.grid_size as u32;
        let mut pass = encoder.begin_compute_pass(&wgpu::ComputePassDescriptor {
            label: Some("flarefit grid evaluation"),
            timestamp_writes: None,
        });
        pass.set_pipeline(&self.evaluation_pipeline);
        pass.set_bind_group(0, &batch.evaluation_group, &[]);
        pass.dispatch_workgroups(
            (n * n).div_ceil(WORKGROUP),
            batch.slot_count,
            self.active_lights,
        );
        pass.set_pipeline(&self.quad_pipeline);
        pass.set_bind_group(0, &batch.quad_group, &[]);
        pass.dispatch_workgroups(
            ((n - 1) * (n - 1)).div_ceil(WORKGROUP),
            batch.slot_count,
            self.active_lights,
        );
    }

    fn record_batch_rasterization(
        &self,
        encoder: &mut wgpu::CommandEncoder,
        batch: &SlotBatch,
        target: &wgpu::TextureView,
        clear: bool,
    ) {
        let load = if clear {
            wgpu::LoadOp::Clear(wgpu::Color::TRANSPARENT)
        } else {
            wgpu::LoadOp::Load
        };
        let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
            label: Some("flarefit ghosts"),
            color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                view: target,
                depth_slice: None,
                resolve_target: None,
                ops: wgpu::Operations {
                    load,
                    store: wgpu::StoreOp::Store,
                },
            })],
            depth_stencil_attachment: None,
            timestamp_writes: None,
            occlusion_query_set: None,
            multiview_mask: None,
        });
        if self.active_lights == 0 {
            return;
        }
        let cells = self.config.grid_size as u32 - 1;
        let instances = self.active_lights * batch.slot_count * cells * cells;
        pass.set_pipeline(&self.raster_pipeline);
        pass.set_bind_group(0, &batch.raster_group, &[]);
        pass.draw(0..6, 0..instances);
    }

    /// The ray buffer: `Ray { sensor_mm: vec2, stop: vec2, tau, rho }` (24 bytes) per ray,
    /// in the order of [`crate::RayGrid`].
    pub fn ray_buffer(&self) -> &wgpu::Buffer {
        &self.rays
    }

    /// The quad gain buffer: 1 / sensor area (mm⁻²) per quad, 0 when culled.
    pub fn gain_buffer(&self) -> &wgpu::Buffer {
        &self.gains
    }

    /// The quad counters: quads, drawn, degenerate, folded, culled (5 × u32).
    pub fn counter_buffer(&self) -> &wgpu::Buffer {
        &self.counters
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
        &self.spectral_rgb
    }

    /// Ghosts × wavelengths: the grids of one light.
    pub fn slot_count(&self) -> u32 {
        self.ghost_count * self.wavelength_count
    }

    /// The per-batch `Frame` uniforms (batch k at k × the uniform offset alignment).
    pub(crate) fn frame_buffer(&self) -> &wgpu::Buffer {
        &self.frame
    }

    /// The `Raster` uniform (image size, sensor mapping, iris).
    pub(crate) fn raster_buffer(&self) -> &wgpu::Buffer {
        &self.raster
    }

    /// The `LightParameters` of the prepared lights.
    pub(crate) fn light_buffer(&self) -> &wgpu::Buffer {
        &self.lights
    }

    /// The blended coefficient and domain buffers (stage 1's output).
    pub fn blended_buffers(&self) -> (&wgpu::Buffer, &wgpu::Buffer) {
        (&self.blended, &self.blended_domains)
    }
}
