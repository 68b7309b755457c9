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
