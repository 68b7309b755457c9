//! The direction toward a light in the lens frame, from Bevy transforms.
//!
//! Bevy's view space (x right, y up, the camera looking along −z) is the runtime's lens
//! frame (x right, y up, +z from the object side toward the sensor: a light straight ahead
//! is `(0, 0, −1)`), so the direction is the camera-to-light vector in the camera's own
//! axes. It is computed in f64 from the transforms' f32 translations and rotations; the
//! camera's scale is ignored.

use bevy_math::{DQuat, DVec3};
use bevy_transform::components::GlobalTransform;

use crate::flare_components::FlareLightPlacement;

/// The direction from the camera toward the light, in the lens frame (camera axes), not
/// normalized; `None` when the light is behind the camera's plane (z ≥ 0: its beam cannot
/// enter the lens), at the camera, or not finite.
pub fn toward_light_in_lens_frame(
    camera: &GlobalTransform,
    light: &GlobalTransform,
    placement: FlareLightPlacement,
) -> Option<[f64; 3]> {
    let (_, camera_rotation, camera_translation) = camera.to_scale_rotation_translation();
    let camera_rotation: DQuat = camera_rotation.as_dquat().normalize();
    let world = match placement {
        FlareLightPlacement::AtPosition => {
            light.translation().as_dvec3() - camera_translation.as_dvec3()
        }
        FlareLightPlacement::AlongForward => {
            let (_, rotation, _) = light.to_scale_rotation_translation();
            rotation.as_dquat().normalize() * DVec3::Z
        }
    };
    let toward = camera_rotation.inverse() * world;
    (toward.is_finite() && toward.length() > 0.0 && toward.z < 0.0)
        .then_some([toward.x, toward.y, toward.z])
}

#[cfg(test)]
mod tests {
    use super::*;
    use bevy_math::{Quat, Vec3};
    use bevy_transform::components::Transform;
    use flarefit_runtime::LightDirection;

    fn angles_deg(toward: [f64; 3]) -> (f64, f64) {
        let angles = LightDirection::TowardLight(toward).angles().unwrap();
        (
            angles.incidence_rad.to_degrees(),
            angles.azimuth_rad.to_degrees(),
        )
    }

    #[test]
    fn a_light_ahead_of_an_unrotated_camera_has_the_runtimes_angles() {
        let camera = GlobalTransform::IDENTITY;
        let theta = 12f64.to_radians();
        // Above the axis, in front: the beam travels down, azimuth 180° by the runtime's rule.
        let light = GlobalTransform::from(Transform::from_xyz(
            0.0,
            (100.0 * theta.sin()) as f32,
            (-100.0 * theta.cos()) as f32,
        ));
        let (incidence, azimuth) = angles_deg(
            toward_light_in_lens_frame(&camera, &light, FlareLightPlacement::AtPosition).unwrap(),
        );
        assert!((incidence - 12.0).abs() < 1e-5, "{incidence}");
        assert!((azimuth.abs() - 180.0).abs() < 1e-5, "{azimuth}");
        let ahead = GlobalTransform::from(Transform::from_xyz(0.0, 0.0, -5.0));
        let (incidence, _) = angles_deg(
            toward_light_in_lens_frame(&camera, &ahead, FlareLightPlacement::AtPosition).unwrap(),
        );
        assert_eq!(incidence, 0.0);
    }

    #[test]
    fn the_direction_follows_the_camera_not_the_world() {
        // Camera at (3, 1, 2) turned 90° to the left (looking along −x); the light 10 units
        // along −x of it is straight ahead, whatever the world axes say.
        let turn = Quat::from_rotation_y(std::f32::consts::FRAC_PI_2);
        let camera = GlobalTransform::from(Transform::from_xyz(3.0, 1.0, 2.0).with_rotation(turn));
        let light = GlobalTransform::from(Transform::from_xyz(-7.0, 1.0, 2.0));
        let toward =
            toward_light_in_lens_frame(&camera, &light, FlareLightPlacement::AtPosition).unwrap();
        assert!(
            toward[0].abs() < 1e-5 && toward[1].abs() < 1e-5,
            "{toward:?}"
        );
        assert!((toward[2] + 10.0).abs() < 1e-5, "{toward:?}");
        // A light 10 units along +x is behind that camera.
        let behind = GlobalTransform::from(Transform::from_xyz(13.0, 1.0, 2.0));
        assert_eq!(
            toward_light_in_lens_frame(&camera, &behind, FlareLightPlacement::AtPosition),
            None
        );
        assert_eq!(
            toward_light_in_lens_frame(&camera, &camera, FlareLightPlacement::AtPosition),
            None
        );
    }

    #[test]
    fn a_directional_light_comes_from_its_back_wherever_it_stands() {
        let camera = GlobalTransform::IDENTITY;
        // Shining along −z from anywhere: the beam comes from straight ahead.
        let sun = GlobalTransform::from(Transform::from_xyz(50.0, -20.0, 9.0));
        let toward = toward_light_in_lens_frame(&camera, &sun, FlareLightPlacement::AlongForward);
        assert_eq!(toward, None, "a sun shining along −z is behind the camera");
        let facing = GlobalTransform::from(
            Transform::from_xyz(50.0, -20.0, 9.0).looking_to(Vec3::Z, Vec3::Y),
        );
        let toward =
            toward_light_in_lens_frame(&camera, &facing, FlareLightPlacement::AlongForward)
                .unwrap();
        let (incidence, _) = angles_deg(toward);
        assert!(incidence < 1e-5, "{incidence}");
    }
}
