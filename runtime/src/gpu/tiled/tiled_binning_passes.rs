//! The three GPU passes both binning stages of the tiled rasterizer run
//! (`shaders/tiled_coarse_binning.wgsl`, `shaders/tiled_fine_binning.wgsl`): `count`
//! (atomic per-tile counts) and `scan` (prefix sum into the offset table; its last entry is
//! the entries needed), then, after that one word is read back, `fill` (into an index
//! buffer of exactly the entries needed, at atomic cursors). The host sorts each tile's
//! list ascending after the readback, so the bins equal the CPU mirror's: an insertion sort
//! per tile on the GPU left long lists unsorted now and then on llvmpipe, cause not found.
//! More entries than the capacity (the caller's, capped by what one storage binding holds)
//! is a [`BinOverflow`], reported, never a silently truncated list.

use std::borrow::Cow;
use std::time::Instant;

use wgpu::util::DeviceExt;

use crate::runtime_error::RuntimeError;
use crate::tiled::tile_bins::{BinOverflow, TileBins};

use super::tiled_dispatch::{
    check_binding, dispatch_size, storage_buffer, storage_entry, submit_compute_pass,
    uniform_entry, wait_idle,
};
use crate::gpu::readback::read_buffer;

/// Bindings 0..=4 (uniform, quads, counts, offsets, bin indices) and `extra_inputs`
/// read-only storage bindings after them.
pub struct BinningPasses {
    layout: wgpu::BindGroupLayout,
    count: wgpu::ComputePipeline,
    scan: wgpu::ComputePipeline,
    fill: wgpu::ComputePipeline,
    extra_inputs: u32,
}

/// What one binning stage hands to [`BinningPasses::run`].
pub struct BinningInput<'a> {
    /// `coarse` or `fine` (for overflows and errors).
    pub stage: &'static str,
    /// The stage's uniform, bytes.
    pub uniform: &'a [u8],
    /// The frame's quads, bytes.
    pub quads: &'a [u8],
    /// The extra read-only inputs, bytes (the coarse bins for the fine stage).
    pub extra: &'a [&'a [u8]],
    /// Invocations of `count` and `fill` (quads or coarse entries).
    pub invocations: u64,
    /// Tiles of the stage.
    pub tile_count: usize,
    /// Capacity of the bin buffer, entries.
    pub capacity: usize,
}

