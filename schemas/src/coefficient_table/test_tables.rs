//! Small, deterministic tables for the tests of this module.

use super::*;
use crate::codec::content_hash;

/// A valid header with `zones` zones evenly spread over 0–60° and the given wavelengths.
pub(crate) fn header(zones: usize, wavelengths_nm: &[f32]) -> TableHeader {
    let (zone_angles_deg, zone_spacing_deg) = uniform_zone_angles_deg(0.0, 60.0, zones);
    let fit_config_toml = "max_terms = 5\nmax_exponent = 5\n".to_string();
    TableHeader {
        lens_name: "heliar-tronnier-1900".into(),
        lens_position: Some("infinity".into()),
        lens_hash: content_hash(b"lens prescription"),
        fit_config_hash: content_hash(fit_config_toml.as_bytes()),
        fit_config_toml,
        wavelengths_nm: wavelengths_nm.to_vec(),
        zone_range_deg: [zone_angles_deg[0], zone_angles_deg[zones - 1]],
        zone_angles_deg,
        zone_spacing_deg,
        sensor_width_mm: 36.0,
        sensor_height_mm: 24.0,
        entrance_plane_z_mm: -1.0,
        stop_semi_aperture_mm: 8.5,
        efl_mm: 100.0,
        output_count: OUTPUT_COUNT as u8,
        generator: "flarefit 0.1.0 (test)".into(),
    }
}

/// The `count` first monomials in order of total degree, then lexicographic.
pub(crate) fn monomial_pool(count: usize) -> Vec<[u8; 4]> {
    let mut pool = Vec::new();
    for degree in 0u8..=20 {
        for i in 0..=degree {
            for j in 0..=degree - i {
                for k in 0..=degree - i - j {
                    pool.push([i, j, k, degree - i - j - k]);
                    if pool.len() == count {
                        return pool;
                    }
                }
            }
        }
    }
    pool
}

/// Deterministic, finite, varied test value for index tuple `key`.
pub(crate) fn test_value(key: [usize; 5]) -> f32 {
    let mixed = key.iter().fold(17usize, |acc, &part| {
        acc.wrapping_mul(31).wrapping_add(part)
    });
    ((mixed % 2001) as f32 - 1000.0) / 937.0
}

/// Nested parts of a valid ghost: output `o` uses the first `terms_per_output[o]` monomials
/// of [`monomial_pool`].
pub(crate) fn ghost_parts(
    header: &TableHeader,
    interfaces: [u16; 2],
    terms_per_output: [usize; OUTPUT_COUNT],
) -> GhostTableParts {
    let zones = header.zone_count();
    let wavelengths = header.wavelength_count();
    let monomial_count = terms_per_output.iter().copied().max().unwrap_or(1);
    let output_terms: Vec<Vec<u16>> = terms_per_output
        .iter()
        .map(|&terms| (0..terms as u16).collect())
        .collect();
    let seed = interfaces[0] as usize * 100 + interfaces[1] as usize;
    let coefficients = (0..zones)
        .map(|zone| {
            (0..wavelengths)
                .map(|wavelength| {
                    (0..OUTPUT_COUNT)
                        .map(|output| {
                            (0..terms_per_output[output])
                                .map(|term| test_value([seed, zone, wavelength, output, term]))
                                .collect()
                        })
                        .collect()
                })
                .collect()
        })
        .collect();
    let zone_flags = (0..zones)
        .map(|zone| match zone % 5 {
            1 => ZoneFlag::FewValidSamples {
                valid_fraction: 0.125,
            },
            2 => ZoneFlag::IllConditioned { condition: 3.5e6 },
            3 => ZoneFlag::UsedNeighbour {
                zone: (zone - 1) as u16,
            },
            4 => ZoneFlag::Regularized { lambda: 1e-6 },
            _ => ZoneFlag::Ok,
        })
        .collect();
    GhostTableParts {
        interfaces,
        domains: (0..zones)
            .map(|zone| SamplingDomain {
                x_min_mm: -10.0 - zone as f32 * 0.01,
                x_max_mm: 10.0,
                y_min_mm: -12.0,
                y_max_mm: 8.0 + zone as f32 * 0.02,
            })
            .collect(),
        monomials: monomial_pool(monomial_count),
        rim_interfaces: [interfaces[0] + 1, interfaces[1] + 1, NO_RIM_INTERFACE],
        output_terms,
        coefficients,
        coefficient_steps: [0.0; OUTPUT_COUNT],
        rmse: (0..zones)
            .map(|zone| std::array::from_fn(|output| 1e-4 * (1 + zone + output) as f32))
            .collect(),
        zone_flags,
        zone_condition: (0..zones).map(|zone| 10.0 + zone as f32).collect(),
        peak_tau: 0.0125,
        energy_rank: 3.25 + seed as f32,
        valid_fraction: (0..zones)
            .map(|zone| 1.0 - 0.05 * (zone % 4) as f32)
            .collect(),
    }
}

/// A valid ghost built through [`GhostTable::from_parts`].
pub(crate) fn ghost(
    header: &TableHeader,
    interfaces: [u16; 2],
    terms_per_output: [usize; OUTPUT_COUNT],
) -> GhostTable {
    GhostTable::from_parts(ghost_parts(header, interfaces, terms_per_output), header)
        .expect("test ghost is valid")
}

/// Three zones, two wavelengths, two ghosts with different term counts.
pub(crate) fn small_table() -> CoefficientTable {
    let header = header(3, &[486.13, 656.27]);
    let ghosts = vec![
        ghost(&header, [4, 1], [2, 2, 3, 3, 1, 2, 1, 1, 1]),
        ghost(&header, [7, 5], [1, 1, 2, 1, 1, 1, 1, 1, 1]),
    ];
    CoefficientTable { header, ghosts }
}

/// One ghost at the reference defaults: 241 zones over 0–60°, 3 wavelengths, the given
/// term counts per output.
pub(crate) fn reference_table(terms_per_output: [usize; OUTPUT_COUNT]) -> CoefficientTable {
    let header = header(241, &[450.0, 550.0, 650.0]);
    let ghosts = vec![ghost(&header, [9, 3], terms_per_output)];
    CoefficientTable { header, ghosts }
}
