//! The packet tracer: batches of rays in structure-of-arrays form traced four lanes at a
//! time (AVX2 on x86-64 when the CPU has it, else portable lanes), with the results of the
//! scalar tracer ([`crate::sequential_trace`]) bit for bit: the same status, unbounded
//! status and outputs for every ray, terminated rays included. Rays that end are compacted
//! out of their batch, so they cost the rest of it nothing. `lenses/tests/packet_trace.rs`
//! holds it against the scalar tracer on every library lens, plain and ghost paths. Both
//! take the film's cos δ from [`lane_cosine`] (a polynomial within 2 ulp of libm's `cos`);
//! `tests_phase_cosine.rs` bounds what that changes against libm's cosine (τ only).

#[cfg(target_arch = "x86_64")]
mod avx2_lanes;
pub(crate) mod lane_cosine;
mod lanes;
mod packet_kernel;
mod ray_columns;
#[cfg(test)]
mod tests_phase_cosine;

use crate::ray_trace_result::RayTrace;
use crate::sequential_trace::{PreparedPath, Ray};

/// The lanes the packet tracer runs on.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PacketLanes {
    /// Four f64 lanes in one AVX2 register (x86-64, checked at run time).
    Avx2,
    /// Four f64 lanes as plain arrays (any CPU; the compiler may still vectorize them).
    Portable,
}

impl PacketLanes {
    /// The widest lanes this CPU supports.
    pub fn detected() -> PacketLanes {
        #[cfg(target_arch = "x86_64")]
        {
            if std::arch::is_x86_feature_detected!("avx2") {
                return PacketLanes::Avx2;
            }
        }
        PacketLanes::Portable
    }

    /// Whether this CPU can run these lanes.
    pub fn is_supported(self) -> bool {
        match self {
            PacketLanes::Portable => true,
            PacketLanes::Avx2 => PacketLanes::detected() == PacketLanes::Avx2,
        }
    }

    /// A short name for reports: `avx2`, `portable`.
    pub fn name(self) -> &'static str {
        match self {
            PacketLanes::Avx2 => "avx2",
            PacketLanes::Portable => "portable",
        }
    }
}

/// Traces `rays` along `path` on this thread with the detected lanes; results in input
/// order, equal to [`PreparedPath::trace`] of each ray.
pub fn trace_packets(path: &PreparedPath, rays: &[Ray]) -> Vec<RayTrace> {
    trace_packets_with(path, rays, PacketLanes::detected())
}

/// [`trace_packets`] on the given lanes; lanes this CPU lacks fall back to portable ones.
pub fn trace_packets_with(path: &PreparedPath, rays: &[Ray], lanes: PacketLanes) -> Vec<RayTrace> {
    let mut out = vec![packet_kernel::UNTRACED; rays.len()];
    match lanes {
        #[cfg(target_arch = "x86_64")]
        PacketLanes::Avx2 if lanes.is_supported() => {
            // SAFETY: AVX2 was detected on this CPU just above.
            unsafe {
                packet_kernel::trace_avx2::<lane_cosine::PolynomialPhaseCosine>(
                    path, rays, &mut out,
                )
            }
        }
        _ => packet_kernel::trace_portable::<lane_cosine::PolynomialPhaseCosine>(
            path, rays, &mut out,
        ),
    }
    out
}
