//! Per-ghost stage 2 (`shaders/grid_evaluation.wgsl`): every G × G ray grid of a batch
//! evaluated, rotated by φ, into the ray buffer. CPU mirror: [`crate::grid_evaluation`]
//! (through [`crate::zone_blend_evaluation`]). The bind group layout is the shader's:
//! Frame, lights, ghost words, monomials, term monomials, coefficients, rays, domains.

use super::super::gpu_table::GpuTable;
use super::super::shader_sources;
use super::frame_buffers::{compute_pipeline, PerGhostBuffers};
use super::slot_batch::SlotBatch;
use super::WORKGROUP;

/// The pipeline and one bind group per batch.
pub(crate) struct GridEvaluationStage {
    pipeline: wgpu::ComputePipeline,
    groups: Vec<wgpu::BindGroup>,
}

impl GridEvaluationStage {
    /// Compiles the stage over `buffers` and `table` for `batches`.
    pub fn new(
        device: &wgpu::Device,
        buffers: &PerGhostBuffers,
        table: &GpuTable,
        batches: &[SlotBatch],
    ) -> GridEvaluationStage {
        let pipeline = compute_pipeline(
            device,
            "flarefit grid evaluation",
            shader_sources::GRID_EVALUATION,
        );
        let layout = pipeline.get_bind_group_layout(0);
        let groups = (0..batches.len() as u64)
            .map(|batch| {
                buffers.bind_group(
                    device,
                    "flarefit evaluation",
                    &layout,
                    batch,
                    &[
                        &buffers.lights,
                        &table.ghost_words,
                        &table.monomials,
                        &table.term_monomials,
                        &table.coefficients,
                        &buffers.rays,
                        &table.domains,
                    ],
                )
            })
            .collect();
        GridEvaluationStage { pipeline, groups }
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
        pass.set_pipeline(&self.pipeline);
        pass.set_bind_group(0, &self.groups[index], &[]);
        pass.dispatch_workgroups(
            (grid_size * grid_size).div_ceil(WORKGROUP),
            batch.slot_count,
            lights,
        );
    }
}
