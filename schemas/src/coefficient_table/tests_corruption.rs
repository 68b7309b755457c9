//! Every way a table file can be wrong gets its own error, and no bytes make loading panic.

use super::test_tables::{header, small_table};
use super::*;
use crate::codec::{self, FrameError, FRAME_HEADER_BYTES};
use crate::test_sequence::Sequence;

/// The error a case must produce. `field` cases match a substring of the problem's field.
#[derive(Debug, Clone, Copy)]
enum Expected {
    TooShort,
    BadMagic,
    UnsupportedVersion,
    PayloadTooLarge,
    Truncated,
    TrailingBytes,
    Checksum,
    Decode,
    LengthMismatch(&'static str),
    NonFinite(&'static str),
    OutOfRange(&'static str),
    Invalid(&'static str),
}

/// Loads `bytes` as `case.fft` and asserts the error is `expected` and that its message
/// names the file.
fn check(label: &str, bytes: &[u8], expected: Expected) {
    let error = match CoefficientTable::from_bytes(bytes, "case.fft") {
        Ok(_) => panic!("{label}: loaded, expected {expected:?}"),
        Err(error) => error,
    };
    check_error(label, &error, expected);
}

/// Asserts that `error` is `expected` and that its message names `case.fft`.
fn check_error(label: &str, error: &TableError, expected: Expected) {
    let message = error.to_string();
    assert!(
        message.starts_with("table `case.fft`: "),
        "{label}: {message}"
    );
    let matched = match (error, expected) {
        (TableError::Frame { frame, .. }, _) => matches!(
            (frame, expected),
            (FrameError::TooShort { .. }, Expected::TooShort)
                | (FrameError::BadMagic { .. }, Expected::BadMagic)
                | (
                    FrameError::UnsupportedVersion { .. },
                    Expected::UnsupportedVersion
                )
                | (
                    FrameError::PayloadTooLarge { .. },
                    Expected::PayloadTooLarge
                )
                | (FrameError::Truncated { .. }, Expected::Truncated)
                | (FrameError::TrailingBytes { .. }, Expected::TrailingBytes)
                | (FrameError::Checksum { .. }, Expected::Checksum)
        ),
        (TableError::Decode { .. }, Expected::Decode) => true,
        (TableError::Invalid { problem, .. }, _) => match (problem, expected) {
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
    small_table().to_bytes().unwrap()
}

fn with_length_field(claimed: u64) -> Vec<u8> {
    let mut bytes = valid_bytes();
    bytes[12..20].copy_from_slice(&claimed.to_le_bytes());
    bytes
}

fn changed(edit: impl FnOnce(&mut Vec<u8>)) -> Vec<u8> {
    let mut bytes = valid_bytes();
    edit(&mut bytes);
    bytes
}

/// A correctly framed (valid CRC) payload.
fn reframed(payload: &[u8]) -> Vec<u8> {
    codec::frame(TABLE_FRAME, payload)
}

/// The table after `edit`, encoded without validation and correctly framed.
fn edited_table(edit: impl FnOnce(&mut CoefficientTable)) -> Vec<u8> {
    let mut table = small_table();
    edit(&mut table);
    table.encode_unchecked("case.fft").unwrap()
}

#[test]
fn container_problems_have_their_own_errors() {
    let length = valid_bytes().len();
    let payload_length = (length - 24) as u64;
    let cases: Vec<(&str, Vec<u8>, Expected)> = vec![
        ("empty", vec![], Expected::TooShort),
        (
            "shorter than the header",
            valid_bytes()[..19].to_vec(),
            Expected::TooShort,
        ),
        (
            "header without payload",
            valid_bytes()[..24].to_vec(),
            Expected::Truncated,
        ),
        (
            "missing last byte",
            valid_bytes()[..length - 1].to_vec(),
            Expected::Truncated,
        ),
        (
            "half the file",
            valid_bytes()[..length / 2].to_vec(),
            Expected::Truncated,
        ),
        (
            "extra byte",
            changed(|bytes| bytes.push(0)),
            Expected::TrailingBytes,
        ),
        (
            "payload bit flipped",
            changed(|bytes| bytes[FRAME_HEADER_BYTES + 5] ^= 0x04),
            Expected::Checksum,
        ),
        (
            "last payload byte flipped",
            changed(|bytes| bytes[length - 5] ^= 0x80),
            Expected::Checksum,
        ),
        (
            "checksum flipped",
            changed(|bytes| bytes[length - 1] ^= 0x01),
            Expected::Checksum,
        ),
        (
            "length claims u64::MAX",
            with_length_field(u64::MAX),
            Expected::PayloadTooLarge,
        ),
        (
            "length just over the limit",
            with_length_field(MAX_TABLE_PAYLOAD_BYTES + 1),
            Expected::PayloadTooLarge,
        ),
        (
            "length at the limit",
            with_length_field(MAX_TABLE_PAYLOAD_BYTES),
            Expected::Truncated,
        ),
        (
            "length one more",
            with_length_field(payload_length + 1),
            Expected::Truncated,
        ),
        (
            "length one less",
            with_length_field(payload_length - 1),
            Expected::TrailingBytes,
        ),
        ("length zero", with_length_field(0), Expected::TrailingBytes),
        (
            "magic",
            changed(|bytes| bytes[0] = b'G'),
            Expected::BadMagic,
        ),
        (
            "magic terminator",
            changed(|bytes| bytes[7] = b'X'),
            Expected::BadMagic,
        ),
        (
            "dataset magic",
            changed(|bytes| bytes[..8].copy_from_slice(b"FLRFDAT\0")),
            Expected::BadMagic,
        ),
        (
            "version 6",
            changed(|bytes| bytes[8] = 6),
            Expected::UnsupportedVersion,
        ),
        (
            "version 4 (quantized integers capped at 2²², steps enlarged to cover them)",
            changed(|bytes| bytes[8] = 4),
            Expected::UnsupportedVersion,
        ),
        (
            "version 3 (LEB128 coefficient stream, f32 zone statistics)",
            changed(|bytes| bytes[8] = 3),
            Expected::UnsupportedVersion,
        ),
        (
            "version 2 (one fitted rho instead of three rim ratios)",
            changed(|bytes| bytes[8] = 2),
            Expected::UnsupportedVersion,
        ),
        (
            "version 1 (f32 coefficients, before quantization)",
            changed(|bytes| bytes[8] = 1),
            Expected::UnsupportedVersion,
        ),
        (
            "version 0",
            changed(|bytes| bytes[8] = 0),
            Expected::UnsupportedVersion,
        ),
        (
            "version high byte",
            changed(|bytes| bytes[11] = 1),
            Expected::UnsupportedVersion,
        ),
    ];
    for (label, bytes, expected) in cases {
        check(label, &bytes, expected);
    }
}

#[test]
fn payload_problems_are_decode_errors() {
    let payload = codec::encode(&small_table()).unwrap();
    let lens_name_length = small_table().header.lens_name.len();
    let option_tag = 8 + lens_name_length;
    let mut bad_option = payload.clone();
    bad_option[option_tag] = 2;
    let mut bad_utf8 = payload.clone();
    bad_utf8[8] = 0xff;
    let mut huge_name = payload.clone();
    huge_name[..8].copy_from_slice(&(1u64 << 40).to_le_bytes());
    let mut extra = payload.clone();
    extra.push(0);
    let cases: Vec<(&str, Vec<u8>, Expected)> = vec![
        ("empty payload", reframed(&[]), Expected::Decode),
        (
            "payload cut short",
            reframed(&payload[..payload.len() - 1]),
            Expected::Decode,
        ),
        ("byte after the table", reframed(&extra), Expected::Decode),
        ("option tag 2", reframed(&bad_option), Expected::Decode),
        ("name not UTF-8", reframed(&bad_utf8), Expected::Decode),
        ("name length 2^40", reframed(&huge_name), Expected::Decode),
        ("zeros", reframed(&[0u8; 64]), Expected::Decode),
    ];
    for (label, bytes, expected) in cases {
        check(label, &bytes, expected);
    }
}

type Edit = fn(&mut CoefficientTable);

#[test]
fn semantic_problems_name_the_field() {
    let cases: Vec<(&str, Edit, Expected)> = vec![
        (
            "NaN coefficient",
            |t| t.ghosts[0].coefficients[7] = f32::NAN,
            Expected::NonFinite("ghost (4,1).coefficients[7]"),
        ),
        (
            "infinite coefficient",
            |t| t.ghosts[1].coefficients[0] = f32::INFINITY,
            Expected::NonFinite("ghost (7,5).coefficients[0]"),
        ),
        (
            "coefficient missing",
            |t| {
                t.ghosts[0].coefficients.pop();
            },
            Expected::LengthMismatch("coefficients"),
        ),
        (
            "coefficient extra",
            |t| t.ghosts[1].coefficients.push(0.0),
            Expected::LengthMismatch("coefficients"),
        ),
        (
            "one wavelength of coefficients missing",
            |t| {
                let systems = 3 * 13;
                t.ghosts[0].coefficients.truncate(systems);
            },
            Expected::LengthMismatch("coefficients"),
        ),
        (
            "wavelength added",
            |t| t.header.wavelengths_nm.push(550.0),
            Expected::LengthMismatch("coefficients"),
        ),
        (
            "rmse missing",
            |t| {
                t.ghosts[0].rmse.pop();
            },
            Expected::LengthMismatch("rmse"),
        ),
        (
            "domain missing",
            |t| {
                t.ghosts[0].domains.pop();
            },
            Expected::LengthMismatch("domains"),
        ),
        (
            "flag extra",
            |t| t.ghosts[0].zone_flags.push(ZoneFlag::Ok),
            Expected::LengthMismatch("zone_flags"),
        ),
        (
            "condition missing",
            |t| {
                t.ghosts[1].zone_condition.pop();
            },
            Expected::LengthMismatch("zone_condition"),
        ),
        (
            "valid fraction missing",
            |t| {
                t.ghosts[1].valid_fraction.pop();
            },
            Expected::LengthMismatch("valid_fraction"),
        ),
        (
            "five term lists",
            |t| {
                t.ghosts[0].output_terms.pop();
            },
            Expected::LengthMismatch("output_terms"),
        ),
        (
            "five coefficient steps",
            |t| {
                t.ghosts[0].coefficient_steps.pop();
            },
            Expected::LengthMismatch("coefficient_steps"),
        ),
        (
            "negative coefficient step",
            |t| t.ghosts[1].coefficient_steps[2] = -1e-3,
            Expected::OutOfRange("ghost (7,5).coefficient_steps[2]"),
        ),
        (
            "seven term lists",
            |t| t.ghosts[0].output_terms.push(vec![0]),
            Expected::LengthMismatch("output_terms"),
        ),
        (
            "zone added to the header",
            |t| t.header = header(4, &t.header.wavelengths_nm),
            Expected::LengthMismatch("ghost (4,1).domains"),
        ),
        (
            "exponent 16",
            |t| t.ghosts[0].monomials[1][2] = 16,
            Expected::OutOfRange("ghost (4,1).monomials[1][2]"),
        ),
        (
            "exponent 255",
            |t| t.ghosts[1].monomials[0][0] = 255,
            Expected::OutOfRange("monomials[0][0]"),
        ),
        (
            "repeated monomial",
            |t| t.ghosts[0].monomials[2] = t.ghosts[0].monomials[0],
            Expected::Invalid("monomials[2]"),
        ),
        (
            "unused monomial",
            |t| t.ghosts[1].monomials.push([5, 5, 5, 5]),
            Expected::Invalid("monomials[2]"),
        ),
        (
            "no monomials",
            |t| t.ghosts[1].monomials.clear(),
            Expected::OutOfRange("monomials (count)"),
        ),
        (
            "term index past the monomials",
            |t| t.ghosts[0].output_terms[2][1] = 3,
            Expected::OutOfRange("output_terms[2][1] (x_s)"),
        ),
        (
            "term index u16::MAX",
            |t| t.ghosts[0].output_terms[5][0] = u16::MAX,
            Expected::OutOfRange("output_terms[5][0] (rho_sq_1)"),
        ),
        (
            "repeated term",
            |t| t.ghosts[0].output_terms[3][2] = 0,
            Expected::Invalid("output_terms[3][2] (y_s)"),
        ),
        (
            "output without terms",
            |t| t.ghosts[1].output_terms[4].clear(),
            Expected::Invalid("output_terms[4] (tau)"),
        ),
        (
            "interfaces in the wrong order",
            |t| t.ghosts[0].interfaces = [1, 4],
            Expected::Invalid("ghost (1,4).interfaces"),
        ),
        (
            "equal interfaces",
            |t| t.ghosts[0].interfaces = [3, 3],
            Expected::Invalid("interfaces"),
        ),
        (
            "repeated ghost",
            |t| t.ghosts[1].interfaces = [4, 1],
            Expected::Invalid("ghosts[1].interfaces"),
        ),
        (
            "NaN domain",
            |t| t.ghosts[0].domains[1].x_max_mm = f32::NAN,
            Expected::NonFinite("domains[1] (zone 1).x_max_mm"),
        ),
        (
            "empty domain",
            |t| t.ghosts[0].domains[2].y_max_mm = -12.0,
            Expected::Invalid("domains[2]"),
        ),
        (
            "negative rmse",
            |t| t.ghosts[0].rmse[4] = -1.0,
            Expected::OutOfRange("rmse[4] (zone 0, output tau)"),
        ),
        (
            "one rim named by both dedicated rim outputs",
            |t| t.ghosts[0].rim_interfaces = [3, NO_RIM_INTERFACE, 3],
            Expected::Invalid("ghost (4,1).rim_interfaces"),
        ),
        (
            "NaN rmse",
            |t| t.ghosts[0].rmse[9] = f32::NAN,
            Expected::NonFinite("rmse[9] (zone 1, output x_a)"),
        ),
        (
            "neighbour out of range",
            |t| t.ghosts[0].zone_flags[0] = ZoneFlag::UsedNeighbour { zone: 3 },
            Expected::OutOfRange("zone_flags[0].zone"),
        ),
        (
            "own neighbour",
            |t| t.ghosts[0].zone_flags[1] = ZoneFlag::UsedNeighbour { zone: 1 },
            Expected::Invalid("zone_flags[1].zone"),
        ),
        (
            "zero lambda",
            |t| t.ghosts[0].zone_flags[0] = ZoneFlag::Regularized { lambda: 0.0 },
            Expected::OutOfRange("zone_flags[0].lambda"),
        ),
        (
            "NaN condition flag",
            |t| {
                t.ghosts[0].zone_flags[0] = ZoneFlag::IllConditioned {
                    condition: f32::NAN,
                }
            },
            Expected::NonFinite("zone_flags[0].condition"),
        ),
        (
            "valid fraction 2 in flag",
            |t| {
                t.ghosts[0].zone_flags[2] = ZoneFlag::FewValidSamples {
                    valid_fraction: 2.0,
                }
            },
            Expected::OutOfRange("zone_flags[2].valid_fraction"),
        ),
        (
            "negative condition",
            |t| t.ghosts[1].zone_condition[0] = -1.0,
            Expected::OutOfRange("zone_condition[0]"),
        ),
        (
            "valid fraction above 1",
            |t| t.ghosts[1].valid_fraction[2] = 1.5,
            Expected::OutOfRange("valid_fraction[2]"),
        ),
        (
            "peak tau above 1",
            |t| t.ghosts[1].peak_tau = 1.5,
            Expected::OutOfRange("peak_tau"),
        ),
        (
            "negative energy rank",
            |t| t.ghosts[1].energy_rank = -2.0,
            Expected::OutOfRange("energy_rank"),
        ),
        (
            "infinite energy rank",
            |t| t.ghosts[1].energy_rank = f32::INFINITY,
            Expected::NonFinite("energy_rank"),
        ),
        (
            "empty lens name",
            |t| t.header.lens_name.clear(),
            Expected::Invalid("header.lens_name"),
        ),
        (
            "empty lens position",
            |t| t.header.lens_position = Some(String::new()),
            Expected::Invalid("header.lens_position"),
        ),
        (
            "empty generator",
            |t| t.header.generator.clear(),
            Expected::Invalid("header.generator"),
        ),
        (
            "output count 7",
            |t| t.header.output_count = 7,
            Expected::OutOfRange("header.output_count"),
        ),
        (
            "no wavelengths",
            |t| t.header.wavelengths_nm.clear(),
            Expected::OutOfRange("header.wavelengths_nm (count)"),
        ),
        (
            "negative wavelength",
            |t| t.header.wavelengths_nm[1] = -550.0,
            Expected::OutOfRange("header.wavelengths_nm[1]"),
        ),
        (
            "NaN wavelength",
            |t| t.header.wavelengths_nm[0] = f32::NAN,
            Expected::NonFinite("header.wavelengths_nm[0]"),
        ),
        (
            "repeated wavelength",
            |t| t.header.wavelengths_nm[1] = t.header.wavelengths_nm[0],
            Expected::Invalid("header.wavelengths_nm[1]"),
        ),
        (
            "no zones",
            |t| t.header.zone_angles_deg.clear(),
            Expected::OutOfRange("header.zone_angles_deg (count)"),
        ),
        (
            "zones out of order",
            |t| t.header.zone_angles_deg.swap(0, 1),
            Expected::Invalid("header.zone_angles_deg[1]"),
        ),
        (
            "repeated zone angle",
            |t| t.header.zone_angles_deg[1] = 0.0,
            Expected::Invalid("header.zone_angles_deg[1]"),
        ),
        (
            "zone angle 90",
            |t| t.header.zone_angles_deg[2] = 90.0,
            Expected::OutOfRange("header.zone_angles_deg[2]"),
        ),
        (
            "negative zone angle",
            |t| t.header.zone_angles_deg[0] = -1.0,
            Expected::OutOfRange("header.zone_angles_deg[0]"),
        ),
        (
            "uneven zones",
            |t| t.header.zone_angles_deg[1] = 20.0,
            Expected::Invalid("header.zone_angles_deg[1]"),
        ),
        (
            "spacing disagrees",
            |t| t.header.zone_spacing_deg = 29.0,
            Expected::Invalid("header.zone_angles_deg[1]"),
        ),
        (
            "zero spacing",
            |t| t.header.zone_spacing_deg = 0.0,
            Expected::OutOfRange("header.zone_spacing_deg"),
        ),
        (
            "range disagrees",
            |t| t.header.zone_range_deg[1] = 50.0,
            Expected::Invalid("header.zone_range_deg[1]"),
        ),
        (
            "NaN range",
            |t| t.header.zone_range_deg[0] = f32::NAN,
            Expected::NonFinite("header.zone_range_deg[0]"),
        ),
        (
            "zero sensor width",
            |t| t.header.sensor_width_mm = 0.0,
            Expected::OutOfRange("header.sensor_width_mm"),
        ),
        (
            "NaN sensor height",
            |t| t.header.sensor_height_mm = f32::NAN,
            Expected::NonFinite("header.sensor_height_mm"),
        ),
        (
            "negative stop",
            |t| t.header.stop_semi_aperture_mm = -8.5,
            Expected::OutOfRange("header.stop_semi_aperture_mm"),
        ),
        (
            "infinite entrance plane",
            |t| t.header.entrance_plane_z_mm = f32::NEG_INFINITY,
            Expected::NonFinite("header.entrance_plane_z_mm"),
        ),
        (
            "zero focal length",
            |t| t.header.efl_mm = 0.0,
            Expected::OutOfRange("header.efl_mm"),
        ),
    ];
    for (label, edit, expected) in cases {
        // In memory, validation finds the broken rule itself.
        let mut table = small_table();
        edit(&mut table);
        match table.validate("case.fft") {
            Ok(()) => panic!("{label}: validated, expected {expected:?}"),
            Err(error) => check_error(label, &error, expected),
        }
        // On disk, the same edit is refused too: by the same rule, or already while
        // decoding where the coefficient stream cannot be laid out without it (term lists,
        // steps and the coefficient count fix the stream's layout).
        let bytes = edited_table(edit);
        match CoefficientTable::from_bytes(&bytes, "case.fft") {
            Ok(_) => panic!("{label}: loaded, expected {expected:?}"),
            Err(TableError::Decode { message, .. }) => assert!(
                message.contains("coefficient"),
                "{label}: decode error without the coefficient layout: {message}"
            ),
            Err(error) => check_error(label, &error, expected),
        }
    }
}

#[test]
fn error_message_reads_as_a_sentence() {
    let bytes = valid_bytes();
    let error =
        CoefficientTable::from_bytes(&bytes[..1000.min(bytes.len() - 1)], "x.fft").unwrap_err();
    let claimed = bytes.len() - 24;
    assert_eq!(
        error.to_string(),
        format!(
            "table `x.fft`: truncated: header says {claimed} payload bytes ({} bytes with header and checksum), file has {} bytes",
            bytes.len(),
            1000.min(bytes.len() - 1)
        )
    );
    let error = CoefficientTable::from_bytes(
        &edited_table(|t| t.ghosts[0].coefficients[7] = f32::NAN),
        "x.fft",
    )
    .unwrap_err();
    assert_eq!(
        error.to_string(),
        "table `x.fft`: ghost (4,1).coefficients[7] (zone 0, wavelength 0, output y_s, term 0) is NaN, expected a finite number"
    );
    let error = CoefficientTable::from_bytes(
        &edited_table(|t| {
            t.ghosts[0].coefficients.pop();
        }),
        "x.fft",
    )
    .unwrap_err();
    assert_eq!(
        error.to_string(),
        "table `x.fft`: payload does not decode as a coefficient table: cannot decode 1626 bytes: \
         ghost (4,1).coefficient_count 95 is not a multiple of zones 3 × terms 16"
    );
    let mut short = small_table();
    short.ghosts[0].coefficients.pop();
    assert_eq!(
        short.to_bytes().unwrap_err().to_string(),
        "table `in-memory table`: ghost (4,1).coefficients has 95 entries, expected 96 (zones 3 × wavelengths 2 × terms of all outputs 16)"
    );
}

#[test]
fn load_reports_missing_directory_and_oversized_files() {
    let directory = tempfile::tempdir().unwrap();
    let missing = directory.path().join("missing.fft");
    assert!(matches!(
        CoefficientTable::load(&missing),
        Err(TableError::Read { .. })
    ));
    assert!(matches!(
        CoefficientTable::load(directory.path()),
        Err(TableError::Read { .. })
    ));
    let huge = directory.path().join("huge.fft");
    let file = std::fs::File::create(&huge).unwrap();
    file.set_len(MAX_TABLE_PAYLOAD_BYTES + 100).unwrap();
    let error = CoefficientTable::load(&huge).unwrap_err();
    assert!(matches!(error, TableError::FileTooLarge { .. }), "{error}");
    let small = directory.path().join("small.fft");
    crate::atomic_write::write_atomically(&small, &valid_bytes()[..100]).unwrap();
    assert!(matches!(
        CoefficientTable::load(&small),
        Err(TableError::Frame {
            frame: FrameError::Truncated { bytes: 100, .. },
            ..
        })
    ));
}

/// Loading `bytes` either fails or gives a table that re-encodes to exactly `bytes`.
fn assert_error_or_exact(bytes: &[u8], label: &str) -> bool {
    match CoefficientTable::from_bytes(bytes, "fuzz.fft") {
        Ok(table) => {
            assert_eq!(
                table.to_bytes().unwrap(),
                bytes,
                "{label}: loaded but re-encodes differently"
            );
            true
        }
        Err(_) => false,
    }
}

#[test]
fn every_truncation_and_random_byte_flip_is_an_error_not_a_panic() {
    let bytes = valid_bytes();
    for length in 0..bytes.len() {
        assert!(
            CoefficientTable::from_bytes(&bytes[..length], "fuzz.fft").is_err(),
            "length {length}"
        );
    }
    let mut sequence = Sequence(0x9e37_79b9_7f4a_7c15);
    for flip in 0..4000 {
        let mut mutated = bytes.clone();
        let position = (sequence.next() % bytes.len() as u64) as usize;
        let mask = (sequence.next() % 255 + 1) as u8;
        mutated[position] ^= mask;
        assert!(
            CoefficientTable::from_bytes(&mutated, "fuzz.fft").is_err(),
            "flip {flip}: byte {position} ^ {mask:#04x} went undetected"
        );
    }
}

#[test]
fn correctly_framed_damaged_payloads_never_panic() {
    let payload = codec::encode(&small_table()).unwrap();
    let mut loaded = 0;
    for length in 0..payload.len() {
        if assert_error_or_exact(
            &reframed(&payload[..length]),
            &format!("payload length {length}"),
        ) {
            loaded += 1;
        }
    }
    assert_eq!(loaded, 0, "a truncated payload loaded");
    let mut sequence = Sequence(0x0123_4567_89ab_cdef);
    let mut outcomes = std::collections::BTreeMap::new();
    for flip in 0..4000 {
        let mut mutated = payload.clone();
        let position = (sequence.next() % payload.len() as u64) as usize;
        let mask = (sequence.next() % 255 + 1) as u8;
        mutated[position] ^= mask;
        let framed = reframed(&mutated);
        let outcome = match CoefficientTable::from_bytes(&framed, "fuzz.fft") {
            Ok(_) => {
                assert_error_or_exact(&framed, &format!("flip {flip}"));
                "loaded"
            }
            Err(TableError::Decode { .. }) => "decode",
            Err(TableError::Invalid { .. }) => "invalid",
            Err(other) => panic!("flip {flip}: unexpected {other}"),
        };
        *outcomes.entry(outcome).or_insert(0) += 1;
    }
    for outcome in ["loaded", "decode", "invalid"] {
        assert!(
            outcomes.get(outcome).copied().unwrap_or(0) > 50,
            "{outcomes:?}"
        );
    }
}