impl BinningPasses {
    /// Compiles the three entry points of `source` on `device`.
    pub fn new(
        device: &wgpu::Device,
        label: &str,
        source: &'static str,
        extra_inputs: u32,
    ) -> BinningPasses {
        let mut entries = vec![uniform_entry(0)];
        entries.push(storage_entry(1, true));
        for binding in 2..=4 {
            entries.push(storage_entry(binding, false));
        }
        for k in 0..extra_inputs {
            entries.push(storage_entry(5 + k, true));
        }
        let layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some(label),
            entries: &entries,
        });
        let pipeline_layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some(label),
            bind_group_layouts: &[Some(&layout)],
            immediate_size: 0,
        });
        let module = device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some(label),
            source: wgpu::ShaderSource::Wgsl(Cow::Borrowed(source)),
        });
        let pipeline = |entry: &str| {
            device.create_compute_pipeline(&wgpu::ComputePipelineDescriptor {
                label: Some(label),
                layout: Some(&pipeline_layout),
                module: &module,
                entry_point: Some(entry),
                compilation_options: Default::default(),
                cache: None,
            })
        };
        BinningPasses {
            count: pipeline("count"),
            scan: pipeline("scan"),
            fill: pipeline("fill"),
            layout,
            extra_inputs,
        }
    }

    /// Runs the three passes over `input`: the bins, or the overflow of the bin buffer,
    /// with the wall time of the submitted passes (submit to idle), milliseconds.
    pub fn run(
        &self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        input: &BinningInput,
    ) -> Result<Result<(TileBins, f64), BinOverflow>, RuntimeError> {
        if input.extra.len() != self.extra_inputs as usize {
            return Err(RuntimeError::Gpu(format!(
                "{} binning: {} extra inputs given, {} bound",
                input.stage,
                input.extra.len(),
                self.extra_inputs
            )));
        }
        let what = format!("tiled {} binning", input.stage);
        let binding_entries = device.limits().max_storage_buffer_binding_size / 4;
        let capacity = (input.capacity as u64)
            .min(u32::MAX as u64 - 1)
            .min(binding_entries) as usize;
        check_binding(device, input.quads.len() as u64, &what)?;
        check_binding(device, (input.tile_count as u64 + 1) * 4, &what)?;
        for bytes in input.extra {
            check_binding(device, bytes.len() as u64, &what)?;
        }
        let per_item = dispatch_size(device, input.invocations, &what)?;
        let uniform = device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
            label: Some(&what),
            contents: input.uniform,
            usage: wgpu::BufferUsages::UNIFORM,
        });
        let quads = storage_buffer(device, &what, input.quads, wgpu::BufferUsages::empty());
        let counts = storage_buffer(
            device,
            &what,
            &vec![0u8; input.tile_count * 4],
            wgpu::BufferUsages::empty(),
        );
        let offsets = storage_buffer(
            device,
            &what,
            &vec![0u8; (input.tile_count + 1) * 4],
            wgpu::BufferUsages::COPY_SRC,
        );
        let extra: Vec<wgpu::Buffer> = input
            .extra
            .iter()
            .map(|bytes| storage_buffer(device, &what, bytes, wgpu::BufferUsages::empty()))
            .collect();
        let start = Instant::now();
        let placeholder = storage_buffer(device, &what, &[], wgpu::BufferUsages::empty());
        let counting = self.bind_group(
            device,
            &what,
            [&uniform, &quads, &counts, &offsets, &placeholder],
            &extra,
        );
        self.submit(
            device,
            queue,
            &what,
            &counting,
            &[(&self.count, per_item), (&self.scan, (1, 1))],
        )?;
        let needed_bytes = read_buffer(device, queue, &offsets, input.tile_count as u64 * 4, 4)?;
        let needed = bytemuck::pod_read_unaligned::<u32>(&needed_bytes) as usize;
        if needed > capacity {
            return Ok(Err(BinOverflow {
                stage: input.stage,
                needed,
                capacity,
            }));
        }
        let indices = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some(&what),
            size: (needed as u64 * 4).max(16),
            usage: wgpu::BufferUsages::STORAGE | wgpu::BufferUsages::COPY_SRC,
            mapped_at_creation: false,
        });
        let filling = self.bind_group(
            device,
            &what,
            [&uniform, &quads, &counts, &offsets, &indices],
            &extra,
        );
        self.submit(device, queue, &what, &filling, &[(&self.fill, per_item)])?;
        let milliseconds = start.elapsed().as_secs_f64() * 1e3;
        let offsets: Vec<u32> = bytemuck::pod_collect_to_vec(&read_buffer(
            device,
            queue,
            &offsets,
            0,
            (input.tile_count as u64 + 1) * 4,
        )?);
        let quads: Vec<u32> = if needed == 0 {
            Vec::new()
        } else {
            bytemuck::pod_collect_to_vec(&read_buffer(
                device,
                queue,
                &indices,
                0,
                needed as u64 * 4,
            )?)
        };
        let mut bins = TileBins { offsets, quads };
        let sorting = Instant::now();
        for tile in 0..input.tile_count {
            let range = bins.offsets[tile] as usize..bins.offsets[tile + 1] as usize;
            bins.quads[range].sort_unstable();
        }
        let milliseconds = milliseconds + sorting.elapsed().as_secs_f64() * 1e3;
        Ok(Ok((bins, milliseconds)))
    }

    /// The bind group of `buffers` (bindings 0..=4) and `extra` (5 on).
    fn bind_group(
        &self,
        device: &wgpu::Device,
        label: &str,
        buffers: [&wgpu::Buffer; 5],
        extra: &[wgpu::Buffer],
    ) -> wgpu::BindGroup {
        let entries: Vec<wgpu::BindGroupEntry> = buffers
            .into_iter()
            .chain(extra)
            .enumerate()
            .map(|(binding, buffer)| wgpu::BindGroupEntry {
                binding: binding as u32,
                resource: buffer.as_entire_binding(),
            })
            .collect();
        device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some(label),
            layout: &self.layout,
            entries: &entries,
        })
    }

    /// Submits each of `passes` (pipeline, workgroups) over `bind_group`, one submission
    /// each, and waits for the last.
    fn submit(
        &self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        label: &str,
        bind_group: &wgpu::BindGroup,
        passes: &[(&wgpu::ComputePipeline, (u32, u32))],
    ) -> Result<(), RuntimeError> {
        for (pipeline, groups) in passes {
            submit_compute_pass(device, queue, label, pipeline, bind_group, *groups);
        }
        wait_idle(device)
    }
}
