//! The GPU-resident tiled frame against its CPU mirrors, stage by stage through the debug
//! readback: the same quads in the same order, the same counts, the same bins (lists
//! ascending), an image within the tiled shading tolerance of the CPU tiled rasterizer
//! (relative L1 ≤ 1e-3, under 1 % of lit pixels off by more than 0.1 %), bit-identical
//! from frame to frame, and overflows reported. A frame, per-ghost or tiled, is one
//! submission and no mapping. Skipped with a message when no wgpu adapter exists, unless
//! `FLAREFIT_REQUIRE_GPU=1`.

use crate::flare_table::FlareTable;
use crate::gpu::tests_gpu::gpu_or_skip;
use crate::gpu::{
    create_hdr_target, gpu_traffic, read_buffer, read_texture, GpuFlareRenderer, GpuFrameReadback,
    GpuRendererConfig, GpuTiledFrame, GpuTiledRasterizer, GpuTraffic, HeadlessGpu,
};
use crate::grid_evaluation::evaluate_ray_grids;
use crate::hdr_image::HdrImage;
use crate::light::Light;
use crate::prepared_light::PreparedLight;
use crate::ray_grid::RayGrid;
use crate::render_settings::RenderSettings;
use crate::tiled::coarse_binning::bin_coarse;
use crate::tiled::fine_binning::bin_fine;
use crate::tiled::rasterize_tiled;
use crate::tiled::tests_tiled::{settings, three_ghosts};
use crate::tiled::tile_bins::BinOverflow;
use crate::tiled::tile_grid::TileGrid;
use crate::tiled::tiled_rasterizer::{build_tiled_quads, TiledReport};
use crate::tiled::TiledSettings;

const GRID: usize = 16;

/// The default tiled settings with bin buffers sized for the test images.
fn small(coarse_tile_px: u32) -> TiledSettings {
    TiledSettings {
        coarse_tile_px,
        max_coarse_entries: 1 << 16,
        max_fine_entries: 1 << 18,
        ..TiledSettings::default()
    }
}

/// A renderer of `table` for one light, prepared for `settings`, drawing into `format`.
fn prepared_renderer(
    gpu: &HeadlessGpu,
    table: &FlareTable,
    settings: &RenderSettings,
    format: wgpu::TextureFormat,
) -> (GpuFlareRenderer, Vec<PreparedLight>) {
    let mut renderer =
        GpuFlareRenderer::new(&gpu.device, table, GpuRendererConfig::new(GRID, 1, format)).unwrap();
    let prepared = renderer
        .prepare(&gpu.queue, &[Light::white(8.0, 25.0, 1.0)], settings)
        .unwrap();
    (renderer, prepared)
}

/// Records and submits one tiled frame; returns the target.
fn tiled_frame(
    gpu: &HeadlessGpu,
    renderer: &GpuFlareRenderer,
    frame: &GpuTiledFrame,
    settings: &RenderSettings,
    format: wgpu::TextureFormat,
) -> wgpu::Texture {
    let target = create_hdr_target(&gpu.device, settings.width, settings.height, format);
    let view = target.create_view(&Default::default());
    let mut encoder = gpu.device.create_command_encoder(&Default::default());
    frame.record(&mut encoder, renderer, &view, true);
    gpu_traffic::submit(&gpu.queue, [encoder.finish()]);
    target
}

/// The GPU's ray grids, read back, in the CPU evaluator's slots.
fn gpu_rays(
    gpu: &HeadlessGpu,
    table: &FlareTable,
    renderer: &GpuFlareRenderer,
    prepared: &[PreparedLight],
) -> RayGrid<f32> {
    let mut rays = evaluate_ray_grids::<f32>(table, prepared, GRID).unwrap();
    rays.samples = renderer.read_rays(&gpu.device, &gpu.queue).unwrap();
    rays
}

