//! An exclusive prefix sum of a u32 storage buffer on the GPU
//! (`shaders/gpu_exclusive_scan.wgsl`), recorded into a compute pass: no host round trip.
//! A [`ScanPlan`] is built once for a buffer and a length (blocks of 256, level by level
//! until one block is left); its [`ScanPlan::total`] buffer then holds the sum of every
//! value (saturating at `u32::MAX`).

use wgpu::util::DeviceExt;

use super::compute_stage::{groups_2d, ComputeStage, StageBinding};
use super::shader_sources;

/// Values per block of one level.
pub const SCAN_BLOCK: u64 = 256;

/// The compiled scan passes.
pub struct GpuExclusiveScan {
    stage: ComputeStage,
}

/// One level of a plan: `data` scanned block by block, block totals into `sums`.
struct ScanLevel {
    bind_group: wgpu::BindGroup,
    groups: (u32, u32),
}

/// The levels of the scan of one buffer.
pub struct ScanPlan {
    levels: Vec<ScanLevel>,
    total: wgpu::Buffer,
}

/// The uniform of one level (mirrors `ScanLevel` in the shader).
#[derive(Debug, Clone, Copy, bytemuck::Pod, bytemuck::Zeroable)]
#[repr(C)]
pub(crate) struct ScanLevelUniform {
    pub length: u32,
    pub block_count: u32,
    pub padding: [u32; 2],
}

impl GpuExclusiveScan {
    /// Compiles the passes on `device`.
    pub fn new(device: &wgpu::Device) -> GpuExclusiveScan {
        GpuExclusiveScan {
            stage: ComputeStage::new(
                device,
                "flarefit exclusive scan",
                shader_sources::GPU_EXCLUSIVE_SCAN,
                &[
                    StageBinding::Uniform,
                    StageBinding::ReadWrite,
                    StageBinding::ReadWrite,
                ],
                &["scan_blocks", "add_block_offsets"],
            ),
        }
    }

    /// The plan scanning the first `length` u32 of `data` (at least one) in place.
    pub fn plan(&self, device: &wgpu::Device, data: &wgpu::Buffer, length: u64) -> ScanPlan {
        let dimension = device.limits().max_compute_workgroups_per_dimension;
        let mut levels = Vec::new();
        let mut current = data.clone();
        let mut length = length.max(1);
        loop {
            let blocks = length.div_ceil(SCAN_BLOCK);
            let sums = device.create_buffer(&wgpu::BufferDescriptor {
                label: Some("flarefit scan block sums"),
                size: (blocks * 4).max(16),
                usage: wgpu::BufferUsages::STORAGE
                    | wgpu::BufferUsages::COPY_SRC
                    | wgpu::BufferUsages::COPY_DST,
                mapped_at_creation: false,
            });
            let uniform = device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
                label: Some("flarefit scan level"),
                contents: bytemuck::bytes_of(&ScanLevelUniform {
                    length: length as u32,
                    block_count: blocks as u32,
                    padding: [0; 2],
                }),
                usage: wgpu::BufferUsages::UNIFORM,
            });
            let bind_group = self.stage.bind_group(
                device,
                &[
                    uniform.as_entire_binding(),
                    current.as_entire_binding(),
                    sums.as_entire_binding(),
                ],
            );
            levels.push(ScanLevel {
                bind_group,
                groups: groups_2d(blocks, dimension),
            });
            if blocks == 1 {
                return ScanPlan {
                    levels,
                    total: sums,
                };
            }
            current = sums;
            length = blocks;
        }
    }

    /// Records `plan` into `pass`: every level's block scans upwards, then the block
    /// offsets added back downwards.
    pub fn record(&self, pass: &mut wgpu::ComputePass, plan: &ScanPlan) {
        for level in &plan.levels {
            self.stage
                .dispatch(pass, "scan_blocks", &level.bind_group, level.groups);
        }
        for level in plan.levels.iter().rev().skip(1) {
            self.stage
                .dispatch(pass, "add_block_offsets", &level.bind_group, level.groups);
        }
    }
}

impl ScanPlan {
    /// The buffer whose first u32 is the sum of every value, after the scan.
    pub fn total(&self) -> &wgpu::Buffer {
        &self.total
    }
}
