//! Leaving out the zones a scene cannot reach and the wavelengths its colour mode does not
//! use: a table restricted to a contiguous run of zones (the zones inside the scene's angle
//! range plus the cubic blend's neighbours on each side) and to a subset of its
//! wavelengths.

use anyhow::{bail, Result};
use flarefit_schemas::coefficient_table::{CoefficientTable, GhostTable, ZoneFlag, OUTPUT_COUNT};

/// Tolerance on angles when comparing a scene range with zone centres, degrees.
const ANGLE_TOLERANCE_DEG: f64 = 1e-4;

/// The zones `first..=last` to keep for `range_deg` over `zone_angles_deg` (increasing):
/// every zone the runtime's cubic blend weighs at a light in the range (the centres inside
/// it, the nearest centre at or beyond each end, and one more beyond that where there is one).
/// An error when the range leaves the table's zones.
pub fn kept_zone_range(zone_angles_deg: &[f32], range_deg: [f64; 2]) -> Result<(usize, usize)> {
    let (Some(&first_angle), Some(&last_angle)) = (zone_angles_deg.first(), zone_angles_deg.last())
    else {
        bail!("the table has no zones");
    };
    let (first_angle, last_angle) = (first_angle as f64, last_angle as f64);
    if range_deg[0] < first_angle - ANGLE_TOLERANCE_DEG
        || range_deg[1] > last_angle + ANGLE_TOLERANCE_DEG
    {
        bail!(
            "the scene's light angles {:.3}°–{:.3}° leave the table's zones {first_angle}°–{last_angle}°; fit the table over a wider range (zones.max_deg) or narrow the scene",
            range_deg[0],
            range_deg[1]
        );
    }
    let count = zone_angles_deg.len();
    // The last zone at or below the range's start and the first at or above its end bracket
    // every light of the range; the cubic blend also weighs one zone beyond each. Compared
    // exactly: a centre just past an end (within the tolerance) brackets nothing there, and
    // the light at the end still weighs the zone beyond the one below it.
    let first = zone_angles_deg
        .iter()
        .rposition(|&angle| angle as f64 <= range_deg[0])
        .unwrap_or(0)
        .saturating_sub(1);
    let last = zone_angles_deg
        .iter()
        .position(|&angle| angle as f64 >= range_deg[1])
        .map_or(count - 1, |zone| (zone + 1).min(count - 1));
    Ok((first, last))
}

/// `table` with only zones `first..=last` and the wavelengths `wavelengths` (indices,
/// increasing); every ghost is cut to match, `used_neighbour` flags point into the kept
/// zones.
pub fn restrict_table(
    table: &CoefficientTable,
    (first, last): (usize, usize),
    wavelengths: &[usize],
) -> Result<CoefficientTable> {
    let header = &table.header;
    if first > last || last >= header.zone_count() {
        bail!(
            "zones {first}..={last} are not inside the table's {} zones",
            header.zone_count()
        );
    }
    if wavelengths.is_empty() || wavelengths.iter().any(|&w| w >= header.wavelength_count()) {
        bail!(
            "wavelength indices {wavelengths:?} are not inside the table's {} wavelengths",
            header.wavelength_count()
        );
    }
    let mut restricted = header.clone();
    restricted.zone_angles_deg = header.zone_angles_deg[first..=last].to_vec();
    restricted.zone_range_deg = [header.zone_angles_deg[first], header.zone_angles_deg[last]];
    if first == last {
        restricted.zone_spacing_deg = 0.0;
    }
    restricted.wavelengths_nm = wavelengths
        .iter()
        .map(|&w| header.wavelengths_nm[w])
        .collect();
    let ghosts = table
        .ghosts
        .iter()
        .map(|ghost| restrict_ghost(ghost, header.wavelength_count(), (first, last), wavelengths))
        .collect();
    let restricted = CoefficientTable {
        header: restricted,
        ghosts,
    };
    restricted.validate("restricted table")?;
    Ok(restricted)
}

