//! The WGSL source of each GPU stage, compiled into the crate. WGSL has no include, so the
//! layouts every stage shares (`shaders/shared_layouts.wgsl`) are prepended to each stage.

/// Prepends the shared layouts to a stage file.
macro_rules! stage_source {
    ($file:literal) => {
        concat!(
            include_str!("../../shaders/shared_layouts.wgsl"),
            "\n",
            include_str!(concat!("../../shaders/", $file))
        )
    };
}

/// Prepends the shared layouts and the tiled rasterizer's common part (the quad record and
/// the exact quad–tile overlap test) to a tiled stage file.
macro_rules! tiled_stage_source {
    ($file:literal) => {
        concat!(
            include_str!("../../shaders/shared_layouts.wgsl"),
            "\n",
            include_str!("../../shaders/tiled_common.wgsl"),
            "\n",
            include_str!(concat!("../../shaders/", $file))
        )
    };
}

/// Stage 1: domain interpolation between zones.
pub const DOMAIN_INTERPOLATION: &str = stage_source!("domain_interpolation.wgsl");
/// Stage 2: ray grid evaluation.
pub const GRID_EVALUATION: &str = stage_source!("grid_evaluation.wgsl");
/// Stage 3: quad gains and counts.
pub const QUAD_SETUP: &str = stage_source!("quad_setup.wgsl");
/// Stage 4: the per-ghost additive rasterizer (vertex and fragment).
pub const GHOST_RASTER: &str = stage_source!("ghost_raster.wgsl");

/// Tiled stage 5: shading every fine tile's quads, each pixel written once.
pub const TILED_SHADING: &str = stage_source!("tiled_shading.wgsl");

/// Tiled stage 1: the kept level-0 quads of every ray grid, compacted.
pub const TILED_PRIMITIVES: &str = tiled_stage_source!("tiled_primitives.wgsl");
/// Tiled stages 1 and 2 fused: the merged quads of every ray grid, compacted.
pub const TILED_MERGE: &str = tiled_stage_source!("tiled_merge.wgsl");
/// Tiled stage 3: quads into coarse tiles (count, scan, fill, sort).
pub const TILED_COARSE_BINNING: &str = tiled_stage_source!("tiled_coarse_binning.wgsl");
/// Tiled stage 4: coarse tiles' quads into fine tiles (count, scan, fill, sort).
pub const TILED_FINE_BINNING: &str = tiled_stage_source!("tiled_fine_binning.wgsl");

/// A GPU exclusive prefix sum, one level.
pub const GPU_EXCLUSIVE_SCAN: &str = include_str!("../../shaders/gpu_exclusive_scan.wgsl");
/// A stable radix sort of (key, value) pairs, one 8-bit pass.
pub const GPU_RADIX_SORT: &str = include_str!("../../shaders/gpu_radix_sort.wgsl");
/// The GPU-resident tiled frame's stage 1: kept quads flagged, then emitted at their
/// scanned positions.
pub const TILED_FRAME_PRIMITIVES: &str = tiled_stage_source!("tiled_frame_primitives.wgsl");
/// The GPU-resident tiled frame's stages 3 and 4: count, emit and unpack.
pub const TILED_FRAME_BINNING: &str = tiled_stage_source!("tiled_frame_binning.wgsl");
/// The GPU-resident tiled frame's indirect dispatch sizes.
pub const TILED_FRAME_ARGUMENTS: &str = include_str!("../../shaders/tiled_frame_arguments.wgsl");
/// The GPU-resident tiled frame's f32 image added into the target.
pub const TILED_FRAME_RESOLVE: &str = include_str!("../../shaders/tiled_frame_resolve.wgsl");

/// Every stage: (file name, source).
pub const ALL: [(&str, &str); 15] = [
    ("gpu_exclusive_scan.wgsl", GPU_EXCLUSIVE_SCAN),
    ("gpu_radix_sort.wgsl", GPU_RADIX_SORT),
    ("tiled_frame_primitives.wgsl", TILED_FRAME_PRIMITIVES),
    ("tiled_frame_binning.wgsl", TILED_FRAME_BINNING),
    ("tiled_frame_arguments.wgsl", TILED_FRAME_ARGUMENTS),
    ("tiled_frame_resolve.wgsl", TILED_FRAME_RESOLVE),
    ("domain_interpolation.wgsl", DOMAIN_INTERPOLATION),
    ("grid_evaluation.wgsl", GRID_EVALUATION),
    ("quad_setup.wgsl", QUAD_SETUP),
    ("ghost_raster.wgsl", GHOST_RASTER),
    ("tiled_shading.wgsl", TILED_SHADING),
    ("tiled_primitives.wgsl", TILED_PRIMITIVES),
    ("tiled_coarse_binning.wgsl", TILED_COARSE_BINNING),
    ("tiled_fine_binning.wgsl", TILED_FINE_BINNING),
    ("tiled_merge.wgsl", TILED_MERGE),
];

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_shader_parses_and_validates_with_naga() {
        for (name, source) in ALL {
            let module = naga::front::wgsl::parse_str(source)
                .unwrap_or_else(|error| panic!("{name}: {}", error.emit_to_string(source)));
            naga::valid::Validator::new(
                naga::valid::ValidationFlags::all(),
                naga::valid::Capabilities::empty(),
            )
            .validate(&module)
            .unwrap_or_else(|error| panic!("{name}: {error:?}"));
        }
    }
}
