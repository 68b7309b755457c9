//! What a [`LensFlare`] camera draws this frame, gathered in the main world after transforms
//! propagate and extracted to the render world: the table and the camera's lights in its
//! lens frame.

use std::sync::Arc;

use bevy_asset::{AssetId, Assets};
use bevy_ecs::prelude::*;
use bevy_render::extract_component::ExtractComponent;
use bevy_render::sync_component::SyncComponent;
use bevy_render::RenderApp;
use bevy_transform::components::GlobalTransform;
use flarefit_runtime::{FlareTable, InterpolationMode, Iris, Light, LightDirection};

use crate::flare_components::{FlareLight, LensFlare};
use crate::flare_table_asset::FlareTableAsset;
use crate::light_direction::toward_light_in_lens_frame;

/// One camera's flare for one frame. Present on a [`LensFlare`] camera once its table has
/// loaded.
#[derive(Component, Debug, Clone)]
pub struct FlareFrame {
    /// The table's asset id (the render world keeps one renderer per camera and table).
    pub table_id: AssetId<FlareTableAsset>,
    /// The table.
    pub table: Arc<FlareTable>,
    /// The lights in front of the camera, brightest first, at most `max_lights`; their
    /// directions are [`LightDirection::TowardLight`] in the lens frame.
    pub lights: Vec<Light>,
    /// Rays per side of every grid.
    pub grid_size: usize,
    /// Most lights per frame (the renderer's buffers are sized for it).
    pub max_lights: usize,
    /// The aperture's shape.
    pub iris: Iris,
    /// Zone blend of the coefficients.
    pub interpolation: InterpolationMode,
}

impl SyncComponent<RenderApp> for FlareFrame {
    type Target = FlareFrame;
}

impl ExtractComponent<RenderApp> for FlareFrame {
    type QueryData = &'static FlareFrame;
    type QueryFilter = ();
    type Out = FlareFrame;

    fn extract_component(frame: &FlareFrame) -> Option<FlareFrame> {
        Some(frame.clone())
    }
}

/// The lights `camera` sees, as the runtime's [`Light`]s in its lens frame: those behind
/// the camera's plane are left out, the rest sorted by intensity (brightest first, ties in
/// the given order) and cut to `max_lights`.
pub fn lights_seen_by<'a>(
    camera: &GlobalTransform,
    lights: impl IntoIterator<Item = (&'a FlareLight, &'a GlobalTransform)>,
    max_lights: usize,
) -> Vec<Light> {
    let mut seen: Vec<Light> = lights
        .into_iter()
        .filter_map(|(light, transform)| {
            let toward = toward_light_in_lens_frame(camera, transform, light.placement)?;
            Some(Light {
                direction: LightDirection::TowardLight(toward),
                intensity: light.intensity,
                colour: light.colour,
            })
        })
        .collect();
    seen.sort_by(|a, b| b.intensity.total_cmp(&a.intensity));
    seen.truncate(max_lights);
    seen
}

/// Sets every [`LensFlare`] camera's [`FlareFrame`] (removed while its table is not
/// loaded). Runs in `PostUpdate` after transform propagation.
pub fn gather_flare_frames(
    mut commands: Commands,
    cameras: Query<(Entity, &LensFlare, &GlobalTransform, Option<&FlareFrame>)>,
    lights: Query<(&FlareLight, &GlobalTransform)>,
    tables: Res<Assets<FlareTableAsset>>,
) {
    for (entity, flare, camera, previous) in &cameras {
        let Some(asset) = tables.get(&flare.table) else {
            if previous.is_some() {
                commands.entity(entity).remove::<FlareFrame>();
            }
            continue;
        };
        commands.entity(entity).insert(FlareFrame {
            table_id: flare.table.id(),
            table: asset.table.clone(),
            lights: lights_seen_by(camera, &lights, flare.max_lights),
            grid_size: flare.grid_size,
            max_lights: flare.max_lights,
            iris: flare.iris,
            interpolation: flare.interpolation,
        });
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use bevy_transform::components::Transform;

    #[test]
    fn lights_behind_are_dropped_and_the_brightest_kept() {
        let camera = GlobalTransform::IDENTITY;
        let at = |x: f32, z: f32| GlobalTransform::from(Transform::from_xyz(x, 0.0, z));
        let lights = [
            (FlareLight::white(1.0), at(1.0, -10.0)),
            (FlareLight::white(9.0), at(0.0, 10.0)),
            (FlareLight::white(5.0), at(-1.0, -10.0)),
            (FlareLight::white(3.0), at(2.0, -10.0)),
        ];
        let seen = lights_seen_by(&camera, lights.iter().map(|(l, t)| (l, t)), 2);
        let intensities: Vec<f32> = seen.iter().map(|l| l.intensity).collect();
        assert_eq!(intensities, vec![5.0, 3.0]);
        match seen[0].direction {
            LightDirection::TowardLight(v) => assert_eq!(v, [-1.0, 0.0, -10.0]),
            other => panic!("{other:?}"),
        }
    }
}
