//! Round trips, determinism, accessors and the sidecar summary.

use super::test_tables::{ghost, ghost_parts, header, reference_table, small_table};
use super::*;
use crate::codec::FRAME_OVERHEAD_BYTES;

#[test]
fn bytes_round_trip_to_an_equal_table() {
    let table = small_table();
    let bytes = table.to_bytes().unwrap();
    assert_eq!(
        CoefficientTable::from_bytes(&bytes, "memory").unwrap(),
        table
    );
}

/// Zone centres added between the even ones (gaps of the spacing halved once and twice)
/// round-trip; a gap that is no halving of the spacing is refused, naming the zone.
#[test]
fn refined_zone_gaps_round_trip_and_other_gaps_are_refused() {
    let mut refined = header(5, &[550.0]);
    refined.zone_angles_deg = vec![0.0, 15.0, 22.5, 26.25, 30.0];
    refined.zone_range_deg = [0.0, 30.0];
    let ghosts = vec![ghost(&refined, [4, 1], [2, 2, 3, 3, 1, 2, 1, 1, 1])];
    let table = CoefficientTable {
        header: refined,
        ghosts,
    };
    let bytes = table.to_bytes().unwrap();
    assert_eq!(
        CoefficientTable::from_bytes(&bytes, "memory").unwrap(),
        table
    );
    assert_eq!(table.header.added_zone_angles_deg(), vec![22.5, 26.25]);
    assert!(small_table().header.added_zone_angles_deg().is_empty());
    let mut uneven = table.clone();
    uneven.header.zone_angles_deg[3] = 25.0;
    let problem = uneven.validate("memory").unwrap_err().to_string();
    assert!(problem.contains("header.zone_angles_deg[3]"), "{problem}");
    assert!(problem.contains("halved 0 to 4 times"), "{problem}");
}

#[test]
fn file_round_trip_to_an_equal_table() {
    let directory = tempfile::tempdir().unwrap();
    let path = directory.path().join("small.fft");
    let table = small_table();
    table.save(&path).unwrap();
    assert_eq!(CoefficientTable::load(&path).unwrap(), table);
    assert_eq!(std::fs::read(&path).unwrap(), table.to_bytes().unwrap());
}

#[test]
fn same_table_gives_the_same_bytes() {
    let first = small_table().to_bytes().unwrap();
    let second = small_table().to_bytes().unwrap();
    assert_eq!(first, second);
    let reloaded = CoefficientTable::from_bytes(&first, "memory").unwrap();
    assert_eq!(reloaded.to_bytes().unwrap(), first);
}

#[test]
fn byte_size_is_the_length_of_the_bytes() {
    for table in [small_table(), reference_table([5, 5, 5, 5, 5, 5, 5, 5, 5])] {
        assert_eq!(table.byte_size().unwrap(), table.to_bytes().unwrap().len());
    }
}

#[test]
fn file_starts_with_magic_version_and_payload_length() {
    let bytes = small_table().to_bytes().unwrap();
    assert_eq!(&bytes[..8], b"FLRFTBL\0");
    assert_eq!(bytes[8..12], 5u32.to_le_bytes());
    let payload = u64::from_le_bytes(bytes[12..20].try_into().unwrap());
    assert_eq!(payload as usize, bytes.len() - FRAME_OVERHEAD_BYTES);
    let crc = u32::from_le_bytes(bytes[bytes.len() - 4..].try_into().unwrap());
    assert_eq!(crc, crc32fast::hash(&bytes[..bytes.len() - 4]));
}

#[test]
fn coefficients_of_returns_the_nested_values() {
    let header = header(4, &[450.0, 550.0, 650.0]);
    let terms = [3, 1, 4, 2, 1, 5, 2, 1, 1];
    let parts = ghost_parts(&header, [6, 2], terms);
    let nested = parts.coefficients.clone();
    let ghost = GhostTable::from_parts(parts, &header).unwrap();
    assert_eq!(ghost.wavelength_count(), 3);
    for (zone, per_wavelength) in nested.iter().enumerate() {
        for (wavelength, per_output) in per_wavelength.iter().enumerate() {
            for (output, expected) in per_output.iter().enumerate() {
                assert_eq!(
                    ghost.coefficients_of(zone, wavelength, output),
                    Some(&expected[..])
                );
                assert_eq!(expected.len(), terms[output]);
            }
        }
    }
    assert_eq!(ghost.coefficients_of(4, 0, 0), None);
    assert_eq!(ghost.coefficients_of(0, 3, 0), None);
    assert_eq!(ghost.coefficients_of(0, 0, OUTPUT_COUNT), None);
}

