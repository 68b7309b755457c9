//! Every uniform and storage struct written twice, in WGSL and in Rust, compared through
//! naga's reflection of the shader: the WGSL struct's size equals the Rust struct's, and
//! each WGSL member, in order, sits at the offset of its Rust field (array fields of the
//! Rust side expand into the WGSL side's numbered members). Runs without a GPU.

use std::mem::{offset_of, size_of};

use super::gpu_exclusive_scan::ScanLevelUniform;
use super::gpu_layout::{FrameUniform, LightParameters, RasterUniform, RAY_BYTES};
use super::gpu_radix_sort::RadixPassUniform;
use super::shader_sources as sources;
use super::tiled::tiled_coarse_binning::CoarseUniform;
use super::tiled::tiled_fine_binning::FineUniform;
use super::tiled::tiled_frame::{ArgumentsUniform, FrameBinningUniform, ResolveUniform};
use super::tiled::tiled_merge::MergeUniform;
use super::tiled::tiled_primitives::PrimitivesUniform;
use super::tiled::tiled_shading::ShadingUniform;
use crate::tiled::tiled_quad::TiledQuad;

/// Size and (member, offset) list of WGSL struct `name` in `source`.
fn wgsl_layout(source: &str, name: &str) -> (usize, Vec<(String, usize)>) {
    let module = naga::front::wgsl::parse_str(source)
        .unwrap_or_else(|error| panic!("{name}: {}", error.emit_to_string(source)));
    for (_, ty) in module.types.iter() {
        if ty.name.as_deref() != Some(name) {
            continue;
        }
        if let naga::TypeInner::Struct { members, span } = &ty.inner {
            let members = members
                .iter()
                .map(|m| (m.name.clone().unwrap_or_default(), m.offset as usize))
                .collect();
            return (*span as usize, members);
        }
    }
    panic!("no struct {name} in the shader");
}

/// Holds WGSL struct `name` of `source` to `size` bytes and member offsets `offsets`.
fn check(source: &str, name: &str, size: usize, offsets: &[usize]) {
    let (span, members) = wgsl_layout(source, name);
    assert_eq!(span, size, "{name}: WGSL size against the Rust struct's");
    assert_eq!(
        members.len(),
        offsets.len(),
        "{name}: members {members:?} against Rust offsets {offsets:?}"
    );
    for ((member, offset), rust) in members.iter().zip(offsets) {
        assert_eq!(offset, rust, "{name}.{member}: WGSL offset against Rust");
    }
}

/// The offsets of every element of array field `$field` (elements of `$element` bytes).
macro_rules! elements {
    ($t:ty, $field:ident, $count:expr, $element:expr) => {
        (0..$count).map(|k| offset_of!($t, $field) + k * $element)
    };
}

#[test]
fn shared_layouts_match_their_rust_structs() {
    let frame = [
        offset_of!(FrameUniform, light_count),
        offset_of!(FrameUniform, ghost_count),
        offset_of!(FrameUniform, wavelength_count),
        offset_of!(FrameUniform, grid_size),
        offset_of!(FrameUniform, zone_count),
        offset_of!(FrameUniform, unused),
        offset_of!(FrameUniform, slot_count),
        offset_of!(FrameUniform, min_quad_area_mm2),
        offset_of!(FrameUniform, slot_base),
        offset_of!(FrameUniform, batch_slot_count),
        offset_of!(FrameUniform, padding),
    ];
    let lights = [
        offset_of!(LightParameters, zones),
        offset_of!(LightParameters, weights),
        offset_of!(LightParameters, fallback_weights),
        offset_of!(LightParameters, domain_zones),
        offset_of!(LightParameters, domain_weights),
        offset_of!(LightParameters, rotation),
        offset_of!(LightParameters, entrance_irradiance),
        offset_of!(LightParameters, padding),
        offset_of!(LightParameters, colour),
    ];
    for (file, source) in sources::ALL {
        if !source.contains("struct Frame {") {
            continue;
        }
        eprintln!("{file}");
        check(source, "Frame", size_of::<FrameUniform>(), &frame);
        check(
            source,
            "LightParameters",
            size_of::<LightParameters>(),
            &lights,
        );
        assert_eq!(
            wgsl_layout(source, "Ray").0 as u64,
            RAY_BYTES,
            "{file}: Ray"
        );
    }
    let raster = [
        offset_of!(RasterUniform, size_px),
        offset_of!(RasterUniform, centre_px),
        offset_of!(RasterUniform, mm_per_pixel),
        offset_of!(RasterUniform, blades),
        offset_of!(RasterUniform, rotation_rad),
        offset_of!(RasterUniform, roundness),
        offset_of!(RasterUniform, opening),
        offset_of!(RasterUniform, iris_softness),
        offset_of!(RasterUniform, rho_fade_width),
        offset_of!(RasterUniform, padding),
    ];
    for source in [sources::GHOST_RASTER, sources::TILED_FRAME_PRIMITIVES] {
        check(source, "Raster", size_of::<RasterUniform>(), &raster);
    }
}

