//! Headless mode: a Bevy app with no window renders N frames of a scene's flares into an
//! image target and reads each frame back as linear HDR, for CI and offline renders.
//!
//! The app is Bevy's own render stack (task pools, time, transforms, windows (none open),
//! assets, the renderer
//! on the adapter Bevy picks, images, meshes, cameras, the core 3D pipeline) plus [`LensFlarePlugin`]; the
//! table is loaded through Bevy's asset server. The camera renders into an `Rgba16Float`
//! image with tone mapping and dithering off, so each frame holds the HDR target's linear
//! values: the flare over a black clear colour.

use std::path::PathBuf;

use bevy_app::{App, PluginsState, TaskPoolPlugin};
use bevy_asset::{AssetPlugin, AssetServer, Assets, Handle, LoadState};
use bevy_camera::{Camera, Camera3d, CameraPlugin, ClearColorConfig, RenderTarget};
use bevy_color::Color;
use bevy_core_pipeline::tonemapping::{DebandDither, Tonemapping};
use bevy_core_pipeline::CorePipelinePlugin;
use bevy_diagnostic::FrameCountPlugin;
use bevy_ecs::entity::Entity;
use bevy_image::{Image, ImagePlugin};
use bevy_mesh::MeshPlugin;
use bevy_render::render_asset::RenderAssets;
use bevy_render::render_resource::{PipelineCache, TextureFormat, TextureUsages};
use bevy_render::renderer::{RenderDevice, RenderQueue};
use bevy_render::texture::GpuImage;
use bevy_render::view::Msaa;
use bevy_render::{RenderApp, RenderPlugin};
use bevy_time::TimePlugin;
use bevy_transform::components::Transform;
use bevy_transform::TransformPlugin;
use bevy_window::{ExitCondition, WindowPlugin};
use flarefit_runtime::gpu::read_texture;
use flarefit_runtime::{HdrImage, RuntimeError};

use crate::flare_components::{FlareLight, LensFlare};
use crate::flare_errors::FlareErrors;
use crate::flare_pass::FlarePassCount;
use crate::flare_plugin::LensFlarePlugin;
use crate::flare_table_asset::FlareTableAsset;

/// Most app updates spent waiting for the device, the table and the frames: loading and
/// pipeline compilation take a few updates; this bounds a scene that never draws.
pub const MAX_HEADLESS_UPDATES: usize = 2000;

/// A scene to render headless.
#[derive(Debug, Clone)]
pub struct HeadlessFlareScene {
    /// The folder Bevy's asset server reads (an absolute path, or relative to the working
    /// folder).
    pub asset_folder: PathBuf,
    /// The table's asset path inside `asset_folder`, e.g. `heliar-tronnier.fft`.
    pub table: String,
    /// Target width, pixels.
    pub width: u32,
    /// Target height, pixels.
    pub height: u32,
    /// The camera's transform.
    pub camera: Transform,
    /// The camera's flare settings (the table handle is filled in from `table`).
    pub grid_size: usize,
    /// Most lights per frame.
    pub max_lights: usize,
    /// Per frame, every light and its transform: `frames.len()` frames are rendered.
    pub frames: Vec<Vec<(FlareLight, Transform)>>,
}

