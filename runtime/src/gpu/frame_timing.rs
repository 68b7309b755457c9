//! Milliseconds per frame of recorded GPU work, for benchmarks: GPU timestamps around each
//! frame where the device has `TIMESTAMP_QUERY` and `TIMESTAMP_QUERY_INSIDE_ENCODERS`,
//! else wall time over the frames after warm-up (submitted back to back, one wait at the
//! end). Reading the timestamps back maps a buffer once, after every frame is done.

use std::time::Instant;

use crate::runtime_error::RuntimeError;

use super::gpu_traffic;
use super::readback::read_buffer;
use super::tiled::tiled_dispatch::wait_idle;

/// Which clock measured a [`FrameTiming`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FrameClock {
    /// GPU timestamps written at the start and end of each frame's commands.
    GpuTimestamps,
    /// Host wall time from the first submission to the device being idle.
    WallClock,
}

/// The mean time of one frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FrameTiming {
    /// Mean milliseconds per frame.
    pub ms_per_frame: f64,
    /// The clock that measured it.
    pub clock: FrameClock,
    /// Frames measured (after the warm-up).
    pub frames: usize,
}

/// Whether `device` can time frames with GPU timestamps.
pub fn has_frame_timestamps(device: &wgpu::Device) -> bool {
    device
        .features()
        .contains(wgpu::Features::TIMESTAMP_QUERY | wgpu::Features::TIMESTAMP_QUERY_INSIDE_ENCODERS)
}

/// Records `record` into one encoder per frame, `warm_up` frames first, then `frames`
/// measured ones (at least one).
pub fn time_frames(
    device: &wgpu::Device,
    queue: &wgpu::Queue,
    warm_up: usize,
    frames: usize,
    record: &dyn Fn(&mut wgpu::CommandEncoder),
) -> Result<FrameTiming, RuntimeError> {
    let frames = frames.max(1);
    for _ in 0..warm_up {
        let mut encoder = device.create_command_encoder(&Default::default());
        record(&mut encoder);
        gpu_traffic::submit(queue, [encoder.finish()]);
    }
    wait_idle(device)?;
    if !has_frame_timestamps(device) {
        let start = Instant::now();
        for _ in 0..frames {
            let mut encoder = device.create_command_encoder(&Default::default());
            record(&mut encoder);
            gpu_traffic::submit(queue, [encoder.finish()]);
        }
        wait_idle(device)?;
        return Ok(FrameTiming {
            ms_per_frame: start.elapsed().as_secs_f64() * 1e3 / frames as f64,
            clock: FrameClock::WallClock,
            frames,
        });
    }
    let queries = device.create_query_set(&wgpu::QuerySetDescriptor {
        label: Some("flarefit frame timestamps"),
        ty: wgpu::QueryType::Timestamp,
        count: 2 * frames as u32,
    });
    let resolved = device.create_buffer(&wgpu::BufferDescriptor {
        label: Some("flarefit frame timestamps"),
        size: 16 * frames as u64,
        usage: wgpu::BufferUsages::QUERY_RESOLVE | wgpu::BufferUsages::COPY_SRC,
        mapped_at_creation: false,
    });
    for frame in 0..frames as u32 {
        let mut encoder = device.create_command_encoder(&Default::default());
        encoder.write_timestamp(&queries, 2 * frame);
        record(&mut encoder);
        encoder.write_timestamp(&queries, 2 * frame + 1);
        gpu_traffic::submit(queue, [encoder.finish()]);
    }
    let mut encoder = device.create_command_encoder(&Default::default());
    encoder.resolve_query_set(&queries, 0..2 * frames as u32, &resolved, 0);
    gpu_traffic::submit(queue, [encoder.finish()]);
    let ticks: Vec<u64> = bytemuck::pod_collect_to_vec(&read_buffer(
        device,
        queue,
        &resolved,
        0,
        16 * frames as u64,
    )?);
    let period_ns = queue.get_timestamp_period() as f64;
    let total: f64 = ticks
        .chunks_exact(2)
        .map(|pair| pair[1].saturating_sub(pair[0]) as f64 * period_ns)
        .sum();
    Ok(FrameTiming {
        ms_per_frame: total * 1e-6 / frames as f64,
        clock: FrameClock::GpuTimestamps,
        frames,
    })
}