#[test]
fn rmse_and_monomials_accessors_follow_the_layout() {
    let header = header(3, &[550.0]);
    let parts = ghost_parts(&header, [6, 2], [1, 2, 3, 1, 1, 1, 1, 1, 1]);
    let expected_rmse = parts.rmse.clone();
    let ghost = GhostTable::from_parts(parts, &header).unwrap();
    for (zone, per_output) in expected_rmse.iter().enumerate() {
        for (output, value) in per_output.iter().enumerate() {
            // Rounded to bfloat16, the precision the table stores it with.
            let stored = zone_statistics_precision::statistic_of_bits(
                zone_statistics_precision::statistic_bits(*value),
            );
            assert_eq!(ghost.rmse_of(zone, output), Some(stored));
            assert!(
                (stored - value).abs() <= value * 2f32.powi(-8),
                "{value} {stored}"
            );
        }
    }
    assert_eq!(ghost.rmse_of(3, 0), None);
    assert_eq!(ghost.rmse_of(0, OUTPUT_COUNT), None);
    assert_eq!(
        ghost.monomials_of(2),
        Some(vec![[0, 0, 0, 0], [0, 0, 0, 1], [0, 0, 1, 0]])
    );
    assert_eq!(ghost.monomials_of(OUTPUT_COUNT), None);
}

#[test]
fn from_parts_rejects_a_ragged_nested_array() {
    let header = header(3, &[486.13, 656.27]);
    let mut parts = ghost_parts(&header, [4, 1], [2, 2, 3, 3, 1, 2, 1, 1, 1]);
    parts.coefficients[2][1][3].pop();
    let problem = GhostTable::from_parts(parts, &header).unwrap_err();
    assert!(
        matches!(&problem, ValidationProblem::LengthMismatch { field, expected: 3, found: 2, .. }
            if field == "ghost (4,1).coefficients[2][1][3]"),
        "{problem}"
    );
    let mut parts = ghost_parts(&header, [4, 1], [2, 2, 3, 3, 1, 2, 1, 1, 1]);
    parts.coefficients[1].pop();
    assert!(matches!(
        GhostTable::from_parts(parts, &header),
        Err(ValidationProblem::LengthMismatch {
            expected: 2,
            found: 1,
            ..
        })
    ));
}

#[test]
fn ghost_lookup_by_interfaces() {
    let table = small_table();
    assert_eq!(
        table.ghost(7, 5).map(|ghost| ghost.interfaces),
        Some([7, 5])
    );
    assert!(table.ghost(5, 7).is_none());
}

#[test]
fn saving_an_invalid_table_keeps_the_old_file() {
    let directory = tempfile::tempdir().unwrap();
    let path = directory.path().join("kept.fft");
    let table = small_table();
    table.save(&path).unwrap();
    let before = std::fs::read(&path).unwrap();
    let mut broken = table.clone();
    broken.ghosts[0].coefficients[0] = f32::NAN;
    let error = broken.save(&path).unwrap_err();
    assert!(matches!(
        error,
        TableError::Invalid {
            problem: ValidationProblem::NonFinite { .. },
            ..
        }
    ));
    assert!(
        error
            .to_string()
            .starts_with(&format!("table `{}`: ", path.display())),
        "{error}"
    );
    assert_eq!(std::fs::read(&path).unwrap(), before);
    assert_eq!(std::fs::read_dir(directory.path()).unwrap().count(), 1);
}

