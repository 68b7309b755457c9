//! Every way a ghost dataset file can be wrong gets its own error, and no bytes panic.

use super::test_datasets::small_dataset;
use super::*;
use crate::codec::{self, FrameError};
use crate::coefficient_table::ValidationProblem;
use crate::test_sequence::Sequence;

/// What a case must produce; semantic cases give a substring of the field.
#[derive(Debug, Clone, Copy)]
enum Expected {
    Frame(fn(&FrameError) -> bool),
    Decode,
    LengthMismatch(&'static str),
    NonFinite(&'static str),
    OutOfRange(&'static str),
    Invalid(&'static str),
}

fn check(label: &str, bytes: &[u8], expected: Expected) {
    let error = match GhostDataset::from_bytes(bytes, "case.ffd") {
        Ok(_) => panic!("{label}: loaded, expected {expected:?}"),
        Err(error) => error,
    };
    let message = error.to_string();
    assert!(
        message.starts_with("dataset `case.ffd`: "),
        "{label}: {message}"
    );
    let matched = match (&error, expected) {
        (DatasetError::Frame { frame, .. }, Expected::Frame(is_expected)) => is_expected(frame),
        (DatasetError::Decode { .. }, Expected::Decode) => true,
        (DatasetError::Invalid { problem, .. }, _) => match (problem, expected) {
            (ValidationProblem::LengthMismatch { field, .. }, Expected::LengthMismatch(part))
            | (ValidationProblem::NonFinite { field, .. }, Expected::NonFinite(part))
            | (ValidationProblem::OutOfRange { field, .. }, Expected::OutOfRange(part))
            | (ValidationProblem::Invalid { field, .. }, Expected::Invalid(part)) => {
                field.contains(part)
            }
            _ => false,
        },
        _ => false,
    };
    assert!(matched, "{label}: expected {expected:?}, got {message}");
}

fn valid_bytes() -> Vec<u8> {
    small_dataset([3, 1]).to_bytes().unwrap()
}

fn changed(edit: impl FnOnce(&mut Vec<u8>)) -> Vec<u8> {
    let mut bytes = valid_bytes();
    edit(&mut bytes);
    bytes
}

#[test]
fn container_problems_have_their_own_errors() {
    let length = valid_bytes().len();
    let cases: Vec<(&str, Vec<u8>, Expected)> = vec![
        (
            "empty",
            vec![],
            Expected::Frame(|f| matches!(f, FrameError::TooShort { .. })),
        ),
        (
            "truncated",
            valid_bytes()[..length - 3].to_vec(),
            Expected::Frame(|f| matches!(f, FrameError::Truncated { .. })),
        ),
        (
            "extra byte",
            changed(|b| b.push(1)),
            Expected::Frame(|f| matches!(f, FrameError::TrailingBytes { .. })),
        ),
        (
            "bit flip",
            changed(|b| b[length / 2] ^= 0x20),
            Expected::Frame(|f| matches!(f, FrameError::Checksum { .. })),
        ),
        (
            "huge length",
            changed(|b| b[12..20].copy_from_slice(&u64::MAX.to_le_bytes())),
            Expected::Frame(|f| matches!(f, FrameError::PayloadTooLarge { .. })),
        ),
        (
            "length at the limit",
            changed(|b| b[12..20].copy_from_slice(&MAX_DATASET_PAYLOAD_BYTES.to_le_bytes())),
            Expected::Frame(|f| matches!(f, FrameError::Truncated { .. })),
        ),
        (
            "table magic",
            changed(|b| b[..8].copy_from_slice(b"FLRFTBL\0")),
            Expected::Frame(|f| matches!(f, FrameError::BadMagic { .. })),
        ),
        (
            "version 9",
            changed(|b| b[8] = 9),
            Expected::Frame(|f| matches!(f, FrameError::UnsupportedVersion { found: 9, .. })),
        ),
    ];
    for (label, bytes, expected) in cases {
        check(label, &bytes, expected);
    }
}

#[test]
fn damaged_payloads_are_decode_errors() {
    let payload = codec::encode(&small_dataset([3, 1])).unwrap();
    let mut huge_blocks = payload.clone();
    let blocks_length_at = 8 + "angenieux-double-gauss".len() + 32 + 4 + 6 + (8 + 8) + (8 + 8);
    assert_eq!(
        u64::from_le_bytes(
            huge_blocks[blocks_length_at..blocks_length_at + 8]
                .try_into()
                .unwrap()
        ),
        4
    );
    huge_blocks[blocks_length_at..blocks_length_at + 8]
        .copy_from_slice(&(u64::MAX / 2).to_le_bytes());
    let mut bad_class = payload.clone();
    let last_class_tag = payload.len() - 4;
    assert_eq!(
        &payload[last_class_tag..],
        &[1, 0, 0, 0],
        "last sample is Boundary"
    );
    bad_class[last_class_tag] = 4;
    let cases: Vec<(&str, Vec<u8>)> = vec![
        ("cut short", payload[..payload.len() - 2].to_vec()),
        ("block count 2^63", huge_blocks),
        ("class tag 4", bad_class),
        ("empty", Vec::new()),
    ];
    for (label, damaged) in cases {
        check(
            label,
            &codec::frame(DATASET_FRAME, &damaged),
            Expected::Decode,
        );
    }
}

type Edit = fn(&mut GhostDataset);

#[test]
fn semantic_problems_name_the_field() {
    let cases: Vec<(&str, Edit, Expected)> = vec![
        (
            "NaN input",
            |d| d.blocks[1].samples[4].inputs[2] = f64::NAN,
            Expected::NonFinite("blocks[1].samples[4].inputs[2]"),
        ),
        (
            "input off the domain",
            |d| d.blocks[2].samples[0].inputs[0] += 1e-6,
            Expected::Invalid("blocks[2].samples[0].inputs[0]"),
        ),
        (
            "wrong one minus r",
            |d| d.blocks[0].samples[0].inputs[3] = 0.0,
            Expected::Invalid("blocks[0].samples[0].inputs[3]"),
        ),
        (
            "infinite entrance",
            |d| d.blocks[0].samples[0].entrance_mm[1] = f64::INFINITY,
            Expected::NonFinite("samples[0].entrance_mm[1]"),
        ),
        (
            "NaN output of a valid ray",
            |d| d.blocks[3].samples[2].outputs[4] = f64::NAN,
            Expected::NonFinite("blocks[3].samples[2].outputs[4]"),
        ),
        (
            "NaN output of a clipped ray",
            |d| d.blocks[3].samples[4].outputs[0] = f64::NAN,
            Expected::NonFinite("blocks[3].samples[4].outputs[0]"),
        ),
        (
            "sample missing",
            |d| {
                d.blocks[1].samples.pop();
            },
            Expected::LengthMismatch("blocks[1].samples"),
        ),
        (
            "grid disagrees",
            |d| d.blocks[1].grid = 4,
            Expected::LengthMismatch("blocks[1].samples"),
        ),
        (
            "grid zero",
            |d| {
                d.blocks[0].grid = 0;
                d.blocks[0].samples.clear();
            },
            Expected::OutOfRange("blocks[0].grid"),
        ),
        (
            "block missing",
            |d| {
                d.blocks.pop();
            },
            Expected::LengthMismatch("dataset.blocks"),
        ),
        (
            "blocks swapped",
            |d| d.blocks.swap(1, 2),
            Expected::Invalid("dataset.blocks[1]"),
        ),
        (
            "block zone",
            |d| d.blocks[3].zone = 7,
            Expected::Invalid("dataset.blocks[3]"),
        ),
        (
            "empty domain",
            |d| d.blocks[2].domain.x_max_mm = d.blocks[2].domain.x_min_mm,
            Expected::Invalid("blocks[2].domain"),
        ),
        (
            "NaN domain",
            |d| d.blocks[2].domain.y_min_mm = f32::NAN,
            Expected::NonFinite("blocks[2].domain.y_min_mm"),
        ),
        (
            "interfaces",
            |d| d.interfaces = [1, 3],
            Expected::Invalid("dataset.interfaces"),
        ),
        (
            "lens name",
            |d| d.lens_name.clear(),
            Expected::Invalid("dataset.lens_name"),
        ),
        (
            "repeated wavelength",
            |d| d.wavelengths_nm[1] = d.wavelengths_nm[0],
            Expected::Invalid("dataset.wavelengths_nm[1]"),
        ),
        (
            "zero wavelength",
            |d| d.wavelengths_nm[0] = 0.0,
            Expected::OutOfRange("dataset.wavelengths_nm[0]"),
        ),
        (
            "zones out of order",
            |d| d.zone_angles_deg.reverse(),
            Expected::Invalid("dataset.zone_angles_deg[1]"),
        ),
        (
            "zone above 90",
            |d| d.zone_angles_deg[1] = 91.0,
            Expected::OutOfRange("dataset.zone_angles_deg[1]"),
        ),
    ];
    for (label, edit, expected) in cases {
        let mut dataset = small_dataset([3, 1]);
        edit(&mut dataset);
        check(
            label,
            &dataset.encode_unchecked("case.ffd").unwrap(),
            expected,
        );
    }
}

#[test]
fn undefined_outputs_of_missed_rays_are_not_checked() {
    let mut dataset = small_dataset([3, 1]);
    let sample = &mut dataset.blocks[0].samples[5];
    assert_eq!(sample.class, SampleClass::Invalid(InvalidReason::Missed));
    sample.outputs = [f64::INFINITY; crate::coefficient_table::OUTPUT_COUNT];
    assert!(dataset.to_bytes().is_ok());
}

#[test]
fn oversized_and_missing_files() {
    let directory = tempfile::tempdir().unwrap();
    assert!(matches!(
        GhostDataset::load(directory.path().join("none.ffd")),
        Err(DatasetError::Read { .. })
    ));
    let huge = directory.path().join("huge.ffd");
    std::fs::File::create(&huge)
        .unwrap()
        .set_len(MAX_DATASET_PAYLOAD_BYTES + 25)
        .unwrap();
    assert!(matches!(
        GhostDataset::load(&huge),
        Err(DatasetError::FileTooLarge { .. })
    ));
}

#[test]
fn truncations_and_byte_flips_never_panic() {
    let bytes = valid_bytes();
    for length in 0..bytes.len() {
        assert!(
            GhostDataset::from_bytes(&bytes[..length], "fuzz.ffd").is_err(),
            "length {length}"
        );
    }
    let payload = codec::encode(&small_dataset([3, 1])).unwrap();
    let mut sequence = Sequence(0x5eed_0000_0000_0001);
    let mut loaded = 0;
    for flip in 0..3000 {
        let position = (sequence.next() % payload.len() as u64) as usize;
        let mask = (sequence.next() % 255 + 1) as u8;
        let mut framed_flip = bytes.clone();
        framed_flip[20 + position] ^= mask;
        assert!(
            GhostDataset::from_bytes(&framed_flip, "fuzz.ffd").is_err(),
            "flip {flip} undetected"
        );
        let mut mutated = payload.clone();
        mutated[position] ^= mask;
        let reframed = codec::frame(DATASET_FRAME, &mutated);
        if let Ok(dataset) = GhostDataset::from_bytes(&reframed, "fuzz.ffd") {
            assert_eq!(
                dataset.to_bytes().unwrap(),
                reframed,
                "flip {flip}: loaded but re-encodes differently"
            );
            loaded += 1;
        }
    }
    assert!(loaded > 0 && loaded < 3000, "{loaded}");
}