#[test]
fn the_tiled_quad_record_matches_its_rust_struct() {
    let offsets: Vec<usize> = [
        offset_of!(TiledQuad, corners_px),
        offset_of!(TiledQuad, attributes),
        offset_of!(TiledQuad, colour),
        offset_of!(TiledQuad, slot),
        offset_of!(TiledQuad, level),
        offset_of!(TiledQuad, origin),
        offset_of!(TiledQuad, flags),
    ]
    .into_iter()
    .chain(elements!(TiledQuad, padding, 3, 4))
    .collect();
    for source in [
        sources::TILED_SHADING,
        sources::TILED_PRIMITIVES,
        sources::TILED_MERGE,
        sources::TILED_COARSE_BINNING,
        sources::TILED_FINE_BINNING,
        sources::TILED_FRAME_PRIMITIVES,
        sources::TILED_FRAME_BINNING,
    ] {
        check(source, "TiledQuad", size_of::<TiledQuad>(), &offsets);
    }
}

#[test]
fn every_stage_uniform_matches_its_rust_struct() {
    let primitives = [
        offset_of!(PrimitivesUniform, grid_size),
        offset_of!(PrimitivesUniform, slot_count),
        offset_of!(PrimitivesUniform, capacity),
        offset_of!(PrimitivesUniform, padding),
        offset_of!(PrimitivesUniform, mm_per_pixel),
        offset_of!(PrimitivesUniform, centre_x),
        offset_of!(PrimitivesUniform, centre_y),
        offset_of!(PrimitivesUniform, min_quad_area_mm2),
    ];
    check(
        sources::TILED_PRIMITIVES,
        "Primitives",
        size_of::<PrimitivesUniform>(),
        &primitives,
    );
    let coarse: Vec<usize> = [
        offset_of!(CoarseUniform, quad_start),
        offset_of!(CoarseUniform, quad_count),
        offset_of!(CoarseUniform, capacity),
        offset_of!(CoarseUniform, tile_count),
        offset_of!(CoarseUniform, columns),
        offset_of!(CoarseUniform, rows),
        offset_of!(CoarseUniform, tile_px),
        offset_of!(CoarseUniform, width),
        offset_of!(CoarseUniform, height),
    ]
    .into_iter()
    .chain(elements!(CoarseUniform, padding, 3, 4))
    .collect();
    check(
        sources::TILED_COARSE_BINNING,
        "Binning",
        size_of::<CoarseUniform>(),
        &coarse,
    );
    let fine = [
        offset_of!(FineUniform, entry_count),
        offset_of!(FineUniform, capacity),
        offset_of!(FineUniform, tile_count),
        offset_of!(FineUniform, columns),
        offset_of!(FineUniform, rows),
        offset_of!(FineUniform, tile_px),
        offset_of!(FineUniform, width),
        offset_of!(FineUniform, height),
        offset_of!(FineUniform, coarse_columns),
        offset_of!(FineUniform, coarse_tile_count),
        offset_of!(FineUniform, ratio),
        offset_of!(FineUniform, padding),
    ];
    check(
        sources::TILED_FINE_BINNING,
        "FineBinning",
        size_of::<FineUniform>(),
        &fine,
    );
    let merge: Vec<usize> = [
        offset_of!(MergeUniform, grid_size),
        offset_of!(MergeUniform, slot_count),
        offset_of!(MergeUniform, capacity),
        offset_of!(MergeUniform, level),
        offset_of!(MergeUniform, level_count),
        offset_of!(MergeUniform, cells),
        offset_of!(MergeUniform, blades),
        offset_of!(MergeUniform, padding0),
        offset_of!(MergeUniform, mm_per_pixel),
        offset_of!(MergeUniform, centre_x),
        offset_of!(MergeUniform, centre_y),
        offset_of!(MergeUniform, min_quad_area_mm2),
        offset_of!(MergeUniform, cos_gamma),
        offset_of!(MergeUniform, rotation_rad),
        offset_of!(MergeUniform, roundness),
        offset_of!(MergeUniform, opening),
        offset_of!(MergeUniform, iris_softness),
        offset_of!(MergeUniform, rho_fade_width),
    ]
    .into_iter()
    .chain(elements!(MergeUniform, padding1, 2, 4))
    .chain([offset_of!(MergeUniform, level_base)])
    .collect();
    check(
        sources::TILED_MERGE,
        "Merge",
        size_of::<MergeUniform>(),
        &merge,
    );
    let shading = [
        offset_of!(ShadingUniform, width),
        offset_of!(ShadingUniform, height),
        offset_of!(ShadingUniform, fine_tile_px),
        offset_of!(ShadingUniform, fine_columns),
        offset_of!(ShadingUniform, interpolation),
        offset_of!(ShadingUniform, blades),
        offset_of!(ShadingUniform, rotation_rad),
        offset_of!(ShadingUniform, roundness),
        offset_of!(ShadingUniform, opening),
        offset_of!(ShadingUniform, iris_softness),
        offset_of!(ShadingUniform, rho_fade_width),
        offset_of!(ShadingUniform, padding),
    ];
    check(
        sources::TILED_SHADING,
        "Shading",
        size_of::<ShadingUniform>(),
        &shading,
    );
}