fn restrict_ghost(
    ghost: &GhostTable,
    table_wavelengths: usize,
    (first, last): (usize, usize),
    wavelengths: &[usize],
) -> GhostTable {
    let total_terms = ghost.total_terms();
    let mut coefficients = Vec::with_capacity((last - first + 1) * wavelengths.len() * total_terms);
    for zone in first..=last {
        for &wavelength in wavelengths {
            let start = (zone * table_wavelengths + wavelength) * total_terms;
            coefficients.extend_from_slice(&ghost.coefficients[start..start + total_terms]);
        }
    }
    let zones = first..=last;
    let kept = last - first;
    GhostTable {
        domains: ghost.domains[zones.clone()].to_vec(),
        coefficients,
        rmse: ghost.rmse[first * OUTPUT_COUNT..(last + 1) * OUTPUT_COUNT].to_vec(),
        zone_flags: ghost.zone_flags[zones.clone()]
            .iter()
            .enumerate()
            .map(|(own, flag)| match *flag {
                ZoneFlag::UsedNeighbour { zone } => {
                    let neighbour = (zone as usize).saturating_sub(first).min(kept);
                    if neighbour == own {
                        // The zone it copied was left out: say only that it had no valid ray.
                        ZoneFlag::FewValidSamples {
                            valid_fraction: 0.0,
                        }
                    } else {
                        ZoneFlag::UsedNeighbour {
                            zone: neighbour as u16,
                        }
                    }
                }
                other => other,
            })
            .collect(),
        zone_condition: ghost.zone_condition[zones.clone()].to_vec(),
        valid_fraction: ghost.valid_fraction[zones].to_vec(),
        ..ghost.clone()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const ANGLES: [f32; 6] = [0.0, 2.0, 4.0, 6.0, 8.0, 10.0];

    #[test]
    fn the_range_keeps_the_cubic_blends_zones_beyond_each_end() {
        assert_eq!(kept_zone_range(&ANGLES, [3.0, 5.0]).unwrap(), (0, 4));
        assert_eq!(kept_zone_range(&ANGLES, [4.0, 6.0]).unwrap(), (1, 4));
        assert_eq!(kept_zone_range(&ANGLES, [0.0, 10.0]).unwrap(), (0, 5));
        assert_eq!(kept_zone_range(&ANGLES, [0.0, 0.0]).unwrap(), (0, 1));
        assert_eq!(kept_zone_range(&ANGLES, [4.5, 4.5]).unwrap(), (1, 4));
    }

    /// Every zone the cubic blend weighs at any light of the range is kept.
    #[test]
    fn every_zone_a_light_of_the_range_blends_is_kept() {
        use flarefit_runtime::zone_interpolation::zone_weights;
        use flarefit_runtime::InterpolationMode;
        for range in [
            [3.0, 5.0],
            [4.0, 6.0],
            [0.5, 1.5],
            [8.5, 10.0],
            [4.5, 4.5],
            [3.99995, 6.00005],
        ] {
            let (first, last) = kept_zone_range(&ANGLES, range).unwrap();
            for step in 0..=40 {
                let angle = range[0] + (range[1] - range[0]) * step as f64 / 40.0;
                let weights = zone_weights(&ANGLES, angle, InterpolationMode::CatmullRom);
                for k in 0..4 {
                    if weights.weights[k] != 0.0 || weights.fallback_weights[k] != 0.0 {
                        let zone = weights.zones[k] as usize;
                        assert!(
                            (first..=last).contains(&zone),
                            "{range:?} at {angle}°: zone {zone}"
                        );
                    }
                }
            }
        }
    }

    #[test]
    fn a_range_beyond_the_zones_is_an_error() {
        let error = kept_zone_range(&ANGLES, [0.0, 12.0])
            .unwrap_err()
            .to_string();
        assert!(
            error.contains("0.000°–12.000°") && error.contains("0°–10°"),
            "{error}"
        );
    }
}
