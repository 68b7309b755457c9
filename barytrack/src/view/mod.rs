//! `barytrack view`: a Rerun recording (`.rrd`) of a run, to be opened with
//! the matching viewer (`pip install rerun-sdk==0.36.3`, then `rerun RUN.rrd`).
//!
//! Timeline `frame` (the run's frame numbers). Entities, all in the global
//! frame (`world`, right-handed, z up):
//! - `world/organism`: the organism's pose per frame (a transform); below it,
//!   in the body frame, `body` (a white sphere), `cells` (the sensory cells as
//!   points) and `sensor_<id>` (one pinhole camera per sensory cell, looking
//!   along the cell's axis, so the viewer can look from any cell);
//! - `world/foods`: the located foods as coloured spheres (colour by item id);
//! - `world/halos`: a translucent halo around each food detected by at least one cell;
//! - `world/detections`: a line from each detecting cell to its food;
//! - `world/path`: the whole located path (static);
//! - `world/bounds`: the bounding box of the whole motion, foods included (static).

pub mod readback;
pub mod scene;

pub use readback::{read_recording_summary, RecordingSummary};
pub use scene::{write_recording, ViewSummary};