/// Why a headless render failed.
#[derive(Debug, thiserror::Error)]
pub enum HeadlessError {
    /// The table did not load (the asset server's error names the path).
    #[error("table `{path}` did not load: {reason}")]
    TableLoad {
        /// The asset path.
        path: String,
        /// The loader's error.
        reason: String,
    },
    /// The flare pass reported an error.
    #[error("{0}")]
    FlarePass(String),
    /// The app never drew every frame.
    #[error("{drawn} of {wanted} frames drawn after {updates} updates")]
    Stalled {
        /// Frames drawn.
        drawn: usize,
        /// Frames asked for.
        wanted: usize,
        /// Updates run.
        updates: usize,
    },
    /// The target could not be read back.
    #[error("reading the frame back: {0}")]
    Readback(#[from] RuntimeError),
    /// A resource the render world should hold is missing (Bevy's renderer did not start).
    #[error("the render world has no {0}: Bevy's renderer did not start")]
    NoRenderer(&'static str),
}

/// Renders `scene.frames.len()` frames and returns each as linear HDR (the camera's
/// target after the flare pass).
///
/// A frame is read back from an update in which the flare pass ran and after which Bevy's
/// pipeline cache has no pipeline waiting; otherwise the same frame's lights are drawn
/// again on the next update. Until Bevy's own shaders have loaded (the first update or
/// two), the camera's output pass (the blit from the HDR main texture into the target
/// image) is skipped for want of its pipeline, so the target is never written: reading it
/// then gave the black (all-zero, alpha 0) frames found before this check.
pub fn render_headless_frames(scene: &HeadlessFlareScene) -> Result<Vec<HdrImage>, HeadlessError> {
    let mut app = headless_app(scene);
    let (image, table) = spawn_camera(&mut app, scene);
    let mut frames = Vec::with_capacity(scene.frames.len());
    let mut lights: Vec<Entity> = Vec::new();
    let mut passes = 0u64;
    for _ in 0..MAX_HEADLESS_UPDATES {
        if frames.len() == scene.frames.len() {
            return Ok(frames);
        }
        for entity in lights.drain(..) {
            app.world_mut().despawn(entity);
        }
        for (light, transform) in &scene.frames[frames.len()] {
            lights.push(app.world_mut().spawn((*light, *transform)).id());
        }
        app.update();
        if let LoadState::Failed(error) = app.world().resource::<AssetServer>().load_state(&table) {
            return Err(HeadlessError::TableLoad {
                path: scene.table.clone(),
                reason: error.to_string(),
            });
        }
        if let Some(message) = app.world().resource::<FlareErrors>().messages().first() {
            return Err(HeadlessError::FlarePass(message.clone()));
        }
        let render_world = app.sub_app(RenderApp).world();
        let count = render_world
            .get_resource::<FlarePassCount>()
            .ok_or(HeadlessError::NoRenderer("flare pass"))?
            .0;
        let pipelines_ready = render_world
            .get_resource::<PipelineCache>()
            .ok_or(HeadlessError::NoRenderer("pipeline cache"))?
            .waiting_pipelines()
            .next()
            .is_none();
        if count > passes {
            passes = count;
            if pipelines_ready {
                frames.push(read_target(&app, &image)?);
            }
        }
    }
    Err(HeadlessError::Stalled {
        drawn: frames.len(),
        wanted: scene.frames.len(),
        updates: MAX_HEADLESS_UPDATES,
    })
}

/// The windowless app, plugins finished.
fn headless_app(scene: &HeadlessFlareScene) -> App {
    let mut app = App::new();
    app.add_plugins((
        TaskPoolPlugin::default(),
        FrameCountPlugin,
        TimePlugin,
        TransformPlugin,
        WindowPlugin {
            primary_window: None,
            exit_condition: ExitCondition::DontExit,
            ..Default::default()
        },
        AssetPlugin {
            file_path: scene.asset_folder.to_string_lossy().into_owned(),
            ..Default::default()
        },
        RenderPlugin {
            synchronous_pipeline_compilation: true,
            ..Default::default()
        },
        ImagePlugin::default(),
        MeshPlugin,
        CameraPlugin,
        CorePipelinePlugin,
        LensFlarePlugin,
    ));
    while app.plugins_state() == PluginsState::Adding {
        bevy_tasks::tick_global_task_pools_on_main_thread();
    }
    app.finish();
    app.cleanup();
    app
}

/// The camera rendering into a fresh `Rgba16Float` image; returns the image and the
/// table's handle.
fn spawn_camera(
    app: &mut App,
    scene: &HeadlessFlareScene,
) -> (Handle<Image>, Handle<FlareTableAsset>) {
    let mut target =
        Image::new_target_texture(scene.width, scene.height, TextureFormat::Rgba16Float, None);
    target.texture_descriptor.usage |= TextureUsages::COPY_SRC;
    let image = app.world_mut().resource_mut::<Assets<Image>>().add(target);
    let table: Handle<FlareTableAsset> = app
        .world()
        .resource::<AssetServer>()
        .load(scene.table.clone());
    let mut flare = LensFlare::new(table.clone());
    flare.grid_size = scene.grid_size;
    flare.max_lights = scene.max_lights;
    app.world_mut().spawn((
        Camera3d::default(),
        Camera {
            clear_color: ClearColorConfig::Custom(Color::BLACK),
            ..Default::default()
        },
        RenderTarget::Image(image.clone().into()),
        Tonemapping::None,
        DebandDither::Disabled,
        Msaa::Off,
        scene.camera,
        flare,
    ));
    (image, table)
}

/// The camera's target as linear HDR, read on Bevy's device.
fn read_target(app: &App, image: &Handle<Image>) -> Result<HdrImage, HeadlessError> {
    let world = app.sub_app(RenderApp).world();
    let device = world
        .get_resource::<RenderDevice>()
        .ok_or(HeadlessError::NoRenderer("RenderDevice"))?;
    let queue = world
        .get_resource::<RenderQueue>()
        .ok_or(HeadlessError::NoRenderer("RenderQueue"))?;
    let images = world
        .get_resource::<RenderAssets<GpuImage>>()
        .ok_or(HeadlessError::NoRenderer("GPU images"))?;
    let target = images
        .get(image.id())
        .ok_or(HeadlessError::NoRenderer("camera target image"))?;
    Ok(read_texture(device.wgpu_device(), queue, &target.texture)?)
}
