//! Training data: for each ghost, angle zone and wavelength, the rays of a grid over the
//! ghost's sampling domain on the entrance plane, with their exact outputs, validity class
//! and weight. Generated ghost by ghost (and zone by zone) so that memory never grows with
//! the number of ghosts.

pub mod block_columns;
pub mod probe_grid;
pub mod rim_group_selection;
pub mod sample_classification;
pub mod sample_weights;
pub mod sampling_domain_probe;
pub mod trace_clock;
#[cfg(test)]
pub mod unit_square_block;
pub mod zone_block;

pub use block_columns::BlockColumns;
pub use sample_classification::classify_trace;
pub use sample_weights::{block_weights, block_weights_of_columns};
pub use sampling_domain_probe::probe_sampling_domain;
pub use zone_block::{trace_zone_block, GhostTracer, TrainingTracer};
