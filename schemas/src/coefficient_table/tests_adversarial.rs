//! Hostile table files and the table + sidecar unit: a stored fit config that no longer
//! matches its hash, headers that claim more payload than the file holds, files that are
//! not regular files, and sidecars that are missing or describe another table.

use super::test_tables::small_table;
use super::*;
use crate::codec::FRAME_HEADER_BYTES;

#[test]
fn a_changed_fit_config_text_is_refused() {
    let mut table = small_table();
    table.header.fit_config_toml.push_str("grid = 4\n");
    let error = table.to_bytes().unwrap_err().to_string();
    assert!(error.contains("header.fit_config_toml"), "{error}");
    assert!(
        error.contains("differs from header.fit_config_hash"),
        "{error}"
    );
    // Re-frame a payload whose config text changed, so the checksum still passes.
    let mut changed = small_table();
    changed.header.fit_config_toml = changed.header.fit_config_toml.replace('5', "6");
    let payload = crate::codec::encode(&changed).unwrap();
    let bytes = crate::codec::frame(TABLE_FRAME, &payload);
    let error = CoefficientTable::from_bytes(&bytes, "t.fft")
        .unwrap_err()
        .to_string();
    assert!(
        error.starts_with("table `t.fft`: header.fit_config_toml"),
        "{error}"
    );
}

#[test]
fn a_header_claiming_more_payload_than_the_file_is_refused_before_reading_it() {
    let directory = tempfile::tempdir().unwrap();
    let path = directory.path().join("claims.fft");
    let mut bytes = small_table().to_bytes().unwrap();
    bytes[12..20].copy_from_slice(&(MAX_TABLE_PAYLOAD_BYTES).to_le_bytes());
    crate::atomic_write::write_atomically(&path, &bytes).unwrap();
    let error = CoefficientTable::load(&path).unwrap_err();
    assert!(
        matches!(
            &error,
            TableError::Frame {
                frame: crate::codec::FrameError::Truncated { claimed, .. },
                ..
            } if *claimed == MAX_TABLE_PAYLOAD_BYTES
        ),
        "{error}"
    );
    let text = error.to_string();
    assert_eq!(text.matches("table `").count(), 1, "{text}");
    assert!(!text.contains('\n'), "{text}");
    // A file shorter than the frame header is still a plain truncation error.
    crate::atomic_write::write_atomically(&path, &bytes[..FRAME_HEADER_BYTES - 3]).unwrap();
    assert!(CoefficientTable::load(&path).is_err());
}

#[test]
fn a_directory_is_not_read_as_a_table() {
    let directory = tempfile::tempdir().unwrap();
    let error = CoefficientTable::load(directory.path())
        .unwrap_err()
        .to_string();
    assert!(error.contains("not a regular file"), "{error}");
}

#[cfg(unix)]
#[test]
fn a_named_pipe_is_refused_without_blocking() {
    let directory = tempfile::tempdir().unwrap();
    let fifo = directory.path().join("pipe.fft");
    let made = std::process::Command::new("mkfifo").arg(&fifo).status();
    if !made.is_ok_and(|status| status.success()) {
        eprintln!("mkfifo is not available; skipping");
        return;
    }
    let (sender, receiver) = std::sync::mpsc::channel();
    let path = fifo.clone();
    std::thread::spawn(move || {
        let _ = sender.send(
            CoefficientTable::load(&path)
                .map(|_| ())
                .map_err(|e| e.to_string()),
        );
    });
    let outcome = receiver
        .recv_timeout(std::time::Duration::from_secs(10))
        .expect("loading a named pipe must not block");
    let error = outcome.unwrap_err();
    assert!(error.contains("not a regular file"), "{error}");
}

fn other_table() -> CoefficientTable {
    let mut table = small_table();
    table.header.lens_name = "another-lens".into();
    table
}

#[test]
fn saving_over_an_old_table_never_keeps_the_old_sidecar() {
    let directory = tempfile::tempdir().unwrap();
    let path = directory.path().join("t.fft");
    other_table().save_with_sidecar(&path).unwrap();
    let table = small_table();
    let sidecar = table.save_with_sidecar(&path).unwrap();
    assert_eq!(
        std::fs::read_to_string(&sidecar).unwrap(),
        table.sidecar_text("x").unwrap()
    );
    assert_eq!(CoefficientTable::load(&path).unwrap(), table);
    assert_eq!(
        table.refresh_sidecar(&path).unwrap(),
        SidecarState::UpToDate
    );
}

