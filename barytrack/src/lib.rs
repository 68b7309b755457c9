//! barytrack: the barycentric organism tracker and its 3D viewer.
//!
//! A simulated microorganism sits at the origin of its own (body) frame while
//! the environment moves past it; each frame lists the food items' positions
//! in that frame. barytrack recovers the organism's global path and every
//! food's global position, following Bodonyi & Kunkli, "Efficient object
//! location determination and error analysis based on barycentric
//! coordinates" (VCIBA 2020), with three further methods, an error analysis,
//! plots, and a Rerun recording (Bodonyi, Kurucz, Holló & Kunkli, Annales
//! Math. Inform. 2021).
//!
//! Independent of the flarefit crates.

pub mod barycentric;
pub mod bench;
pub mod commands;
pub mod error;
pub mod error_analysis;
pub mod geometry;
pub mod io;
pub mod locate;
pub mod pipeline;
pub mod plot;
pub mod random;
pub mod simulate;
#[cfg(feature = "view")]
pub mod view;

pub use error::{BarytrackError, InputError, Result};
pub use geometry::{Pose, Vec3};
pub use locate::{Method, TrackerSettings};
