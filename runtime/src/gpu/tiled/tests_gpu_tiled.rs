//! The GPU passes of the tiled rasterizer against their CPU mirrors, stage by stage:
//! primitives and merging (the same records and counts as sets), coarse and fine binning
//! (the same bins, lists ascending, and overflows reported), shading over the same quads and
//! fine bins, and the GPU stages chained into frames (unmerged, split, merged) against the
//! CPU tiled rasterizer. Skipped with a message when no wgpu adapter exists, unless
//! `FLAREFIT_REQUIRE_GPU=1`. Quad records compare exactly except corners (relative 1e-6)
//! and colours (1e-5): the GPU's division need not round as the CPU's does.
//!
//! Stated tolerance: the GPU computes coverage and weights in f32 and the mirror in f64,
//! so pixel centres within rounding of a quad edge may flip; relative L1 ≤ 1e-3 and under
//! 1 % of lit pixels differing by more than 0.1 %.

use crate::gpu::tests_gpu::gpu_or_skip;
use crate::gpu::{
    primitive_capacity, GpuTiledCoarseBinning, GpuTiledFineBinning, GpuTiledMerge,
    GpuTiledPrimitives, GpuTiledRasterizer, GpuTiledShading,
};
use crate::hdr_image::HdrImage;
use crate::tiled::coarse_binning::bin_coarse;
use crate::tiled::fine_binning::bin_fine;
use crate::tiled::rasterize_tiled;
use crate::tiled::shading::shade;
use crate::tiled::tests_tiled::{frame, settings, three_ghosts};
use crate::tiled::tile_bins::BinOverflow;
use crate::tiled::tile_grid::TileGrid;
use crate::tiled::tiled_quad::TiledQuad;
use crate::tiled::tiled_rasterizer::{build_tiled_quads, TiledReport};
use crate::tiled::{QuadInterpolation, TiledSettings};

#[test]
fn gpu_tiled_shading_matches_the_cpu_mirror() {
    let Some(gpu) = gpu_or_skip() else { return };
    eprintln!("adapter: {}", gpu.describe());
    let table = three_ghosts();
    let (rays, lights, spectral) = frame(&table, 20);
    let settings = settings();
    let shading = GpuTiledShading::new(&gpu.device);
    for interpolation in [
        QuadInterpolation::TrianglePair,
        QuadInterpolation::MeanValue,
    ] {
        let tiled = TiledSettings {
            interpolation,
            ..TiledSettings::merging(2, 1.0)
        };
        let mut report = TiledReport::default();
        let quads = build_tiled_quads(&rays, &lights, &spectral, &settings, &tiled, &mut report);
        let coarse = TileGrid::new(settings.width, settings.height, tiled.coarse_tile_px);
        let fine = TileGrid::new(settings.width, settings.height, tiled.fine_tile_px);
        let coarse_bins = bin_coarse(&quads, 0..quads.len(), &coarse, usize::MAX).unwrap();
        let fine_bins = bin_fine(&quads, &coarse_bins, &coarse, &fine, usize::MAX).unwrap();
        let mut cpu = HdrImage::black(settings.width, settings.height);
        shade(
            &mut cpu,
            &quads,
            &fine_bins,
            &fine,
            interpolation,
            &settings.masks(),
        );
        let black = HdrImage::black(settings.width, settings.height);
        let (image, milliseconds) = shading
            .shade(
                &gpu.device,
                &gpu.queue,
                &black,
                &quads,
                &fine_bins,
                &fine,
                interpolation,
                &settings.masks(),
            )
            .unwrap();
        let l1 = image.relative_l1_difference(&cpu);
        let mismatched = image.mismatched_pixel_fraction(&cpu, 1e-3);
        eprintln!(
            "{interpolation:?}: {} quads, GPU shading {milliseconds:.2} ms, relative L1 {l1:.2e}, mismatched {mismatched:.2e}",
            quads.len()
        );
        assert!(cpu.total_flux(1.0)[1] > 0.0);
        assert!(l1 <= 1e-3, "{l1}");
        assert!(mismatched < 0.01, "{mismatched}");
    }
}