#[test]
fn sidecar_summary_describes_the_table() {
    let directory = tempfile::tempdir().unwrap();
    let path = directory.path().join("small.fft");
    let table = small_table();
    table.save(&path).unwrap();
    let sidecar = table.write_sidecar(&path).unwrap();
    assert_eq!(sidecar, directory.path().join("small.fft.json"));
    let summary: serde_json::Value =
        serde_json::from_slice(&std::fs::read(&sidecar).unwrap()).unwrap();
    assert_eq!(summary, table.to_summary_json().unwrap());
    assert_eq!(summary["lens"]["name"], "heliar-tronnier-1900");
    assert_eq!(
        summary["lens"]["hash_sha256"],
        crate::codec::hash_to_hex(&table.header.lens_hash)
    );
    assert_eq!(summary["bytes"], std::fs::metadata(&path).unwrap().len());
    assert_eq!(summary["zones"]["count"], 3);
    assert_eq!(summary["zones"]["spacing_deg"], 30.0);
    assert_eq!(
        summary["wavelengths_nm"],
        serde_json::json!([486.13, 656.27])
    );
    assert_eq!(summary["ghost_count"], 2);
    let first = &summary["ghosts"][0];
    assert_eq!(first["interfaces"], serde_json::json!([4, 1]));
    assert_eq!(first["bytes"], table.ghosts[0].byte_size().unwrap());
    assert_eq!(first["terms_per_output"]["x_s"], 3);
    assert_eq!(first["terms_per_output"]["tau"], 1);
    assert_eq!(first["monomials"], 3);
    let largest_tau_rmse = (0..3)
        .map(|zone| table.ghosts[0].rmse_of(zone, 4).unwrap())
        .fold(0.0, f32::max);
    assert_eq!(
        first["rmse"]["tau"]["max"].as_f64().unwrap() as f32,
        largest_tau_rmse
    );
    assert_eq!(first["zone_flags"]["ok"], 1);
    assert_eq!(first["zone_flags"]["few_valid_samples"], 1);
    assert_eq!(first["zone_flags"]["ill_conditioned"], 1);
    assert_eq!(
        summary["rmse_max_over_ghosts"]["rho_sq_1"]["max"]
            .as_f64()
            .unwrap() as f32,
        zone_statistics_precision::statistic_of_bits(zone_statistics_precision::statistic_bits(
            8e-4
        ))
    );
}

#[test]
fn sidecar_name_appends_json_to_the_whole_file_name() {
    assert_eq!(
        sidecar_path(std::path::Path::new("out/heliar.fft")),
        std::path::Path::new("out/heliar.fft.json")
    );
}

#[test]
fn summary_is_deterministic_text() {
    let first = serde_json::to_string(&small_table().to_summary_json().unwrap()).unwrap();
    let second = serde_json::to_string(&small_table().to_summary_json().unwrap()).unwrap();
    assert_eq!(first, second);
}

#[test]
fn table_without_ghosts_is_valid() {
    let table = CoefficientTable {
        header: header(1, &[550.0]),
        ghosts: vec![],
    };
    let bytes = table.to_bytes().unwrap();
    assert_eq!(
        CoefficientTable::from_bytes(&bytes, "empty").unwrap(),
        table
    );
}

#[test]
fn single_zone_table_has_zero_spacing() {
    let header = header(1, &[550.0]);
    assert_eq!(header.zone_spacing_deg, 0.0);
    let ghost = ghost(&header, [2, 0], [1, 1, 1, 1, 1, 1, 1, 1, 1]);
    let table = CoefficientTable {
        header,
        ghosts: vec![ghost],
    };
    assert!(table.to_bytes().is_ok());
}

#[test]
fn quantized_tables_round_trip_bit_for_bit_and_stay_within_half_a_step() {
    let exact = small_table();
    let mut quantized = exact.clone();
    let steps = [1e-4, 2e-4, 5e-5, 5e-5, 1e-6, 0.0, 1e-5, 2e-5, 0.0];
    for ghost in &mut quantized.ghosts {
        ghost.requantize(&steps).unwrap();
        assert_eq!(ghost.coefficient_steps, steps.to_vec());
    }
    let bytes = quantized.to_bytes().unwrap();
    let loaded = CoefficientTable::from_bytes(&bytes, "q.fft").unwrap();
    assert_eq!(loaded, quantized);
    for (before, after) in exact.ghosts.iter().zip(&quantized.ghosts) {
        for (index, output, c0, c1) in coefficients_by_output(before, after) {
            let step = steps[output];
            assert!(
                ((c0 - c1).abs() as f64)
                    <= step as f64 * 0.5 * (1.0 + 1e-6) + (c0.abs() as f64) * 1e-7,
                "coefficient {index}: {c0} -> {c1} with step {step}"
            );
            if step == 0.0 {
                assert_eq!(c0.to_bits(), c1.to_bits());
            }
        }
    }
    assert!(bytes.len() < exact.to_bytes().unwrap().len());
}

