//! The render-world side: one [`GpuFlareRenderer`] per camera, built on Bevy's own
//! `RenderDevice`, fed through Bevy's `RenderQueue`, recording into the camera's command
//! encoder and drawing additively into the camera's HDR main texture. [`draw_lens_flares`]
//! runs in the `Core3d` schedule between the main pass and post-processing.

use bevy_asset::AssetId;
use bevy_ecs::prelude::*;
use bevy_platform::collections::HashMap;
use bevy_render::renderer::{RenderContext, RenderQueue, ViewQuery};
use bevy_render::sync_world::MainEntity;
use bevy_render::view::ViewTarget;
use flarefit_runtime::gpu::{GpuFlareRenderer, GpuRendererConfig};
use flarefit_runtime::wgpu::TextureFormat;
use flarefit_runtime::{InterpolationMode, RenderSettings, RuntimeError};

use crate::flare_errors::FlareErrors;
use crate::flare_frame::FlareFrame;
use crate::flare_table_asset::FlareTableAsset;

/// What a renderer was built for; a change rebuilds it.
#[derive(Debug, Clone, Copy, PartialEq)]
struct RendererKey {
    table: AssetId<FlareTableAsset>,
    grid_size: usize,
    max_lights: usize,
    format: TextureFormat,
    interpolation: InterpolationMode,
}

/// Every camera's renderer, by main-world camera entity.
#[derive(Resource, Default)]
pub struct FlareRenderers {
    by_camera: HashMap<Entity, (RendererKey, GpuFlareRenderer)>,
}

/// How many times a camera's flare pass has run (drawn, or found no light in front); the
/// headless driver counts frames by it.
#[derive(Resource, Debug, Default, Clone, Copy, PartialEq, Eq)]
pub struct FlarePassCount(pub u64);

/// Draws the camera's [`FlareFrame`] into its main texture (which must be HDR:
/// `Rgba16Float` or `Rgba32Float`). Errors (a non-HDR camera, a table the device cannot
/// hold, a bad light) are reported through [`FlareErrors`] and the frame goes without the
/// flare.
pub fn draw_lens_flares(
    view: ViewQuery<(&MainEntity, &ViewTarget, &FlareFrame)>,
    queue: Res<RenderQueue>,
    mut renderers: ResMut<FlareRenderers>,
    mut passes: ResMut<FlarePassCount>,
    errors: Res<FlareErrors>,
    mut context: RenderContext,
) {
    let (camera, target, frame) = view.into_inner();
    let camera = camera.id();
    let result = record_flare(camera, target, frame, &queue, &mut renderers, &mut context);
    passes.0 += 1;
    if let Err(error) = result {
        errors.report(format!("camera {camera}: {error}"));
    }
}

/// Builds (or reuses) the camera's renderer, writes the frame's lights and records the
/// passes.
fn record_flare(
    camera: Entity,
    target: &ViewTarget,
    frame: &FlareFrame,
    queue: &RenderQueue,
    renderers: &mut FlareRenderers,
    context: &mut RenderContext,
) -> Result<(), RuntimeError> {
    let format = target.main_texture_format();
    if !matches!(
        format,
        TextureFormat::Rgba16Float | TextureFormat::Rgba32Float
    ) {
        return Err(RuntimeError::setting(
            "camera main texture format",
            format!("{format:?}"),
            "the flare draws into an HDR target: give the camera `Hdr`",
        ));
    }
    let key = RendererKey {
        table: frame.table_id,
        grid_size: frame.grid_size,
        max_lights: frame.max_lights,
        format,
        interpolation: frame.interpolation,
    };
    let reusable = renderers
        .by_camera
        .get(&camera)
        .is_some_and(|(built_for, _)| *built_for == key);
    if !reusable {
        let config = GpuRendererConfig {
            grid_size: frame.grid_size,
            max_lights: frame.max_lights,
            target_format: format,
            interpolation: frame.interpolation,
            max_ray_buffer_bytes: None,
        };
        let device = context.render_device().wgpu_device();
        let renderer = GpuFlareRenderer::new(device, &frame.table, config)?;
        renderers.by_camera.insert(camera, (key, renderer));
    }
    let Some((_, renderer)) = renderers.by_camera.get_mut(&camera) else {
        return Ok(());
    };
    let texture = target.main_texture();
    let header = frame.table.header();
    let mut settings = RenderSettings::new(
        texture.width(),
        texture.height(),
        [header.sensor_width_mm, header.sensor_height_mm],
    );
    settings.iris = frame.iris;
    renderer.prepare(queue, &frame.lights, &settings)?;
    if !frame.lights.is_empty() {
        renderer.record_frame(context.command_encoder(), target.main_texture_view(), false);
    }
    Ok(())
}
