//! The local→global map a method estimates for one frame.

use nalgebra::UnitQuaternion;

use crate::barycentric::{combine, BarycentricFrame};
use crate::geometry::{nearest_rotation, Mat3, Vec3};

/// A local (body frame) → global map.
#[derive(Debug, Clone)]
pub enum FrameMap {
    /// Barycentric coordinates relative to four local references, applied to
    /// their global positions (the paper's `G ŵ`).
    Barycentric {
        frame: BarycentricFrame,
        globals: [Vec3; 4],
    },
    /// `x → linear x + translation` (least-squares affine fit).
    Affine { linear: Mat3, translation: Vec3 },
    /// `x → rotation x + translation` (rigid fit).
    Rigid {
        rotation: UnitQuaternion<f64>,
        translation: Vec3,
    },
}

impl FrameMap {
    /// Global position of a point given in this frame's body coordinates.
    pub fn to_global(&self, local: &Vec3) -> Vec3 {
        match self {
            FrameMap::Barycentric { frame, globals } => combine(&frame.coordinates(local), globals),
            FrameMap::Affine {
                linear,
                translation,
            } => linear * local + translation,
            FrameMap::Rigid {
                rotation,
                translation,
            } => rotation * local + translation,
        }
    }

    /// The organism's orientation: exact for the rigid map, the nearest
    /// rotation to the linear part for the affine ones (equal to it without noise).
    pub fn orientation(&self) -> UnitQuaternion<f64> {
        match self {
            FrameMap::Barycentric { frame, globals } => {
                nearest_rotation(&frame.linear_map_to(globals))
            }
            FrameMap::Affine { linear, .. } => nearest_rotation(linear),
            FrameMap::Rigid { rotation, .. } => *rotation,
        }
    }
}
