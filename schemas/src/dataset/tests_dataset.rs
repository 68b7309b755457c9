//! Ghost dataset round trips and layout.

use super::test_datasets::{block, same_dataset, small_dataset};
use super::*;
use crate::coefficient_table::OUTPUT_COUNT;

#[test]
fn bytes_round_trip_to_the_same_dataset() {
    let dataset = small_dataset([3, 1]);
    let bytes = dataset.to_bytes().unwrap();
    let loaded = GhostDataset::from_bytes(&bytes, "memory").unwrap();
    assert!(same_dataset(&loaded, &dataset));
    assert_eq!(loaded.to_bytes().unwrap(), bytes);
}

#[test]
fn file_round_trip_and_determinism() {
    let directory = tempfile::tempdir().unwrap();
    let path = directory.path().join(small_dataset([3, 1]).file_name());
    let written = small_dataset([3, 1]).save(&path).unwrap();
    assert_eq!(std::fs::read(&path).unwrap(), written);
    assert_eq!(small_dataset([3, 1]).to_bytes().unwrap(), written);
    let loaded = GhostDataset::load(&path).unwrap();
    assert!(same_dataset(&loaded, &small_dataset([3, 1])));
}

#[test]
fn file_layout_is_framed_with_the_dataset_magic() {
    let bytes = small_dataset([3, 1]).to_bytes().unwrap();
    assert_eq!(&bytes[..8], b"FLRFDAT\0");
    assert_eq!(bytes[8..12], 2u32.to_le_bytes());
    assert_eq!(
        u64::from_le_bytes(bytes[12..20].try_into().unwrap()) as usize,
        bytes.len() - 24
    );
}

#[test]
fn one_sample_costs_its_f64s_and_class_tags() {
    let mut one = small_dataset([3, 1]);
    let mut two = one.clone();
    for dataset in [&mut one, &mut two] {
        dataset.zone_angles_deg.truncate(1);
        dataset.wavelengths_nm.truncate(1);
        dataset.blocks.truncate(1);
    }
    one.blocks[0] = block(0, 0, 1);
    two.blocks[0] = block(0, 0, 2);
    // Three more samples: sample 1 is Interior, 2 Boundary, 3 Exterior: 2 entrance, 4 input
    // and 8 output f64 and a 4-byte tag each.
    let difference = two.to_bytes().unwrap().len() - one.to_bytes().unwrap().len();
    assert_eq!(difference, 3 * ((2 + 4 + OUTPUT_COUNT) * 8 + 4));
}

#[test]
fn block_lookup_follows_zone_then_wavelength() {
    let dataset = small_dataset([3, 1]);
    let block = dataset.block(1, 0).unwrap();
    assert_eq!((block.zone, block.wavelength), (1, 0));
    assert!(dataset.block(2, 0).is_none());
    assert!(dataset.block(0, 2).is_none());
}

#[test]
fn samples_lie_on_a_row_major_grid() {
    let block = block(0, 0, 3);
    let [x_p, y_p, r_p, one_minus_r_p] = block.samples[5].inputs;
    assert!(
        (x_p - 1.0).abs() < 1e-12 && y_p.abs() < 1e-12,
        "{x_p} {y_p}"
    );
    assert!((r_p - 1.0).abs() < 1e-12 && one_minus_r_p.abs() < 1e-12);
}

#[test]
fn ghost_file_names_sort_by_interfaces() {
    assert_eq!(ghost_file_name([12, 3]), "ghost_012_003.ffd");
    assert!(ghost_file_name([9, 8]) < ghost_file_name([10, 2]));
}