#[test]
fn a_coefficient_off_its_grid_is_refused_naming_it() {
    let mut table = small_table();
    table.ghosts[0].requantize(&[1e-3; OUTPUT_COUNT]).unwrap();
    table.ghosts[0].coefficients[0] += 1e-4;
    let message = table.to_bytes().unwrap_err().to_string();
    assert!(
        message.contains("ghost (4,1).coefficients[0]") && message.contains("quantization step"),
        "{message}"
    );
}

/// The SHA-256 of the file bytes of [`small_table`], lossless and quantized, as the table
/// format 5 encoder wrote them (recorded again when format 4 Rice-coded the coefficient
/// stream and stored the per-zone statistics in 16 bits, and when format 5 changed the
/// version field only: with it set back to 4 the old hashes came out): the encoder may be
/// reorganized, the bytes must not change.
#[test]
fn the_encoded_bytes_of_a_known_table_never_change() {
    let lossless = small_table();
    let mut quantized = lossless.clone();
    for ghost in &mut quantized.ghosts {
        ghost
            .requantize(&[1e-4, 2e-4, 5e-5, 5e-5, 1e-6, 0.0, 1e-5, 2e-5, 0.0])
            .unwrap();
    }
    let hash = |table: &CoefficientTable| {
        crate::codec::hash_to_hex(&crate::codec::content_hash(&table.to_bytes().unwrap()))
    };
    assert_eq!(
        hash(&lossless),
        "4eb4472f38bd2ae529a5d871dd2332dc3146d5a5a7736c75bd23129e479ab184"
    );
    assert_eq!(
        hash(&quantized),
        "1165d61ff45bd089eab9a74bf80f22bd0a725da0bc23da680df9bd4c2aa5a6a3"
    );
}

/// One zone whose coefficients are 10⁵ times its neighbours' (a dim edge of a ghost) no
/// longer coarsens the step of every zone: the step stays the one asked for, every other
/// zone moves by at most half of it, the large zone keeps its f32 values, and the file
/// round-trips bit for bit. Format 4 enlarged the step to 2⁻²² of the largest coefficient.
#[test]
fn one_zone_of_large_coefficients_keeps_the_step_of_the_others() {
    let mut table = small_table();
    let ghost = &mut table.ghosts[0];
    let total_terms = ghost.total_terms();
    let wavelengths = ghost.coefficients.len() / (total_terms * ghost.domains.len());
    let large_zone_values = total_terms * wavelengths;
    for coefficient in &mut ghost.coefficients[..large_zone_values] {
        *coefficient = *coefficient * 1.0e5 + 3.0e4;
    }
    let exact = ghost.clone();
    let steps = [1e-4, 2e-4, 5e-5, 5e-5, 1e-6, 1e-5, 1e-5, 2e-5, 1e-5];
    ghost.requantize(&steps).unwrap();
    assert_eq!(ghost.coefficient_steps, steps.to_vec());
    for (index, output, c0, c1) in coefficients_by_output(&exact, ghost) {
        let ulp = (f32::from_bits(c0.abs().to_bits() + 1) - c0.abs()) as f64;
        assert!(
            ((c0 - c1).abs() as f64) <= steps[output] as f64 * 0.5 + ulp,
            "coefficient {index}: {c0} -> {c1} with step {}",
            steps[output]
        );
        if index < large_zone_values && c0.abs() as f64 > steps[output] as f64 * 2f64.powi(24) {
            assert_eq!(
                c0.to_bits(),
                c1.to_bits(),
                "coefficient {index} of the large zone"
            );
        }
    }
    let bytes = table.to_bytes().unwrap();
    assert_eq!(
        CoefficientTable::from_bytes(&bytes, "q.fft").unwrap(),
        table
    );
}

/// Every coefficient of `before` with its flat index, its output and the same coefficient
/// of `after` (a ghost of the same layout).
fn coefficients_by_output(
    before: &GhostTable,
    after: &GhostTable,
) -> Vec<(usize, usize, f32, f32)> {
    let ranges = before.output_term_ranges();
    let total_terms = before.total_terms();
    before
        .coefficients
        .iter()
        .zip(&after.coefficients)
        .enumerate()
        .map(|(index, (&c0, &c1))| {
            let position = index % total_terms;
            let output = ranges.iter().position(|r| r.contains(&position)).unwrap();
            (index, output, c0, c1)
        })
        .collect()
}
