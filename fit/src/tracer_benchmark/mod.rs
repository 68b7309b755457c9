//! `flarefit bench trace`: the exact tracer's throughput, ray by ray (the scalar reference)
//! against the packet tracer (SIMD lanes), on one thread and on all cores, and against
//! optiland (`scripts/optiland_trace.py`) on the same lens, rays and path.

pub mod optiland_comparison;
pub mod tracer_throughput;
