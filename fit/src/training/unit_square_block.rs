//! Test support: a training block over the unit square [−1, 1]² mm, for tests that build
//! their samples by hand.

use flarefit_schemas::coefficient_table::SamplingDomain;
use flarefit_schemas::dataset::{DatasetBlock, DatasetSample};

/// Zone 0, wavelength 0, domain [−1, 1]² mm, a `grid` × `grid` grid (0 when the samples
/// are not one), holding `samples` as given.
pub fn unit_square_block(grid: usize, samples: Vec<DatasetSample>) -> DatasetBlock {
    DatasetBlock {
        zone: 0,
        wavelength: 0,
        domain: SamplingDomain {
            x_min_mm: -1.0,
            x_max_mm: 1.0,
            y_min_mm: -1.0,
            y_max_mm: 1.0,
        },
        grid: grid as u16,
        samples,
    }
}