/// `quads` ordered by grid, then grid row and column of corner v0.
fn sorted_by_origin(quads: &[TiledQuad]) -> Vec<TiledQuad> {
    let mut sorted = quads.to_vec();
    sorted.sort_by_key(|q| (q.slot, q.level, q.origin));
    sorted
}

/// Whether `a` and `b` agree to `relative` of the larger magnitude (at least 1).
fn close(a: f32, b: f32, relative: f32) -> bool {
    (a - b).abs() <= relative * a.abs().max(b.abs()).max(1.0)
}

#[test]
fn gpu_primitives_match_the_cpu_mirror_as_sets() {
    let Some(gpu) = gpu_or_skip() else { return };
    let table = three_ghosts();
    let (rays, lights, spectral) = frame(&table, 16);
    let settings = settings();
    let mut report = TiledReport::default();
    let cpu = build_tiled_quads(
        &rays,
        &lights,
        &spectral,
        &settings,
        &TiledSettings::default(),
        &mut report,
    );
    let primitives = GpuTiledPrimitives::new(&gpu.device);
    let build = |capacity| {
        primitives
            .build(
                &gpu.device,
                &gpu.queue,
                &rays,
                &lights,
                &spectral,
                &settings,
                capacity,
            )
            .unwrap()
    };
    let result = build(primitive_capacity(&rays)).unwrap();
    eprintln!(
        "{} quads kept of {}, GPU primitives {:.2} ms",
        result.quads.len(),
        result.stats.quads,
        result.milliseconds
    );
    assert_eq!(result.stats, report.quad_stats);
    assert!(report.quad_stats.culled > 0 && report.quad_stats.folded > 0);
    let (cpu, gpu_quads) = (sorted_by_origin(&cpu), sorted_by_origin(&result.quads));
    assert_eq!(cpu.len(), gpu_quads.len());
    for (c, g) in cpu.iter().zip(&gpu_quads) {
        assert_eq!(
            (c.slot, c.level, c.origin, c.flags),
            (g.slot, g.level, g.origin, g.flags)
        );
        assert_eq!(c.attributes, g.attributes);
        assert_eq!(g.padding, [0; 3]);
        let corners = c
            .corners_px
            .iter()
            .flatten()
            .zip(g.corners_px.iter().flatten());
        assert!(
            corners.clone().all(|(a, b)| close(*a, *b, 1e-6)),
            "{c:?} {g:?}"
        );
        let colours = c.colour.iter().zip(&g.colour);
        assert!(
            colours.clone().all(|(a, b)| close(*a, *b, 1e-5)),
            "{c:?} {g:?}"
        );
    }
    let short = cpu.len() - 1;
    assert_eq!(
        build(short),
        Err(BinOverflow {
            stage: "primitives",
            needed: cpu.len(),
            capacity: short,
        })
    );
}