fn image_of(gpu: &HeadlessGpu, frame: &GpuTiledFrame, settings: &RenderSettings) -> HdrImage {
    let bytes = read_buffer(
        &gpu.device,
        &gpu.queue,
        frame.image_buffer(),
        0,
        settings.width as u64 * settings.height as u64 * 16,
    )
    .unwrap();
    HdrImage {
        width: settings.width,
        height: settings.height,
        pixels: bytemuck::pod_collect_to_vec(&bytes),
    }
}

#[test]
fn the_gpu_resident_tiled_frame_matches_its_cpu_mirrors_stage_by_stage() {
    let Some(gpu) = gpu_or_skip() else { return };
    let table = three_ghosts();
    let settings = settings();
    let format = wgpu::TextureFormat::Rgba16Float;
    let (renderer, prepared) = prepared_renderer(&gpu, &table, &settings, format);
    for coarse_tile_px in [128, 32, 8] {
        let tiled = small(coarse_tile_px);
        let frame = GpuTiledFrame::new(&gpu.device, &renderer, &settings, &tiled).unwrap();
        frame.prepare(&gpu.queue, &settings).unwrap();
        let first = tiled_frame(&gpu, &renderer, &frame, &settings, format);
        let stages = frame.read_stages(&gpu.device, &gpu.queue).unwrap();
        let image = image_of(&gpu, &frame, &settings);
        let rays = gpu_rays(&gpu, &table, &renderer, &prepared);
        let spectral = renderer.spectral_weights();
        let mut report = TiledReport::default();
        let cpu_quads =
            build_tiled_quads(&rays, &prepared, spectral, &settings, &tiled, &mut report);
        assert_eq!(stages.stats, report.quad_stats);
        assert!(report.quad_stats.culled > 0 && report.quad_stats.folded > 0);
        assert!(stages.overflows.is_empty(), "{:?}", stages.overflows);
        assert_eq!(stages.quads.len(), cpu_quads.len());
        for (g, c) in stages.quads.iter().zip(&cpu_quads) {
            assert_eq!(
                (g.slot, g.level, g.origin, g.flags, g.attributes),
                (c.slot, c.level, c.origin, c.flags, c.attributes),
                "quads in the CPU mirror's order"
            );
            let close = |a: f32, b: f32, relative: f32| {
                (a - b).abs() <= relative * a.abs().max(b.abs()).max(1.0)
            };
            let corners = g
                .corners_px
                .iter()
                .flatten()
                .zip(c.corners_px.iter().flatten());
            assert!(
                corners.clone().all(|(a, b)| close(*a, *b, 1e-6)),
                "{g:?} {c:?}"
            );
            assert!(g
                .colour
                .iter()
                .zip(&c.colour)
                .all(|(a, b)| close(*a, *b, 1e-5)));
        }
        let coarse = TileGrid::new(settings.width, settings.height, coarse_tile_px);
        let fine = TileGrid::new(settings.width, settings.height, tiled.fine_tile_px);
        let cpu_coarse =
            bin_coarse(&stages.quads, 0..stages.quads.len(), &coarse, usize::MAX).unwrap();
        let cpu_fine = bin_fine(&stages.quads, &cpu_coarse, &coarse, &fine, usize::MAX).unwrap();
        assert_eq!(
            stages.coarse_bins.as_ref(),
            Some(&cpu_coarse),
            "coarse {coarse_tile_px} px"
        );
        assert_eq!(
            stages.fine_bins.as_ref(),
            Some(&cpu_fine),
            "fine, coarse {coarse_tile_px} px"
        );
        let mut cpu_image = HdrImage::black(settings.width, settings.height);
        let cpu_report = rasterize_tiled(
            &rays,
            &prepared,
            spectral,
            &settings,
            &tiled,
            &mut cpu_image,
        )
        .unwrap();
        assert_eq!(cpu_report.fine_entries, cpu_fine.entries() as u64);
        let l1 = image.relative_l1_difference(&cpu_image);
        let mismatched = image.mismatched_pixel_fraction(&cpu_image, 1e-3);
        let resolved = read_texture(&gpu.device, &gpu.queue, &first).unwrap();
        let resolved_l1 = resolved.relative_l1_difference(&cpu_image);
        let energy = |image: &HdrImage| image.total_flux(1.0);
        let (gpu_energy, cpu_energy) = (energy(&resolved), energy(&cpu_image));
        eprintln!(
            "coarse {coarse_tile_px} px: {} quads, {} coarse and {} fine entries; f32 image L1 {l1:.2e}, mismatched {mismatched:.2e}; Rgba16Float target L1 {resolved_l1:.2e}, energy {gpu_energy:?} against {cpu_energy:?}",
            stages.quads.len(),
            cpu_coarse.entries(),
            cpu_fine.entries()
        );
        assert!(cpu_energy[1] > 0.0);
        assert!(l1 <= 1e-3, "{l1}");
        assert!(mismatched < 0.01, "{mismatched}");
        assert!(resolved_l1 <= 2e-3, "{resolved_l1}");
        for c in 0..3 {
            assert!(
                (gpu_energy[c] / cpu_energy[c] - 1.0).abs() < 1e-3,
                "{gpu_energy:?} {cpu_energy:?}"
            );
        }
        tiled_frame(&gpu, &renderer, &frame, &settings, format);
        let again = image_of(&gpu, &frame, &settings);
        assert!(
            again
                .pixels
                .iter()
                .flatten()
                .zip(image.pixels.iter().flatten())
                .all(|(a, b)| a.to_bits() == b.to_bits()),
            "two frames are bit-identical"
        );
    }
}

