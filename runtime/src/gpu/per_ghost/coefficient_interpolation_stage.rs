//! Per-ghost stage 1 (`shaders/coefficient_interpolation.wgsl`): each ghost's coefficients
//! and domain blended between zones for every light. CPU mirror:
//! [`crate::coefficient_interpolation`].

use super::super::gpu_table::GpuTable;
use super::super::shader_sources;
use super::frame_buffers::{compute_pipeline, PerGhostBuffers};
use super::WORKGROUP;

/// The pipeline and its bind group.
pub(crate) struct CoefficientInterpolationStage {
    pipeline: wgpu::ComputePipeline,
    group: wgpu::BindGroup,
}

impl CoefficientInterpolationStage {
    /// Compiles the stage over `buffers` and `table`.
    pub fn new(
        device: &wgpu::Device,
        buffers: &PerGhostBuffers,
        table: &GpuTable,
    ) -> CoefficientInterpolationStage {
        let pipeline = compute_pipeline(
            device,
            "flarefit coefficient interpolation",
            shader_sources::COEFFICIENT_INTERPOLATION,
        );
        let group = buffers.bind_group(
            device,
            "flarefit interpolation",
            &pipeline.get_bind_group_layout(0),
            0,
            &[
                &buffers.lights,
                &table.ghost_words,
                &table.coefficients,
                &table.domains,
                &buffers.blended,
                &buffers.blended_domains,
            ],
        );
        CoefficientInterpolationStage { pipeline, group }
    }

    /// Records the stage for `lights` lights over `ghosts` ghosts whose largest
    /// coefficient block has `largest_block` words.
    pub fn record(
        &self,
        encoder: &mut wgpu::CommandEncoder,
        largest_block: u32,
        ghosts: u32,
        lights: u32,
    ) {
        let mut pass = encoder.begin_compute_pass(&wgpu::ComputePassDescriptor {
            label: Some("flarefit coefficient interpolation"),
            timestamp_writes: None,
        });
        pass.set_pipeline(&self.pipeline);
        pass.set_bind_group(0, &self.group, &[]);
        pass.dispatch_workgroups(largest_block.div_ceil(WORKGROUP).max(1), ghosts, lights);
    }
}