#[test]
fn gpu_coarse_and_fine_binning_match_the_cpu_mirror() {
    let Some(gpu) = gpu_or_skip() else { return };
    let table = three_ghosts();
    let (rays, lights, spectral) = frame(&table, 16);
    let settings = settings();
    let coarse_pass = GpuTiledCoarseBinning::new(&gpu.device);
    let fine_pass = GpuTiledFineBinning::new(&gpu.device);
    for (levels, coarse_px, fine_px) in [(0, 128, 8), (2, 32, 8), (1, 48, 4)] {
        let tiled = TiledSettings {
            coarse_tile_px: coarse_px,
            fine_tile_px: fine_px,
            ..TiledSettings::merging(levels, 1.0)
        };
        let mut report = TiledReport::default();
        let quads = build_tiled_quads(&rays, &lights, &spectral, &settings, &tiled, &mut report);
        let coarse = TileGrid::new(settings.width, settings.height, coarse_px);
        let fine = TileGrid::new(settings.width, settings.height, fine_px);
        let half = quads.len() / 3..quads.len();
        for range in [0..quads.len(), half] {
            let cpu_coarse = bin_coarse(&quads, range.clone(), &coarse, usize::MAX).unwrap();
            let (gpu_coarse, coarse_ms) = coarse_pass
                .bin(
                    &gpu.device,
                    &gpu.queue,
                    &quads,
                    range.clone(),
                    &coarse,
                    usize::MAX,
                )
                .unwrap()
                .unwrap();
            assert_eq!(
                gpu_coarse, cpu_coarse,
                "coarse {coarse_px} px, quads {range:?}"
            );
            let cpu_fine = bin_fine(&quads, &cpu_coarse, &coarse, &fine, usize::MAX).unwrap();
            let (gpu_fine, fine_ms) = fine_pass
                .bin(
                    &gpu.device,
                    &gpu.queue,
                    &quads,
                    &gpu_coarse,
                    &coarse,
                    &fine,
                    usize::MAX,
                )
                .unwrap()
                .unwrap();
            assert_eq!(gpu_fine, cpu_fine, "fine {fine_px} px, quads {range:?}");
            assert!(cpu_fine.entries() > cpu_coarse.entries());
            eprintln!(
                "{} quads, levels {levels}, {coarse_px}/{fine_px} px: {} coarse entries in {coarse_ms:.2} ms, {} fine in {fine_ms:.2} ms",
                range.len(),
                cpu_coarse.entries(),
                cpu_fine.entries()
            );
            let short = cpu_coarse.entries() - 1;
            let overflow = coarse_pass
                .bin(
                    &gpu.device,
                    &gpu.queue,
                    &quads,
                    range.clone(),
                    &coarse,
                    short,
                )
                .unwrap();
            assert_eq!(
                overflow,
                Err(BinOverflow {
                    stage: "coarse",
                    needed: cpu_coarse.entries(),
                    capacity: short,
                })
            );
            let short = cpu_fine.entries() - 1;
            let overflow = fine_pass
                .bin(
                    &gpu.device,
                    &gpu.queue,
                    &quads,
                    &cpu_coarse,
                    &coarse,
                    &fine,
                    short,
                )
                .unwrap();
            assert_eq!(
                overflow,
                Err(BinOverflow {
                    stage: "fine",
                    needed: cpu_fine.entries(),
                    capacity: short,
                })
            );
        }
    }
}

#[test]
fn gpu_tiled_frames_match_the_cpu_tiled_rasterizer_and_split_alike() {
    let Some(gpu) = gpu_or_skip() else { return };
    let table = three_ghosts();
    let (rays, lights, spectral) = frame(&table, 16);
    let settings = settings();
    let rasterizer = GpuTiledRasterizer::new(&gpu.device);
    let black = HdrImage::black(settings.width, settings.height);
    let whole = TiledSettings::default();
    let mut cpu = black.clone();
    let cpu_report =
        rasterize_tiled(&rays, &lights, &spectral, &settings, &whole, &mut cpu).unwrap();
    let (image, report) = rasterizer
        .rasterize(
            &gpu.device,
            &gpu.queue,
            &rays,
            &lights,
            &spectral,
            &settings,
            &whole,
            &black,
        )
        .unwrap();
    let l1 = image.relative_l1_difference(&cpu);
    let mismatched = image.mismatched_pixel_fraction(&cpu, 1e-3);
    eprintln!(
        "GPU tiled frame: {:?}, relative L1 {l1:.2e}, mismatched {mismatched:.2e}",
        report.times
    );
    assert!(cpu.total_flux(1.0)[1] > 0.0);
    assert!(l1 <= 1e-3, "{l1}");
    assert!(mismatched < 0.01, "{mismatched}");
    assert_eq!(report.quad_stats, cpu_report.quad_stats);
    assert_eq!(
        (
            report.quads,
            report.coarse_entries,
            report.fine_entries,
            report.batches
        ),
        (
            cpu_report.quads,
            cpu_report.coarse_entries,
            cpu_report.fine_entries,
            1
        )
    );
    let bounded = TiledSettings {
        max_coarse_entries: cpu_report.coarse_entries as usize / 2,
        max_fine_entries: cpu_report.fine_entries as usize / 3,
        ..whole
    };
    let mut cpu_split = black.clone();
    let cpu_split_report = rasterize_tiled(
        &rays,
        &lights,
        &spectral,
        &settings,
        &bounded,
        &mut cpu_split,
    )
    .unwrap();
    let (split, split_report) = rasterizer
        .rasterize(
            &gpu.device,
            &gpu.queue,
            &rays,
            &lights,
            &spectral,
            &settings,
            &bounded,
            &black,
        )
        .unwrap();
    assert!(split_report.batches > 1 && !split_report.overflows.is_empty());
    assert_eq!(split_report.overflows, cpu_split_report.overflows);
    assert_eq!(split_report.batches, cpu_split_report.batches);
    assert_eq!(
        split, image,
        "a split frame sums every pixel in the same order"
    );
    let merging = TiledSettings::merging(2, 1.0);
    let mut cpu_merged = black.clone();
    let cpu_merged_report = rasterize_tiled(
        &rays,
        &lights,
        &spectral,
        &settings,
        &merging,
        &mut cpu_merged,
    )
    .unwrap();
    let (merged, merged_report) = rasterizer
        .rasterize(
            &gpu.device,
            &gpu.queue,
            &rays,
            &lights,
            &spectral,
            &settings,
            &merging,
            &black,
        )
        .unwrap();
    let l1 = merged.relative_l1_difference(&cpu_merged);
    eprintln!("GPU merged frame: relative L1 {l1:.2e} against the CPU merged frame");
    assert!(l1 <= 1e-3, "{l1}");
    assert!(merged.mismatched_pixel_fraction(&cpu_merged, 1e-3) < 0.01);
    assert_eq!(merged_report.merge_levels, cpu_merged_report.merge_levels);
    assert_eq!(
        (
            merged_report.quads,
            merged_report.coarse_entries,
            merged_report.fine_entries
        ),
        (
            cpu_merged_report.quads,
            cpu_merged_report.coarse_entries,
            cpu_merged_report.fine_entries
        )
    );
}

