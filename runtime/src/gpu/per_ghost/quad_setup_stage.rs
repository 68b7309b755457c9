//! Per-ghost stage 3 (`shaders/quad_setup.wgsl`): the flux-conserving gain of every quad of
//! a batch, with the counts of degenerate, folded and culled quads. CPU mirror:
//! [`crate::quad_setup`].

use super::super::shader_sources;
use super::frame_buffers::{compute_pipeline, PerGhostBuffers};
use super::slot_batch::SlotBatch;
use super::WORKGROUP;

/// The pipeline and one bind group per batch.
pub(crate) struct QuadSetupStage {
    pipeline: wgpu::ComputePipeline,
    groups: Vec<wgpu::BindGroup>,
}

impl QuadSetupStage {
    /// Compiles the stage over `buffers` for `batches`.
    pub fn new(
        device: &wgpu::Device,
        buffers: &PerGhostBuffers,
        batches: &[SlotBatch],
    ) -> QuadSetupStage {
        let pipeline = compute_pipeline(device, "flarefit quad setup", shader_sources::QUAD_SETUP);
        let layout = pipeline.get_bind_group_layout(0);
        let groups = (0..batches.len() as u64)
            .map(|batch| {
                buffers.bind_group(
                    device,
                    "flarefit quad setup",
                    &layout,
                    batch,
                    &[&buffers.rays, &buffers.gains, &buffers.counters],
                )
            })
            .collect();
        QuadSetupStage { pipeline, groups }
    }

    /// Records batch `index` (`batch`) of `grid_size`² rays per grid for `lights` lights
    /// into `pass`.
    pub fn record(
        &self,
        pass: &mut wgpu::ComputePass,
        index: usize,
        batch: &SlotBatch,
        grid_size: u32,
        lights: u32,
    ) {
        let cells = grid_size - 1;
        pass.set_pipeline(&self.pipeline);
        pass.set_bind_group(0, &self.groups[index], &[]);
        pass.dispatch_workgroups(
            (cells * cells).div_ceil(WORKGROUP),
            batch.slot_count,
            lights,
        );
    }
}
