//! Per-ghost stage 1 (`shaders/domain_interpolation.wgsl`): each ghost's sampling domain
//! blended between zones for every light, which the rasterizers read (the per-ghost
//! `ghost_raster.wgsl` and the tiled frame's primitives). CPU mirror:
//! [`crate::coefficient_interpolation::interpolate_domain`]. Coefficients are not blended on
//! the GPU: stage 2 evaluates each zone of the blend itself.

use super::super::gpu_table::GpuTable;
use super::super::shader_sources;
use super::frame_buffers::{compute_pipeline, PerGhostBuffers};
use super::WORKGROUP;

/// The pipeline and its bind group.
pub(crate) struct DomainInterpolationStage {
    pipeline: wgpu::ComputePipeline,
    group: wgpu::BindGroup,
}

impl DomainInterpolationStage {
    /// Compiles the stage over `buffers` and `table`.
    pub fn new(
        device: &wgpu::Device,
        buffers: &PerGhostBuffers,
        table: &GpuTable,
    ) -> DomainInterpolationStage {
        let pipeline = compute_pipeline(
            device,
            "flarefit domain interpolation",
            shader_sources::DOMAIN_INTERPOLATION,
        );
        let group = buffers.bind_group(
            device,
            "flarefit domain interpolation",
            &pipeline.get_bind_group_layout(0),
            0,
            &[
                &buffers.lights,
                &table.ghost_words,
                &table.domains,
                &buffers.blended_domains,
            ],
        );
        DomainInterpolationStage { pipeline, group }
    }

    /// Records the stage for `lights` lights over `ghosts` ghosts.
    pub fn record(&self, encoder: &mut wgpu::CommandEncoder, ghosts: u32, lights: u32) {
        let mut pass = encoder.begin_compute_pass(&wgpu::ComputePassDescriptor {
            label: Some("flarefit domain interpolation"),
            timestamp_writes: None,
        });
        pass.set_pipeline(&self.pipeline);
        pass.set_bind_group(0, &self.group, &[]);
        pass.dispatch_workgroups(ghosts.div_ceil(WORKGROUP).max(1), lights, 1);
    }
}
