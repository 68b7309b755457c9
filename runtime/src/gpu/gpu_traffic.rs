//! Counts of the host round trips the runtime makes on this thread: queue submissions and
//! buffer mappings for reading. Every submission and mapping of the runtime goes through
//! [`submit`] and [`map_for_reading`], so a test can hold a frame to one submission (the
//! engine's) and no mapping.

use std::cell::Cell;

thread_local! {
    static SUBMISSIONS: Cell<u64> = const { Cell::new(0) };
    static MAPPINGS: Cell<u64> = const { Cell::new(0) };
}

/// Submissions and read mappings made on this thread so far.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct GpuTraffic {
    /// Queue submissions.
    pub submissions: u64,
    /// Buffers mapped for reading.
    pub mappings: u64,
}

impl GpuTraffic {
    /// The counts now.
    pub fn now() -> GpuTraffic {
        GpuTraffic {
            submissions: SUBMISSIONS.with(Cell::get),
            mappings: MAPPINGS.with(Cell::get),
        }
    }

    /// The counts since `earlier`.
    pub fn since(earlier: GpuTraffic) -> GpuTraffic {
        let now = GpuTraffic::now();
        GpuTraffic {
            submissions: now.submissions - earlier.submissions,
            mappings: now.mappings - earlier.mappings,
        }
    }
}

/// Submits `commands` on `queue`, counted.
pub fn submit(
    queue: &wgpu::Queue,
    commands: impl IntoIterator<Item = wgpu::CommandBuffer>,
) -> wgpu::SubmissionIndex {
    SUBMISSIONS.with(|count| count.set(count.get() + 1));
    queue.submit(commands)
}

/// Maps `slice` for reading, counted; `callback` runs when the mapping is done.
pub fn map_for_reading(
    slice: wgpu::BufferSlice<'_>,
    callback: impl FnOnce(Result<(), wgpu::BufferAsyncError>) + wgpu::WasmNotSend + 'static,
) {
    MAPPINGS.with(|count| count.set(count.get() + 1));
    slice.map_async(wgpu::MapMode::Read, callback);
}
