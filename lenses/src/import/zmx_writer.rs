//! Zemax OpticStudio sequential lens files (`*.zmx`), written: what [`super::zmx`] reads,
//! as ASCII text (OpticStudio opens ASCII as well as its own UTF-16), so that a designer can
//! check flarefit's model of a lens in their own tool.
//!
//! The object surface 0 is at infinity; each interface is a STANDARD surface with its
//! curvature, thickness, glass (a catalogue name, else the model glass `___BLANK` with n_d
//! and V_d; a Sellmeier medium as its n_d and V_d), semi-diameter and `STOP`; the image
//! surface's semi-diameter is half the sensor diagonal. The system aperture is the paraxial
//! entrance pupil diameter at the d line (`ENPD`), the wavelength the d line. A zoom is written
//! at one position, plus `MNUM` and one `THIC` operand per position for every thickness that
//! varies. Coatings have no counterpart and are not written; a `NOTE` line says so, and
//! names each Sellmeier medium written as a model glass.

use std::fmt::Write;

use flarefit_schemas::lens::glass_catalogue::WAVELENGTH_D_NM;
use flarefit_schemas::lens::{LensFile, PerPosition};

use super::import_error::ImportError;
use super::interface_table::{export_position, rows_of_lens};
use super::zmx::ZMX_MODEL_GLASS;
use crate::paraxial::paraxial_properties;
use crate::OpticalSystem;

/// Writes `lens` at `position` (a zoom's default when `None`) as a `.zmx` file.
pub fn write_zmx_lens(lens: &LensFile, position: Option<&str>) -> Result<String, ImportError> {
    let position = export_position(lens, position, "zmx")?;
    let rows = rows_of_lens(lens, position.as_deref(), "zmx")?;
    let export_error = |problem: String| ImportError::Export {
        name: lens.name.clone(),
        format: "zmx".into(),
        problem,
    };
    let system = OpticalSystem::from_lens_file(lens, position.as_deref())
        .map_err(|error| export_error(error.to_string()))?;
    let pupil_diameter_mm =
        2.0 * paraxial_properties(&system, WAVELENGTH_D_NM).entrance_pupil_radius_mm;
    let mut out = String::new();
    let _ = writeln!(out, "VERS 190513 80 123457 L123457");
    let _ = writeln!(out, "MODE SEQ");
    let title = if lens.description.is_empty() {
        &lens.name
    } else {
        &lens.description
    };
    let _ = writeln!(out, "NAME {}", ascii_line(title));
    let _ = writeln!(
        out,
        "NOTE 0 flarefit lens {} at position {}",
        ascii_line(&lens.name),
        position.as_deref().unwrap_or("(prime)")
    );
    for (index, interface) in lens.interfaces.iter().enumerate() {
        if interface.sellmeier.is_some() {
            let _ = writeln!(
                out,
                "NOTE 0 surface {}: a Sellmeier medium, written as a model glass of its n_d and V_d",
                index + 1
            );
        }
    }
    let _ = writeln!(
        out,
        "NOTE 0 flarefit coatings have no counterpart here and are not written"
    );
    let _ = writeln!(out, "UNIT MM X W X CM MR CPMM");
    let _ = writeln!(out, "ENPD {pupil_diameter_mm}");
    let _ = writeln!(out, "WAVM 1 {} 1", WAVELENGTH_D_NM / 1000.0);
    let _ = writeln!(out, "PWAV 1");
    let _ = writeln!(out, "SURF 0\n  TYPE STANDARD\n  CURV 0.0\n  DISZ INFINITY");
    for (index, (interface, row)) in lens.interfaces.iter().zip(&rows).enumerate() {
        let curvature = if row.radius_mm == 0.0 {
            0.0
        } else {
            1.0 / row.radius_mm
        };
        let _ = writeln!(out, "SURF {}", index + 1);
        let _ = writeln!(out, "  TYPE STANDARD");
        let _ = writeln!(out, "  CURV {curvature} 0 0 0 0 \"\"");
        let _ = writeln!(out, "  DISZ {}", row.thickness_mm);
        if let Some(glass) = &interface.glass {
            let _ = writeln!(
                out,
                "  GLAS {} 0 0 {} {} 0 0 0 0 0 0",
                glass.to_ascii_uppercase(),
                row.n_d,
                row.v_d
            );
        } else if row.n_d != 1.0 {
            let _ = writeln!(
                out,
                "  GLAS {ZMX_MODEL_GLASS} 1 0 {} {} 0 0 0 0 0 0",
                row.n_d, row.v_d
            );
        }
        let _ = writeln!(out, "  DIAM {} 1 0 0 1 \"\"", row.semi_aperture_mm);
        if row.stop {
            let _ = writeln!(out, "  STOP");
        }
    }
    let half_diagonal_mm = lens.sensor.width_mm.hypot(lens.sensor.height_mm) / 2.0;
    let _ = writeln!(
        out,
        "SURF {}\n  TYPE STANDARD\n  CURV 0.0\n  DISZ 0\n  DIAM {half_diagonal_mm} 1 0 0 1 \"\"",
        lens.interfaces.len() + 1
    );
    if let (Some(zoom), Some(position)) = (&lens.zoom, &position) {
        let current = zoom
            .positions
            .iter()
            .position(|p| p == position)
            .map_or(1, |i| i + 1);
        let _ = writeln!(out, "MNUM {} {current}", zoom.positions.len());
        for (index, interface) in lens.interfaces.iter().enumerate() {
            if let PerPosition::ByPosition(_) = interface.thickness_mm {
                for (configuration, name) in zoom.positions.iter().enumerate() {
                    let thickness = interface.thickness_mm.at(Some(name)).ok_or_else(|| {
                        export_error(format!(
                            "interface[{index}] has no thickness at position `{name}`"
                        ))
                    })?;
                    let _ = writeln!(out, "THIC {} {} {thickness}", index + 1, configuration + 1);
                }
            }
        }
    }
    Ok(out)
}

/// `text` on one line of printable ASCII: other characters become `?`.
fn ascii_line(text: &str) -> String {
    text.chars()
        .map(|c| {
            if c.is_ascii_graphic() || c == ' ' {
                c
            } else {
                '?'
            }
        })
        .collect()
}