#[test]
fn gpu_merging_matches_the_cpu_mirror_as_sets() {
    let Some(gpu) = gpu_or_skip() else { return };
    let table = three_ghosts();
    let (rays, lights, spectral) = frame(&table, 16);
    let settings = settings();
    let merge = GpuTiledMerge::new(&gpu.device);
    for (levels, gamma) in [(0, 1.0), (2, 1.0), (3, 8.0), (6, 45.0)] {
        let tiled = TiledSettings::merging(levels, gamma);
        let mut report = TiledReport::default();
        let cpu = build_tiled_quads(&rays, &lights, &spectral, &settings, &tiled, &mut report);
        let build = |capacity| {
            merge
                .build(
                    &gpu.device,
                    &gpu.queue,
                    &rays,
                    &lights,
                    &spectral,
                    &settings,
                    levels,
                    gamma,
                    capacity,
                )
                .unwrap()
        };
        let result = build(primitive_capacity(&rays)).unwrap();
        eprintln!(
            "{levels} levels at {gamma}°: {} quads (CPU {}), {:?}, GPU merge {:.2} ms",
            result.quads.len(),
            cpu.len(),
            result.merge_levels,
            result.milliseconds
        );
        assert_eq!(result.stats, report.quad_stats);
        assert_eq!(result.merge_levels, report.merge_levels);
        let (cpu, gpu_quads) = (sorted_by_origin(&cpu), sorted_by_origin(&result.quads));
        assert_eq!(cpu.len(), gpu_quads.len());
        for (c, g) in cpu.iter().zip(&gpu_quads) {
            assert_eq!(
                (c.slot, c.level, c.origin, c.flags),
                (g.slot, g.level, g.origin, g.flags)
            );
            assert_eq!(c.attributes, g.attributes);
            let corners = c
                .corners_px
                .iter()
                .flatten()
                .zip(g.corners_px.iter().flatten());
            assert!(
                corners.clone().all(|(a, b)| close(*a, *b, 1e-6)),
                "{c:?} {g:?}"
            );
            let colours = c.colour.iter().zip(&g.colour);
            assert!(
                colours.clone().all(|(a, b)| close(*a, *b, 1e-5)),
                "{c:?} {g:?}"
            );
        }
        if levels == 2 {
            assert!(report.merge_levels.iter().all(|l| l.merged_blocks > 0));
            let short = cpu.len() - 1;
            assert_eq!(
                build(short),
                Err(BinOverflow {
                    stage: "merge",
                    needed: cpu.len(),
                    capacity: short,
                })
            );
        }
    }
}
