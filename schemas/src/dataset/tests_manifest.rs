//! The dataset directory manifest: writing ghosts, loading them back, and its validation.

use super::test_datasets::{manifest_for_small_datasets, same_dataset, small_dataset};
use super::*;
use crate::atomic_write::write_atomically;
use crate::coefficient_table::ValidationProblem;

#[test]
fn ghosts_written_in_any_order_are_listed_sorted_and_load_back() {
    let directory = tempfile::tempdir().unwrap();
    let mut manifest = manifest_for_small_datasets();
    for interfaces in [[7, 2], [3, 1], [7, 0]] {
        manifest
            .write_ghost(directory.path(), &small_dataset(interfaces))
            .unwrap();
    }
    let listed: Vec<[u16; 2]> = manifest
        .ghosts
        .iter()
        .map(|ghost| ghost.interfaces)
        .collect();
    assert_eq!(listed, [[3, 1], [7, 0], [7, 2]]);
    let path = manifest.save(directory.path()).unwrap();
    assert_eq!(path, directory.path().join("manifest.json"));
    let loaded = DatasetManifest::load(directory.path()).unwrap();
    assert_eq!(loaded, manifest);
    for entry in &loaded.ghosts {
        let bytes = std::fs::read(directory.path().join(&entry.file)).unwrap();
        assert_eq!(entry.bytes, bytes.len() as u64);
        assert_eq!(entry.crc32, crc32fast::hash(&bytes[..bytes.len() - 4]));
        let dataset = loaded
            .load_ghost(directory.path(), entry.interfaces)
            .unwrap();
        assert!(same_dataset(&dataset, &small_dataset(entry.interfaces)));
    }
}

#[test]
fn rewriting_a_ghost_replaces_its_entry() {
    let directory = tempfile::tempdir().unwrap();
    let mut manifest = manifest_for_small_datasets();
    manifest
        .write_ghost(directory.path(), &small_dataset([3, 1]))
        .unwrap();
    let mut changed = small_dataset([3, 1]);
    changed.blocks[0].samples[0].outputs[0] = 42.0;
    let entry = manifest.write_ghost(directory.path(), &changed).unwrap();
    assert_eq!(manifest.ghosts, [entry]);
    let loaded = manifest.load_ghost(directory.path(), [3, 1]).unwrap();
    assert_eq!(loaded.blocks[0].samples[0].outputs[0], 42.0);
}

#[test]
fn manifest_json_spells_hashes_in_hex_and_is_deterministic() {
    let directory = tempfile::tempdir().unwrap();
    let mut manifest = manifest_for_small_datasets();
    manifest
        .write_ghost(directory.path(), &small_dataset([3, 1]))
        .unwrap();
    manifest.save(directory.path()).unwrap();
    let text = std::fs::read_to_string(directory.path().join(MANIFEST_FILE_NAME)).unwrap();
    let json: serde_json::Value = serde_json::from_str(&text).unwrap();
    assert_eq!(
        json["lens_hash"],
        crate::codec::hash_to_hex(&manifest.lens_hash)
    );
    assert_eq!(
        json["config_hash"],
        crate::codec::hash_to_hex(&crate::codec::content_hash(b"grid = 3\nzones = 2\n"))
    );
    assert_eq!(json["ghosts"][0]["file"], "ghost_003_001.ffd");
    assert_eq!(json["wavelengths_nm"], serde_json::json!([486.13, 656.27]));
    manifest.save(directory.path()).unwrap();
    assert_eq!(
        std::fs::read_to_string(directory.path().join(MANIFEST_FILE_NAME)).unwrap(),
        text
    );
}

#[test]
fn ghost_files_that_disagree_with_the_manifest_are_refused() {
    let directory = tempfile::tempdir().unwrap();
    let mut manifest = manifest_for_small_datasets();
    let mut other_lens = small_dataset([3, 1]);
    other_lens.lens_hash[0] ^= 1;
    let error = manifest
        .write_ghost(directory.path(), &other_lens)
        .unwrap_err();
    assert!(
        matches!(&error, DatasetError::ManifestMismatch { problem, .. } if problem.starts_with("lens hash")),
        "{error}"
    );
    let mut other_zones = small_dataset([3, 1]);
    other_zones.zone_angles_deg[1] = 13.0;
    assert!(matches!(
        manifest.write_ghost(directory.path(), &other_zones),
        Err(DatasetError::ManifestMismatch { .. })
    ));
    assert!(manifest.ghosts.is_empty());
    assert_eq!(std::fs::read_dir(directory.path()).unwrap().count(), 0);

    manifest
        .write_ghost(directory.path(), &small_dataset([3, 1]))
        .unwrap();
    manifest
        .write_ghost(directory.path(), &small_dataset([5, 2]))
        .unwrap();
    assert!(matches!(
        manifest.load_ghost(directory.path(), [9, 9]),
        Err(DatasetError::ManifestMismatch { .. })
    ));
    let first = directory.path().join("ghost_003_001.ffd");
    let mut changed = small_dataset([3, 1]);
    changed.blocks[1].samples[2].outputs[3] = 7.0;
    changed.save(&first).unwrap();
    let error = manifest.load_ghost(directory.path(), [3, 1]).unwrap_err();
    assert!(
        matches!(&error, DatasetError::ManifestMismatch { problem, .. } if problem.starts_with("CRC-32")),
        "{error}"
    );
    let other = std::fs::read(directory.path().join("ghost_005_002.ffd")).unwrap();
    write_atomically(&first, &other).unwrap();
    let error = manifest.load_ghost(directory.path(), [3, 1]).unwrap_err();
    assert!(
        matches!(&error, DatasetError::ManifestMismatch { problem, .. } if problem.starts_with("CRC-32")),
        "{error}"
    );
    write_atomically(&first, b"short").unwrap();
    let error = manifest.load_ghost(directory.path(), [3, 1]).unwrap_err();
    assert!(
        matches!(&error, DatasetError::ManifestMismatch { problem, .. } if problem.contains("5 bytes")),
        "{error}"
    );
}