#[test]
fn a_failed_table_write_keeps_the_old_table_with_its_own_sidecar() {
    let directory = tempfile::tempdir().unwrap();
    let path = directory.path().join("t.fft");
    let old = other_table();
    old.save_with_sidecar(&path).unwrap();
    let mut invalid = small_table();
    invalid.header.generator.clear();
    assert!(invalid.save_with_sidecar(&path).is_err());
    assert_eq!(CoefficientTable::load(&path).unwrap(), old);
    assert_eq!(
        std::fs::read_to_string(sidecar_path(&path)).unwrap(),
        old.sidecar_text("x").unwrap()
    );
}

#[test]
fn a_missing_or_stale_sidecar_is_rewritten_from_the_table() {
    let directory = tempfile::tempdir().unwrap();
    let path = directory.path().join("t.fft");
    let table = small_table();
    // As if killed between the two writes: the table without its sidecar.
    table.save(&path).unwrap();
    assert_eq!(
        table.refresh_sidecar(&path).unwrap(),
        SidecarState::WasMissing
    );
    let expected = table.sidecar_text("x").unwrap();
    assert_eq!(
        std::fs::read_to_string(sidecar_path(&path)).unwrap(),
        expected
    );
    // Another table's sidecar beside it, or a damaged one.
    other_table().write_sidecar(&path).unwrap();
    assert_eq!(
        table.refresh_sidecar(&path).unwrap(),
        SidecarState::WasStale
    );
    crate::atomic_write::write_atomically(sidecar_path(&path), &expected.as_bytes()[..10]).unwrap();
    assert_eq!(
        table.refresh_sidecar(&path).unwrap(),
        SidecarState::WasStale
    );
    assert_eq!(
        std::fs::read_to_string(sidecar_path(&path)).unwrap(),
        expected
    );
    assert_eq!(
        table.refresh_sidecar(&path).unwrap(),
        SidecarState::UpToDate
    );
}

#[test]
fn the_sidecar_names_the_table_file_it_describes() {
    let table = small_table();
    let summary = table.to_summary_json().unwrap();
    let bytes = table.to_bytes().unwrap();
    assert_eq!(
        summary["table_file_sha256"],
        crate::codec::hash_to_hex(&crate::codec::content_hash(&bytes))
    );
}

#[test]
fn a_file_of_another_version_reports_its_version_before_its_length() {
    let directory = tempfile::tempdir().unwrap();
    let path = directory.path().join("old.fft");
    let mut bytes = small_table().to_bytes().unwrap();
    bytes[8..12].copy_from_slice(&1u32.to_le_bytes());
    bytes[12..20].copy_from_slice(&(1u64 << 40).to_le_bytes());
    crate::atomic_write::write_atomically(&path, &bytes).unwrap();
    let error = CoefficientTable::load(&path).unwrap_err();
    assert!(
        matches!(
            &error,
            TableError::Frame {
                frame: crate::codec::FrameError::UnsupportedVersion { found: 1, .. },
                ..
            }
        ),
        "{error}"
    );
}

/// [`small_table`] with every output quantized, so its coefficient streams are Rice-coded
/// (the lossless `small_table` stores raw f32 bits).
fn quantized_table() -> CoefficientTable {
    let mut table = small_table();
    for ghost in &mut table.ghosts {
        ghost
            .requantize(&[1e-4, 2e-4, 5e-5, 5e-5, 1e-6, 1e-3, 1e-5, 2e-5, 1e-3])
            .unwrap();
    }
    table
}

