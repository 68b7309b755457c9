//! The components a game puts on its entities: [`LensFlare`] on a camera, [`FlareLight`] on
//! each light whose flare the camera draws.

use bevy_asset::Handle;
use bevy_camera::Hdr;
use bevy_ecs::component::Component;
use bevy_transform::components::Transform;
use flarefit_runtime::{InterpolationMode, Iris};

use crate::flare_table_asset::FlareTableAsset;

/// On a 3D camera: draw the ghosts of every visible [`FlareLight`] with `table` into the
/// camera's HDR target (so the camera is HDR: [`Hdr`] is required), after the main pass
/// and before post-processing (bloom and tone mapping see the flare).
///
/// The table's sensor is mapped onto the whole target, as `flarefit render` maps it; the
/// flare is physically placed when the camera's field of view matches the lens's.
#[derive(Component, Debug, Clone)]
#[require(Hdr)]
pub struct LensFlare {
    /// The fitted table (or scene-export asset).
    pub table: Handle<FlareTableAsset>,
    /// Rays per side of every ghost's grid, G (as `flarefit render --grid`).
    pub grid_size: usize,
    /// Most lights drawn per frame: the brightest (by intensity) are kept.
    pub max_lights: usize,
    /// The aperture's shape.
    pub iris: Iris,
    /// Zone blend of the coefficients.
    pub interpolation: InterpolationMode,
}

impl LensFlare {
    /// `table` with `flarefit render`'s defaults: 64² grids, a round iris, linear zone blend;
    /// up to 4 lights.
    pub fn new(table: Handle<FlareTableAsset>) -> LensFlare {
        LensFlare {
            table,
            grid_size: 64,
            max_lights: 4,
            iris: Iris::Round,
            interpolation: InterpolationMode::default(),
        }
    }
}

/// Where a [`FlareLight`]'s beam comes from, from its entity's transform.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum FlareLightPlacement {
    /// A light at the entity's position (a lamp; a sun placed far away): the beam comes
    /// from the camera-to-entity direction.
    #[default]
    AtPosition,
    /// A light at infinity shining along the entity's forward axis (−Z), like Bevy's
    /// directional light: the beam comes from the entity's +Z.
    AlongForward,
}

/// On a light entity: a light whose ghosts every [`LensFlare`] camera in front of it draws.
#[derive(Component, Debug, Clone, Copy, PartialEq)]
#[require(Transform)]
pub struct FlareLight {
    /// Irradiance of the beam on a plane normal to it, per mm² (the HDR target then holds
    /// irradiance per mm² of sensor, as `flarefit render --intensity`).
    pub intensity: f32,
    /// Linear sRGB tint; `[1, 1, 1]` is an equal-energy white light.
    pub colour: [f32; 3],
    /// How the transform gives the light's direction.
    pub placement: FlareLightPlacement,
}

impl FlareLight {
    /// A white light of `intensity` at the entity's position.
    pub fn white(intensity: f32) -> FlareLight {
        FlareLight {
            intensity,
            colour: [1.0, 1.0, 1.0],
            placement: FlareLightPlacement::AtPosition,
        }
    }
}