#[test]
fn listed_file_holding_another_ghost_is_refused() {
    let directory = tempfile::tempdir().unwrap();
    let mut manifest = manifest_for_small_datasets();
    let written = manifest
        .write_ghost(directory.path(), &small_dataset([5, 2]))
        .unwrap();
    manifest.ghosts[0].interfaces = [6, 2];
    let error = manifest.load_ghost(directory.path(), [6, 2]).unwrap_err();
    assert!(
        matches!(&error, DatasetError::ManifestMismatch { problem, .. } if problem.starts_with("holds ghost [5, 2]")),
        "{error}"
    );
    assert_eq!(written.file, "ghost_005_002.ffd");
}

type Edit = fn(&mut DatasetManifest);

#[test]
fn invalid_manifests_name_the_field() {
    let cases: Vec<(&str, Edit, &str)> = vec![
        (
            "format",
            |m| m.format = "something else".into(),
            "manifest.format",
        ),
        (
            "version",
            |m| m.format_version = 2,
            "manifest.format_version",
        ),
        ("lens name", |m| m.lens_name.clear(), "manifest.lens_name"),
        ("generator", |m| m.generator.clear(), "manifest.generator"),
        (
            "config hash",
            |m| m.config_toml.push('x'),
            "manifest.config_hash",
        ),
        (
            "wavelength",
            |m| m.wavelengths_nm[0] = -1.0,
            "manifest.wavelengths_nm[0]",
        ),
        (
            "zones",
            |m| m.zone_angles_deg.reverse(),
            "manifest.zone_angles_deg[1]",
        ),
        (
            "interfaces",
            |m| m.ghosts[0].interfaces = [1, 3],
            "manifest.ghosts[0]",
        ),
        ("unsorted", |m| m.ghosts.swap(0, 1), "manifest.ghosts[1]"),
        (
            "repeated ghost",
            |m| m.ghosts[1].interfaces = m.ghosts[0].interfaces,
            "manifest.ghosts[1]",
        ),
        (
            "path in file name",
            |m| m.ghosts[0].file = "../escape.ffd".into(),
            "manifest.ghosts[0]",
        ),
        (
            "parent directory",
            |m| m.ghosts[1].file = "..".into(),
            "manifest.ghosts[1]",
        ),
        (
            "manifest as ghost",
            |m| m.ghosts[0].file = "manifest.json".into(),
            "manifest.ghosts[0]",
        ),
        (
            "empty file name",
            |m| m.ghosts[0].file.clear(),
            "manifest.ghosts[0]",
        ),
        (
            "repeated file",
            |m| m.ghosts[1].file = m.ghosts[0].file.clone(),
            "manifest.ghosts[1]",
        ),
    ];
    for (label, edit, field_expected) in cases {
        let mut manifest = manifest_for_small_datasets();
        for interfaces in [[3, 1], [5, 2]] {
            manifest.ghosts.push(ManifestGhost {
                interfaces,
                file: ghost_file_name(interfaces),
                bytes: 100,
                crc32: 1,
            });
        }
        edit(&mut manifest);
        let json = serde_json::to_vec(&manifest).unwrap();
        let error = DatasetManifest::from_json(&json, "dir/manifest.json").unwrap_err();
        assert!(
            error
                .to_string()
                .starts_with("dataset `dir/manifest.json`: "),
            "{label}: {error}"
        );
        match &error {
            DatasetError::Invalid { problem, .. } => {
                let field = match problem {
                    ValidationProblem::LengthMismatch { field, .. }
                    | ValidationProblem::NonFinite { field, .. }
                    | ValidationProblem::OutOfRange { field, .. }
                    | ValidationProblem::Invalid { field, .. } => field,
                };
                assert_eq!(field, field_expected, "{label}: {error}");
            }
            other => panic!("{label}: expected Invalid, got {other}"),
        }
    }
}

#[test]
fn malformed_manifest_json_is_a_syntax_error() {
    let valid = serde_json::to_value(manifest_for_small_datasets()).unwrap();
    let mut unknown_field = valid.clone();
    unknown_field["extra"] = serde_json::json!(1);
    let mut bad_hash = valid.clone();
    bad_hash["lens_hash"] = serde_json::json!("abc");
    let mut missing = valid.clone();
    missing.as_object_mut().unwrap().remove("ghosts");
    let cases: Vec<(&str, Vec<u8>)> = vec![
        ("not JSON", b"{ not json".to_vec()),
        ("empty", Vec::new()),
        ("unknown field", serde_json::to_vec(&unknown_field).unwrap()),
        ("short hash", serde_json::to_vec(&bad_hash).unwrap()),
        ("missing field", serde_json::to_vec(&missing).unwrap()),
    ];
    for (label, bytes) in cases {
        let error = DatasetManifest::from_json(&bytes, "m.json").unwrap_err();
        assert!(
            matches!(error, DatasetError::ManifestSyntax { .. }),
            "{label}: {error}"
        );
    }
    assert!(DatasetManifest::from_json(&serde_json::to_vec(&valid).unwrap(), "m.json").is_ok());
}

#[test]
fn missing_manifest_is_a_read_error() {
    let directory = tempfile::tempdir().unwrap();
    assert!(matches!(
        DatasetManifest::load(directory.path()),
        Err(DatasetError::Read { .. })
    ));
}