#[test]
fn the_resident_frame_uniforms_match_their_rust_structs() {
    let scan: Vec<usize> = [
        offset_of!(ScanLevelUniform, length),
        offset_of!(ScanLevelUniform, block_count),
    ]
    .into_iter()
    .chain(elements!(ScanLevelUniform, padding, 2, 4))
    .collect();
    check(
        sources::GPU_EXCLUSIVE_SCAN,
        "ScanLevel",
        size_of::<ScanLevelUniform>(),
        &scan,
    );
    let radix = [
        offset_of!(RadixPassUniform, capacity),
        offset_of!(RadixPassUniform, block_count),
        offset_of!(RadixPassUniform, shift),
        offset_of!(RadixPassUniform, count_index),
    ];
    check(
        sources::GPU_RADIX_SORT,
        "RadixPass",
        size_of::<RadixPassUniform>(),
        &radix,
    );
    let binning: Vec<usize> = [
        offset_of!(FrameBinningUniform, tile_count),
        offset_of!(FrameBinningUniform, columns),
        offset_of!(FrameBinningUniform, rows),
        offset_of!(FrameBinningUniform, tile_px),
        offset_of!(FrameBinningUniform, width),
        offset_of!(FrameBinningUniform, height),
        offset_of!(FrameBinningUniform, coarse_columns),
        offset_of!(FrameBinningUniform, ratio),
        offset_of!(FrameBinningUniform, stage),
        offset_of!(FrameBinningUniform, item_count_index),
        offset_of!(FrameBinningUniform, item_limit),
        offset_of!(FrameBinningUniform, capacity),
        offset_of!(FrameBinningUniform, pair_count_index),
    ]
    .into_iter()
    .chain(elements!(FrameBinningUniform, padding, 3, 4))
    .collect();
    check(
        sources::TILED_FRAME_BINNING,
        "FrameBinning",
        size_of::<FrameBinningUniform>(),
        &binning,
    );
    let arguments: Vec<usize> = [
        offset_of!(ArgumentsUniform, coarse_capacity),
        offset_of!(ArgumentsUniform, fine_capacity),
        offset_of!(ArgumentsUniform, fine_columns),
        offset_of!(ArgumentsUniform, fine_rows),
        offset_of!(ArgumentsUniform, max_groups),
    ]
    .into_iter()
    .chain(elements!(ArgumentsUniform, padding, 3, 4))
    .collect();
    check(
        sources::TILED_FRAME_ARGUMENTS,
        "Arguments",
        size_of::<ArgumentsUniform>(),
        &arguments,
    );
    let resolve: Vec<usize> = [
        offset_of!(ResolveUniform, width),
        offset_of!(ResolveUniform, height),
    ]
    .into_iter()
    .chain(elements!(ResolveUniform, padding, 2, 4))
    .collect();
    check(
        sources::TILED_FRAME_RESOLVE,
        "Resolve",
        size_of::<ResolveUniform>(),
        &resolve,
    );
}
