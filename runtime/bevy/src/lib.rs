//! flarefit-bevy: lens flares from a fitted flarefit table in Bevy.
//!
//! - [`FlareTableAsset`] is a table (or scene-export asset) loaded through Bevy's asset
//!   server (`.fft`), validated by the runtime's loader.
//! - [`LensFlare`] on a 3D camera and [`FlareLight`] on light entities: each frame the
//!   lights in front of the camera are turned into the runtime's lights in the camera's
//!   lens frame ([`toward_light_in_lens_frame`]; Bevy's view space is the lens frame).
//! - [`LensFlarePlugin`] draws them with the runtime's
//!   [`flarefit_runtime::gpu::GpuFlareRenderer`], built on Bevy's own `RenderDevice`, fed
//!   through its `RenderQueue` and recording into the camera's command encoder, in the
//!   `Core3d` schedule between the main pass and post-processing, additively into the
//!   camera's HDR main texture. Bevy 0.20 and the runtime share one wgpu (30), so the
//!   device, queue and texture views are the same types, with no copies.
//! - [`render_headless_frames`] runs a windowless app and reads N frames back as linear
//!   HDR; [`write_png_frames`] writes them as PNGs tone mapped like `flarefit render`'s.

mod flare_components;
mod flare_errors;
mod flare_frame;
mod flare_pass;
mod flare_plugin;
mod flare_table_asset;
mod headless_frames;
mod light_direction;
mod png_frames;

pub use flare_components::{FlareLight, FlareLightPlacement, LensFlare};
pub use flare_errors::FlareErrors;
pub use flare_frame::{gather_flare_frames, lights_seen_by, FlareFrame};
pub use flare_pass::{draw_lens_flares, FlarePassCount, FlareRenderers};
pub use flare_plugin::LensFlarePlugin;
pub use flare_table_asset::{
    FlareTableAsset, FlareTableLoadError, FlareTableLoader, FLARE_TABLE_EXTENSIONS,
};
pub use headless_frames::{
    render_headless_frames, HeadlessError, HeadlessFlareScene, MAX_HEADLESS_UPDATES,
};
pub use light_direction::toward_light_in_lens_frame;
pub use png_frames::{automatic_exposure, tone_mapped_rgb, write_png_frames, PngFrameError};