/// The payload of `table` and the range of ghost 0's coefficient stream in it (the bytes
/// after the stream's u64 length).
fn payload_and_first_stream(table: &CoefficientTable) -> (Vec<u8>, std::ops::Range<usize>) {
    use super::coefficient_stream::{encode_coefficient_stream, CoefficientLayout};
    let ghost = &table.ghosts[0];
    let layout = CoefficientLayout {
        zones: ghost.zone_count(),
        wavelengths: ghost.wavelength_count(),
        total_terms: ghost.total_terms(),
    };
    let steps: Vec<f32> = ghost
        .output_terms
        .iter()
        .zip(&ghost.coefficient_steps)
        .flat_map(|(terms, &step)| std::iter::repeat_n(step, terms.len()))
        .collect();
    let mut needle = (encode_coefficient_stream(&ghost.coefficients, layout, &steps).len() as u64)
        .to_le_bytes()
        .to_vec();
    needle.extend(encode_coefficient_stream(
        &ghost.coefficients,
        layout,
        &steps,
    ));
    let payload = crate::codec::encode(table).unwrap();
    let start = payload
        .windows(needle.len())
        .position(|window| window == needle)
        .expect("the stream is in the payload")
        + 8;
    (payload, start..start + needle.len() - 8)
}

/// The payload with ghost 0's stream replaced by `stream` (its length prefix too).
fn with_first_stream(table: &CoefficientTable, edit: impl FnOnce(&mut Vec<u8>)) -> Vec<u8> {
    let (payload, range) = payload_and_first_stream(table);
    let mut stream = payload[range.clone()].to_vec();
    edit(&mut stream);
    let mut edited = payload[..range.start - 8].to_vec();
    edited.extend((stream.len() as u64).to_le_bytes());
    edited.extend(&stream);
    edited.extend(&payload[range.end..]);
    crate::codec::frame(TABLE_FRAME, &edited)
}

#[test]
fn a_damaged_coefficient_stream_is_refused_with_its_ghost_and_reason() {
    let table = quantized_table();
    let unchanged = with_first_stream(&table, |_| {});
    assert_eq!(
        CoefficientTable::from_bytes(&unchanged, "s.fft").unwrap(),
        table
    );
    let cases: [(&str, fn(&mut Vec<u8>), &str); 4] = [
        (
            "parameter field 27",
            |stream| stream[0] = (stream[0] & !0x1f) | 27,
            "ghost (4,1).coefficient_stream: Rice parameter 27 is above the largest, 24",
        ),
        (
            "last byte cut",
            |stream| {
                stream.pop();
            },
            "ghost (4,1).coefficient_stream: coefficient stream ends early",
        ),
        (
            "a byte after the stream",
            |stream| stream.push(0),
            "ghost (4,1).coefficient_stream: 1 bytes left over after the coefficients",
        ),
        (
            "empty stream",
            |stream| stream.clear(),
            "ghost (4,1).coefficient_stream: 96 coefficients cannot fit in a stream of 0 bytes",
        ),
    ];
    for (label, edit, expected) in cases {
        let error = CoefficientTable::from_bytes(&with_first_stream(&table, edit), "s.fft")
            .unwrap_err()
            .to_string();
        assert!(
            error.starts_with("table `s.fft`: payload does not decode") && error.contains(expected),
            "{label}: {error}"
        );
        assert!(!error.contains('\n'), "{label}: {error}");
    }
}

#[test]
fn flipped_stream_bytes_are_refused_or_load_a_table_that_re_encodes_the_same() {
    let table = quantized_table();
    let (payload, range) = payload_and_first_stream(&table);
    let mut state = 0x2545_f491_4f6c_dd1du64;
    let mut next = || {
        state ^= state >> 12;
        state ^= state << 25;
        state ^= state >> 27;
        state.wrapping_mul(0x2545_f491_4f6c_dd1d)
    };
    let mut decode_errors = 0;
    let trials = 3000;
    for trial in 0..trials {
        let mut mutated = payload.clone();
        let position = range.start + (next() % range.len() as u64) as usize;
        mutated[position] ^= (next() % 255 + 1) as u8;
        let framed = crate::codec::frame(TABLE_FRAME, &mutated);
        match CoefficientTable::from_bytes(&framed, "fuzz.fft") {
            Ok(loaded) => assert_eq!(loaded.to_bytes().unwrap(), framed, "trial {trial}"),
            Err(TableError::Decode { message, .. }) => {
                assert!(
                    message.contains("coefficient_stream"),
                    "trial {trial}: {message}"
                );
                decode_errors += 1;
            }
            Err(TableError::Invalid { .. }) => {}
            Err(other) => panic!("trial {trial}: unexpected {other}"),
        }
    }
    assert!(
        decode_errors * 3 > trials,
        "{decode_errors} of {trials} refused while decoding"
    );
}
