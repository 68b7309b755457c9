//! `flarefit lens info LENS [--json]`: the interface table and first-order properties.

use anyhow::Result;
use flarefit_lenses::library::{library_names, load_library_lens};
use flarefit_lenses::{enumerate_ghosts, paraxial_properties, GhostRule};
use serde_json::json;

use crate::lens_argument::resolve_lens_argument;

/// The d line, nm: first-order properties are reported there.
const D_LINE_NM: f64 = 587.56;

/// Prints the lens report.
pub fn run(lens: &str, as_json: bool) -> Result<()> {
    let resolved = resolve_lens_argument(lens)?;
    let system = &resolved.system;
    let paraxial = paraxial_properties(system, D_LINE_NM);
    let ghosts = enumerate_ghosts(system, GhostRule::SameSideOfStop).len();
    let all_pairs = enumerate_ghosts(system, GhostRule::AllPairs).len();
    let stated_efl = resolved
        .file
        .stated
        .focal_length_mm
        .as_ref()
        .and_then(|v| v.at(resolved.position.as_deref()));
    let interfaces: Vec<serde_json::Value> = system
        .interfaces
        .iter()
        .enumerate()
        .map(|(index, interface)| {
            json!({
                "index": index,
                "radius_mm": interface.radius_mm,
                "vertex_z_mm": interface.vertex_z_mm,
                "thickness_mm": system.interfaces.get(index + 1).map_or(system.sensor_z_mm, |n| n.vertex_z_mm) - interface.vertex_z_mm,
                "semi_aperture_mm": interface.semi_aperture_mm,
                "n_d_after": interface.medium_after.index_at(D_LINE_NM),
                "stop": interface.is_stop,
                "coating": interface.film.map(|f| json!({"index": f.index, "wavelength_nm": f.design_wavelength_nm})),
            })
        })
        .collect();
    if as_json {
        let report = json!({
            "name": resolved.file.name,
            "position": resolved.position,
            "source": resolved.file.provenance.source,
            "efl_mm": paraxial.efl_mm,
            "bfl_mm": paraxial.bfl_mm,
            "f_number": paraxial.f_number,
            "entrance_pupil": {"z_mm": paraxial.entrance_pupil_z_mm, "radius_mm": paraxial.entrance_pupil_radius_mm},
            "sensor_distance_mm": paraxial.sensor_distance_mm,
            "sensor_mm": system.sensor_size_mm,
            "stated_efl_mm": stated_efl,
            "stated_f_number": resolved.file.stated.f_number,
            "stop_index": system.stop_index,
            "ghost_count": ghosts,
            "ghost_count_all_pairs": all_pairs,
            "interfaces": interfaces,
        });
        println!("{}", serde_json::to_string_pretty(&report)?);
        return Ok(());
    }
    println!("{}  ({})", system.name, resolved.file.provenance.source);
    println!(
        "{:>3} {:>11} {:>10} {:>10} {:>9} {:>8}  notes",
        "#", "R mm", "t mm", "z mm", "n_d", "semi mm"
    );
    for (index, interface) in system.interfaces.iter().enumerate() {
        let thickness = system
            .interfaces
            .get(index + 1)
            .map_or(system.sensor_z_mm, |n| n.vertex_z_mm)
            - interface.vertex_z_mm;
        let mut notes = Vec::new();
        if interface.is_stop {
            notes.push("STOP".to_string());
        }
        if let Some(film) = interface.film {
            notes.push(format!(
                "coated n={} @{} nm",
                film.index, film.design_wavelength_nm
            ));
        }
        println!(
            "{index:>3} {:>11.4} {:>10.4} {:>10.4} {:>9.5} {:>8.3}  {}",
            interface.radius_mm,
            thickness,
            interface.vertex_z_mm,
            interface.medium_after.index_at(D_LINE_NM),
            interface.semi_aperture_mm,
            notes.join(", ")
        );
    }
    println!(
        "sensor plane at z = {:.4} mm, {} x {} mm",
        system.sensor_z_mm, system.sensor_size_mm[0], system.sensor_size_mm[1]
    );
    let stated = stated_efl.map_or(String::new(), |s| format!(" (stated {s} mm)"));
    println!(
        "EFL {:.3} mm{stated}, BFL {:.3} mm, f/{:.2}",
        paraxial.efl_mm, paraxial.bfl_mm, paraxial.f_number
    );
    println!(
        "entrance pupil: radius {:.3} mm at z = {:.3} mm",
        paraxial.entrance_pupil_radius_mm, paraxial.entrance_pupil_z_mm
    );
    println!(
        "ghosts: {ghosts} (both reflections on one side of the stop), {all_pairs} (all pairs)"
    );
    Ok(())
}

/// Prints the library's lenses with their positions and ghost counts.
pub fn list_library() -> Result<()> {
    for name in library_names() {
        let lens = load_library_lens(name)?;
        let positions = lens.position_names();
        let suffix = if positions.is_empty() {
            String::new()
        } else {
            format!(" @{}", positions.join("|"))
        };
        println!("{name}{suffix}  — {}", lens.provenance.source);
    }
    Ok(())
}
