//! [`LensFlarePlugin`]: the asset, the main-world gathering and the render-world pass.

use bevy_app::{App, Plugin, PostUpdate};
use bevy_asset::AssetApp;
use bevy_core_pipeline::schedule::{Core3d, Core3dSystems};
use bevy_ecs::schedule::IntoScheduleConfigs;
use bevy_render::extract_component::ExtractComponentPlugin;
use bevy_render::RenderApp;
use bevy_transform::TransformSystems;

use crate::flare_errors::FlareErrors;
use crate::flare_frame::{gather_flare_frames, FlareFrame};
use crate::flare_pass::{draw_lens_flares, FlarePassCount, FlareRenderers};
use crate::flare_table_asset::{FlareTableAsset, FlareTableLoader};

/// Lens flares for Bevy: loads `.fft` tables as [`FlareTableAsset`]s and draws the flare of
/// every [`crate::FlareLight`] into every [`crate::LensFlare`] camera's HDR target. Add it
/// after Bevy's render and core-pipeline plugins (`DefaultPlugins`).
#[derive(Debug, Default, Clone, Copy)]
pub struct LensFlarePlugin;

impl Plugin for LensFlarePlugin {
    fn build(&self, app: &mut App) {
        let errors = FlareErrors::default();
        app.init_asset::<FlareTableAsset>()
            .register_asset_loader(FlareTableLoader)
            .insert_resource(errors.clone())
            .add_plugins(ExtractComponentPlugin::<FlareFrame>::default())
            .add_systems(
                PostUpdate,
                gather_flare_frames.after(TransformSystems::Propagate),
            );
        let Some(render_app) = app.get_sub_app_mut(RenderApp) else {
            return;
        };
        render_app
            .insert_resource(errors)
            .init_resource::<FlareRenderers>()
            .init_resource::<FlarePassCount>()
            .add_systems(
                Core3d,
                draw_lens_flares
                    .after(Core3dSystems::MainPass)
                    .before(Core3dSystems::EarlyPostProcess),
            );
    }
}