#[test]
fn an_overflowing_gpu_resident_tiled_frame_reports_it_and_draws_nothing() {
    let Some(gpu) = gpu_or_skip() else { return };
    let table = three_ghosts();
    let settings = settings();
    let format = wgpu::TextureFormat::Rgba16Float;
    let (renderer, _) = prepared_renderer(&gpu, &table, &settings, format);
    let whole = GpuTiledFrame::new(&gpu.device, &renderer, &settings, &small(128)).unwrap();
    tiled_frame(&gpu, &renderer, &whole, &settings, format);
    let entries = whole.read_stages(&gpu.device, &gpu.queue).unwrap();
    let fine_entries = entries.fine_bins.unwrap().entries();
    let fine_tiles = TileGrid::new(settings.width, settings.height, 8).count();
    assert!(fine_entries > fine_tiles);
    let bounded = TiledSettings {
        max_fine_entries: fine_tiles,
        ..small(128)
    };
    let frame = GpuTiledFrame::new(&gpu.device, &renderer, &settings, &bounded).unwrap();
    let target = tiled_frame(&gpu, &renderer, &frame, &settings, format);
    let stages = frame.read_stages(&gpu.device, &gpu.queue).unwrap();
    assert_eq!(
        stages.overflows,
        vec![BinOverflow {
            stage: "fine",
            needed: fine_entries,
            capacity: fine_tiles,
        }]
    );
    assert!(stages.fine_bins.is_none() && stages.coarse_bins.is_some());
    let image = read_texture(&gpu.device, &gpu.queue, &target).unwrap();
    assert_eq!(image.total_flux(1.0), [0.0; 3]);
}

