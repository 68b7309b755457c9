//! Small, deterministic datasets for the tests of this module.

use super::*;
use crate::codec::content_hash;

/// A valid block: a `grid × grid` lattice over the domain, with varied classes.
pub(crate) fn block(zone: u16, wavelength: u16, grid: u16) -> DatasetBlock {
    let domain = SamplingDomain {
        x_min_mm: -4.0 - zone as f32,
        x_max_mm: 4.0,
        y_min_mm: -3.0,
        y_max_mm: 5.0 + wavelength as f32,
    };
    let steps = (grid.max(2) - 1) as f64;
    let mut samples = Vec::new();
    for row in 0..grid {
        for column in 0..grid {
            let entrance_mm = domain.denormalize(
                -1.0 + 2.0 * column as f64 / steps,
                -1.0 + 2.0 * row as f64 / steps,
            );
            let index = (row * grid + column) as usize;
            let class = match index % 6 {
                0 | 1 => SampleClass::Interior,
                2 => SampleClass::Boundary,
                3 => SampleClass::Exterior,
                4 => SampleClass::Invalid(InvalidReason::Clipped),
                _ => SampleClass::Invalid(if index % 12 == 5 {
                    InvalidReason::Missed
                } else {
                    InvalidReason::TotalInternalReflection
                }),
            };
            let outputs = if class.has_outputs() {
                std::array::from_fn(|output| {
                    (index * 7 + output) as f64 * 0.1 - 1.0 / 3.0 + zone as f64
                })
            } else {
                [f64::NAN; crate::coefficient_table::OUTPUT_COUNT]
            };
            samples.push(DatasetSample {
                entrance_mm,
                inputs: domain.normalized_inputs(entrance_mm[0], entrance_mm[1]),
                outputs,
                class,
            });
        }
    }
    DatasetBlock {
        zone,
        wavelength,
        domain,
        grid,
        samples,
    }
}

/// Two zones, two wavelengths, 3 × 3 rays per block.
pub(crate) fn small_dataset(interfaces: [u16; 2]) -> GhostDataset {
    let zone_angles_deg = vec![0.0, 12.5];
    let wavelengths_nm = vec![486.13, 656.27];
    let blocks = (0..2)
        .flat_map(|zone| (0..2).map(move |wavelength| block(zone, wavelength, 3)))
        .collect();
    GhostDataset {
        lens_name: "angenieux-double-gauss".into(),
        lens_hash: content_hash(b"angenieux prescription"),
        interfaces,
        rim_interfaces: [
            interfaces[0] + 1,
            crate::coefficient_table::NO_RIM_INTERFACE,
            crate::coefficient_table::NO_RIM_INTERFACE,
        ],
        wavelengths_nm,
        zone_angles_deg,
        blocks,
    }
}

/// A manifest matching [`small_dataset`].
pub(crate) fn manifest_for_small_datasets() -> DatasetManifest {
    let dataset = small_dataset([3, 1]);
    DatasetManifest::new(
        dataset.lens_name,
        dataset.lens_hash,
        "grid = 3\nzones = 2\n".into(),
        "flarefit 0.1.0 (test)".into(),
        dataset.wavelengths_nm,
        dataset.zone_angles_deg,
    )
}

/// Structural equality that treats NaN outputs as equal (Debug spells every f64 exactly).
pub(crate) fn same_dataset(left: &GhostDataset, right: &GhostDataset) -> bool {
    format!("{left:?}") == format!("{right:?}")
}
