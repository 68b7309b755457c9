//! Per-ghost stage 4 (`shaders/ghost_raster.wgsl`): every quad of a batch drawn as two
//! triangles, additively, into the engine's HDR target. CPU mirror:
//! [`crate::ghost_raster`].

use super::super::shader_sources;
use super::frame_buffers::PerGhostBuffers;
use super::slot_batch::SlotBatch;

/// The render pipeline and one bind group per batch.
pub(crate) struct GhostRasterStage {
    pipeline: wgpu::RenderPipeline,
    groups: Vec<wgpu::BindGroup>,
}

impl GhostRasterStage {
    /// Compiles the stage drawing into `target_format` over `buffers` for `batches`.
    pub fn new(
        device: &wgpu::Device,
        buffers: &PerGhostBuffers,
        batches: &[SlotBatch],
        target_format: wgpu::TextureFormat,
    ) -> GhostRasterStage {
        let shader = device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some("flarefit ghost raster"),
            source: wgpu::ShaderSource::Wgsl(std::borrow::Cow::Borrowed(
                shader_sources::GHOST_RASTER,
            )),
        });
        let additive = wgpu::BlendComponent {
            src_factor: wgpu::BlendFactor::One,
            dst_factor: wgpu::BlendFactor::One,
            operation: wgpu::BlendOperation::Add,
        };
        let pipeline = device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
            label: Some("flarefit ghost raster"),
            layout: None,
            vertex: wgpu::VertexState {
                module: &shader,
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
                module: &shader,
                entry_point: Some("fragment_main"),
                compilation_options: Default::default(),
                targets: &[Some(wgpu::ColorTargetState {
                    format: target_format,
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
        let layout = pipeline.get_bind_group_layout(0);
        let groups = (0..batches.len() as u64)
            .map(|batch| {
                buffers.bind_group(
                    device,
                    "flarefit raster",
                    &layout,
                    batch,
                    &[
                        &buffers.raster,
                        &buffers.lights,
                        &buffers.rays,
                        &buffers.gains,
                        &buffers.blended_domains,
                        &buffers.spectral_rgb,
                    ],
                )
            })
            .collect();
        GhostRasterStage { pipeline, groups }
    }

    /// Records batch `index` (`batch`, `grid_size`² rays per grid, `lights` lights) into
    /// `target`, cleared to black first when `clear` is set.
    #[allow(clippy::too_many_arguments)]
    pub fn record(
        &self,
        encoder: &mut wgpu::CommandEncoder,
        index: usize,
        batch: &SlotBatch,
        grid_size: u32,
        lights: u32,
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
        if lights == 0 {
            return;
        }
        let cells = grid_size - 1;
        pass.set_pipeline(&self.pipeline);
        pass.set_bind_group(0, &self.groups[index], &[]);
        pass.draw(0..6, 0..lights * batch.slot_count * cells * cells);
    }
}