#[test]
fn a_frame_is_one_submission_and_no_mapping() {
    let Some(gpu) = gpu_or_skip() else { return };
    let table = three_ghosts();
    let settings = settings();
    let format = wgpu::TextureFormat::Rgba16Float;
    let (mut renderer, _) = prepared_renderer(&gpu, &table, &settings, format);
    let tiled = GpuTiledFrame::new(&gpu.device, &renderer, &settings, &small(128)).unwrap();
    let target = create_hdr_target(&gpu.device, settings.width, settings.height, format);
    let view = target.create_view(&Default::default());
    let lights = [Light::white(12.0, -40.0, 1.0)];
    for rasterizer in ["per-ghost", "tiled"] {
        let before = GpuTraffic::now();
        renderer.prepare(&gpu.queue, &lights, &settings).unwrap();
        tiled.prepare(&gpu.queue, &settings).unwrap();
        let mut encoder = gpu.device.create_command_encoder(&Default::default());
        match rasterizer {
            "per-ghost" => renderer.record_frame(&mut encoder, &view, true),
            _ => tiled.record(&mut encoder, &renderer, &view, true),
        }
        gpu_traffic::submit(&gpu.queue, [encoder.finish()]);
        assert_eq!(
            GpuTraffic::since(before),
            GpuTraffic {
                submissions: 1,
                mappings: 0
            },
            "{rasterizer}"
        );
        let image = read_texture(&gpu.device, &gpu.queue, &target).unwrap();
        assert!(
            image.total_flux(1.0)[1] > 0.0,
            "{rasterizer} drew the ghosts"
        );
    }
    let prepared = renderer.prepare(&gpu.queue, &lights, &settings).unwrap();
    let rays = evaluate_ray_grids::<f32>(&table, &prepared, GRID).unwrap();
    let before = GpuTraffic::now();
    GpuTiledRasterizer::new(&gpu.device)
        .rasterize(
            &gpu.device,
            &gpu.queue,
            &rays,
            &prepared,
            renderer.spectral_weights(),
            &settings,
            &TiledSettings::default(),
            &HdrImage::black(settings.width, settings.height),
        )
        .unwrap();
    let staged = GpuTraffic::since(before);
    eprintln!("the staged GPU tiled rasterizer: {staged:?} per frame");
    assert!(staged.submissions > 1 && staged.mappings > 0, "{staged:?}");
}

#[test]
fn into_an_rgba16float_target_the_resident_frame_keeps_the_cpu_baselines_energy() {
    let Some(gpu) = gpu_or_skip() else { return };
    let table = three_ghosts();
    let settings = settings();
    let format = wgpu::TextureFormat::Rgba16Float;
    let (renderer, prepared) = prepared_renderer(&gpu, &table, &settings, format);
    let tiled = TiledSettings {
        interpolation: crate::tiled::QuadInterpolation::TrianglePair,
        ..small(128)
    };
    let frame = GpuTiledFrame::new(&gpu.device, &renderer, &settings, &tiled).unwrap();
    frame.prepare(&gpu.queue, &settings).unwrap();
    let target = tiled_frame(&gpu, &renderer, &frame, &settings, format);
    let image = read_texture(&gpu.device, &gpu.queue, &target).unwrap();
    let rays = gpu_rays(&gpu, &table, &renderer, &prepared);
    let mut baseline = HdrImage::black(settings.width, settings.height);
    crate::ghost_raster::rasterize_ray_grids(
        &rays,
        &prepared,
        renderer.spectral_weights(),
        &settings,
        &mut baseline,
    )
    .unwrap();
    let (gpu_energy, cpu_energy) = (image.total_flux(1.0), baseline.total_flux(1.0));
    let l1 = image.relative_l1_difference(&baseline);
    let view = target.create_view(&Default::default());
    let mut encoder = gpu.device.create_command_encoder(&Default::default());
    renderer.record_frame(&mut encoder, &view, true);
    gpu_traffic::submit(&gpu.queue, [encoder.finish()]);
    let per_ghost = read_texture(&gpu.device, &gpu.queue, &target).unwrap();
    eprintln!(
        "Rgba16Float target: tiled relative L1 {l1:.2e} against the CPU per-ghost baseline, energy {gpu_energy:?} against {cpu_energy:?}; the per-ghost GPU draw blending in Rgba16Float: L1 {:.2e}, energy {:?}",
        per_ghost.relative_l1_difference(&baseline),
        per_ghost.total_flux(1.0)
    );
    assert!(cpu_energy[1] > 0.0);
    assert!(l1 <= 2e-3, "{l1}");
    for c in 0..3 {
        assert!(
            (gpu_energy[c] / cpu_energy[c] - 1.0).abs() < 1e-3,
            "{gpu_energy:?} {cpu_energy:?}"
        );
    }
}
