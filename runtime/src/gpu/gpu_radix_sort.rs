//! A stable radix sort of (key, value) u32 pairs by key on the GPU
//! (`shaders/gpu_radix_sort.wgsl`), 8 bits of the key per pass, each pass a histogram, a
//! [`super::gpu_exclusive_scan`] of the histograms and a scatter; recorded into a compute
//! pass, no host round trip. The pairs to sort are the first min(`counts[count_index]`,
//! capacity) of the first buffer; the passes alternate between the two buffers, and
//! [`RadixSortPlan::sorted`] names the one that holds the result. Stable: pairs of equal
//! keys keep their order, so the result does not depend on the GPU's scheduling.

use wgpu::util::DeviceExt;

use super::compute_stage::{groups_2d, ComputeStage, StageBinding};
use super::gpu_exclusive_scan::{GpuExclusiveScan, ScanPlan};
use super::shader_sources;

/// Pairs per block.
pub const RADIX_BLOCK: u64 = 256;

/// The compiled sort passes.
pub struct GpuRadixSort {
    stage: ComputeStage,
}

/// The uniform of one pass (mirrors `RadixPass` in the shader).
#[derive(Debug, Clone, Copy, bytemuck::Pod, bytemuck::Zeroable)]
#[repr(C)]
pub(crate) struct RadixPassUniform {
    pub capacity: u32,
    pub block_count: u32,
    pub shift: u32,
    pub count_index: u32,
}

/// The passes of the sort of one pair of buffers.
pub struct RadixSortPlan {
    passes: Vec<wgpu::BindGroup>,
    histogram_scan: ScanPlan,
    histogram_groups: (u32, u32),
    sorted: wgpu::Buffer,
}

/// What [`GpuRadixSort::plan`] sorts.
pub struct RadixSortInput<'a> {
    /// The pairs (`vec2<u32>` each), sorted out of and, after an even number of passes,
    /// into.
    pub pairs: &'a wgpu::Buffer,
    /// The other buffer of the same capacity.
    pub spare: &'a wgpu::Buffer,
    /// The u32 counts buffer.
    pub counts: &'a wgpu::Buffer,
    /// Which count is the number of pairs.
    pub count_index: u32,
    /// Pairs the buffers hold.
    pub capacity: u64,
    /// Keys are below 2^`key_bits`.
    pub key_bits: u32,
}

impl GpuRadixSort {
    /// Compiles the passes on `device`.
    pub fn new(device: &wgpu::Device) -> GpuRadixSort {
        GpuRadixSort {
            stage: ComputeStage::new(
                device,
                "flarefit radix sort",
                shader_sources::GPU_RADIX_SORT,
                &[
                    StageBinding::Uniform,
                    StageBinding::Read,
                    StageBinding::Read,
                    StageBinding::ReadWrite,
                    StageBinding::ReadWrite,
                ],
                &["histogram", "scatter"],
            ),
        }
    }

    /// The plan sorting `input`.
    pub fn plan(
        &self,
        device: &wgpu::Device,
        scan: &GpuExclusiveScan,
        input: &RadixSortInput,
    ) -> RadixSortPlan {
        let blocks = input.capacity.div_ceil(RADIX_BLOCK).max(1);
        let histograms = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("flarefit radix histograms"),
            size: blocks * 256 * 4,
            usage: wgpu::BufferUsages::STORAGE | wgpu::BufferUsages::COPY_SRC,
            mapped_at_creation: false,
        });
        let pass_count = input.key_bits.div_ceil(8).max(1);
        let passes = (0..pass_count)
            .map(|pass| {
                let (source, destination) = if pass % 2 == 0 {
                    (input.pairs, input.spare)
                } else {
                    (input.spare, input.pairs)
                };
                let uniform = device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
                    label: Some("flarefit radix pass"),
                    contents: bytemuck::bytes_of(&RadixPassUniform {
                        capacity: input.capacity.min(u32::MAX as u64) as u32,
                        block_count: blocks as u32,
                        shift: 8 * pass,
                        count_index: input.count_index,
                    }),
                    usage: wgpu::BufferUsages::UNIFORM,
                });
                self.stage.bind_group(
                    device,
                    &[
                        uniform.as_entire_binding(),
                        input.counts.as_entire_binding(),
                        source.as_entire_binding(),
                        destination.as_entire_binding(),
                        histograms.as_entire_binding(),
                    ],
                )
            })
            .collect();
        let sorted = if pass_count % 2 == 0 {
            input.pairs.clone()
        } else {
            input.spare.clone()
        };
        RadixSortPlan {
            passes,
            histogram_scan: scan.plan(device, &histograms, blocks * 256),
            histogram_groups: groups_2d(
                blocks,
                device.limits().max_compute_workgroups_per_dimension,
            ),
            sorted,
        }
    }

    /// Records `plan` into `pass`; the scatters take their workgroups from offset
    /// `scatter_offset` of `arguments` (one per 256 pairs to sort).
    pub fn record(
        &self,
        pass: &mut wgpu::ComputePass,
        scan: &GpuExclusiveScan,
        plan: &RadixSortPlan,
        arguments: &wgpu::Buffer,
        scatter_offset: u64,
    ) {
        for bind_group in &plan.passes {
            self.stage
                .dispatch(pass, "histogram", bind_group, plan.histogram_groups);
            scan.record(pass, &plan.histogram_scan);
            self.stage
                .dispatch_indirect(pass, "scatter", bind_group, arguments, scatter_offset);
        }
    }
}

impl RadixSortPlan {
    /// The buffer holding the sorted pairs after the sort.
    pub fn sorted(&self) -> &wgpu::Buffer {
        &self.sorted
    }
}
