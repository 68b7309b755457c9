//! The optical model and the exact f64 sequential ghost ray tracer of flarefit.
//!
//! A lens is a plain list of interfaces ([`OpticalSystem`]); a ray follows a [`RayPath`]
//! (the plain path or a ghost (a, b)); the tracer is a handful of small pure functions:
//! [`surface_intersection`], [`fresnel`], and the loop in [`sequential_trace`]. Units are
//! millimetres and nanometres; the frame has +z along the axis toward the sensor and z = 0 at
//! the first vertex (see DESIGN.md, "Frames").

pub mod batch_trace;
pub mod collimated_beam;
pub mod complex_number;
pub mod fresnel;
pub mod ghost_enumeration;
pub mod ghost_intensity;
pub mod medium;
pub mod optical_system;
pub mod packet;
pub mod paraxial;
pub mod ray_path;
pub mod ray_trace_result;
pub mod rim_groups;
pub mod sequential_trace;
pub mod surface_intersection;
pub mod vector3;

pub use batch_trace::{
    trace_beam_grid, trace_beam_grid_packets, trace_rays, trace_rays_packets, EntranceGrid,
};
pub use ghost_enumeration::{enumerate_ghosts, Ghost, GhostRule};
pub use optical_system::{Interface, OpticalSystem, SystemError};
pub use packet::{trace_packets, trace_packets_with, PacketLanes};
pub use paraxial::{paraxial_properties, ParaxialProperties};
pub use ray_path::RayPath;
pub use ray_trace_result::{RayOutputs, RayStatus, RayTrace};
pub use rim_groups::{RimGroups, RIM_GROUP_COUNT, SHARED_RIM_GROUP};
pub use sequential_trace::{trace_ray, PreparedPath, Ray};
pub use vector3::Vector3;
pub mod import;
pub mod library;
