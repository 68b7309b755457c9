//! `flarefit table info TABLE [--json]`: the ghosts, terms, errors and bytes of a table.

use std::path::Path;

use anyhow::Result;
use flarefit_schemas::coefficient_table::{CoefficientTable, OUTPUT_NAMES};

/// Prints the table summary.
pub fn run(path: &Path, as_json: bool) -> Result<()> {
    let table = CoefficientTable::load(path)?;
    let bytes = std::fs::metadata(path).map(|m| m.len()).unwrap_or(0);
    if as_json {
        let mut summary = table.to_summary_json()?;
        if let Some(object) = summary.as_object_mut() {
            object.insert("file_bytes".into(), bytes.into());
        }
        println!("{}", serde_json::to_string_pretty(&summary)?);
        return Ok(());
    }
    let h = &table.header;
    let position = h
        .lens_position
        .as_deref()
        .map_or(String::new(), |p| format!("@{p}"));
    let added = h.added_zone_angles_deg();
    let added_text = match (added.first(), added.last()) {
        (Some(first), Some(last)) => format!(
            ", {} of them added between the even ones, {first}°–{last}°",
            added.len()
        ),
        _ => String::new(),
    };
    println!("{}{position}: {} ghosts, {} zones ({}°–{}° every {}°{added_text}), wavelengths {:?} nm, {} bytes ({:.1} KB per ghost)",
        h.lens_name, table.ghosts.len(), h.zone_count(), h.zone_range_deg[0], h.zone_range_deg[1], h.zone_spacing_deg,
        h.wavelengths_nm, bytes, bytes as f64 / table.ghosts.len().max(1) as f64 / 1000.0);
    println!(
        "generator {}, EFL {:.2} mm, sensor {} x {} mm",
        h.generator, h.efl_mm, h.sensor_width_mm, h.sensor_height_mm
    );
    println!(
        "{:>9} {:>11} {:>9} {:>22} {:>12} {:>8}",
        "ghost", "energy", "peak tau", "terms x_a..rho_rest", "med. xs/ys mm", "flagged"
    );
    let mut order: Vec<usize> = (0..table.ghosts.len()).collect();
    order.sort_by(|&i, &j| {
        table.ghosts[j]
            .energy_rank
            .total_cmp(&table.ghosts[i].energy_rank)
            .then(i.cmp(&j))
    });
    for index in order {
        let ghost = &table.ghosts[index];
        let terms: Vec<String> = ghost
            .output_terms
            .iter()
            .map(|t| t.len().to_string())
            .collect();
        let mut sensor: Vec<f32> = (0..ghost.zone_count())
            .filter(|&z| ghost.valid_fraction[z] > 0.0)
            .map(|z| {
                ghost
                    .rmse_of(z, 2)
                    .unwrap_or(0.0)
                    .max(ghost.rmse_of(z, 3).unwrap_or(0.0))
            })
            .collect();
        sensor.sort_by(f32::total_cmp);
        let median = sensor.get(sensor.len() / 2).copied().unwrap_or(0.0);
        let flagged = ghost.zone_flags.iter().filter(|f| f.name() != "ok").count();
        println!(
            "{:>9} {:>11.3e} {:>9.2e} {:>22} {:>12.2e} {:>8}",
            format!("({},{})", ghost.interfaces[0], ghost.interfaces[1]),
            ghost.energy_rank,
            ghost.peak_tau,
            terms.join(" "),
            median,
            flagged
        );
    }
    let pairs: usize = table
        .ghosts
        .iter()
        .map(|g| g.zone_count().saturating_sub(1))
        .sum();
    let shared: usize = table
        .ghosts
        .iter()
        .map(|g| g.neighbour_zones_sharing_a_domain())
        .sum();
    println!(
        "neighbouring zones sampling the same domain (blended once per light, one polynomial per ray between their centres): {shared} of {pairs} pairs ({:.1} %)",
        100.0 * shared as f64 / pairs.max(1) as f64
    );
    println!("outputs: {}", OUTPUT_NAMES.join(", "));
    Ok(())
}
