//! First-order (paraxial) analysis by the y–nu trace: effective and back focal lengths,
//! entrance pupil, f-number. Heights in mm, slopes in radians, at one wavelength.

use crate::optical_system::OpticalSystem;

/// A paraxial ray: height y (mm) and slope u (rad) in the medium of index n.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ParaxialRay {
    /// Height above the axis, mm.
    pub height_mm: f64,
    /// Slope dy/dz.
    pub slope: f64,
}

/// The first-order properties of a lens at one wavelength.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ParaxialProperties {
    /// Effective focal length, mm.
    pub efl_mm: f64,
    /// Back focal length: last vertex to the paraxial focus, mm.
    pub bfl_mm: f64,
    /// Distance from the last vertex to the sensor plane, mm.
    pub sensor_distance_mm: f64,
    /// Entrance pupil position, mm from the first vertex (+z toward the sensor).
    pub entrance_pupil_z_mm: f64,
    /// Entrance pupil radius, mm.
    pub entrance_pupil_radius_mm: f64,
    /// Working f-number at infinity focus, EFL / entrance pupil diameter.
    pub f_number: f64,
    /// The wavelength of the analysis, nm.
    pub wavelength_nm: f64,
}

/// Paraxial refraction at interface `index`: n'u' = n u − y (n' − n) / R, then transfer to
/// the next vertex. Returns the ray just before the next vertex (after `thickness`).
fn refract_and_transfer(
    system: &OpticalSystem,
    indices: &[f64],
    index: usize,
    ray: ParaxialRay,
) -> ParaxialRay {
    let n_before = if index == 0 { 1.0 } else { indices[index - 1] };
    let n_after = indices[index];
    let interface = &system.interfaces[index];
    let curvature = if interface.radius_mm == 0.0 {
        0.0
    } else {
        1.0 / interface.radius_mm
    };
    let reduced_slope = n_before * ray.slope - ray.height_mm * (n_after - n_before) * curvature;
    let slope = reduced_slope / n_after;
    let next_z = system
        .interfaces
        .get(index + 1)
        .map_or(system.sensor_z_mm, |next| next.vertex_z_mm);
    ParaxialRay {
        height_mm: ray.height_mm + slope * (next_z - interface.vertex_z_mm),
        slope,
    }
}

/// Traces a paraxial ray that meets the first vertex with `ray`, and returns the ray at each
/// vertex after the first (and finally at the sensor plane), plus the final slope.
pub fn trace_paraxial(
    system: &OpticalSystem,
    wavelength_nm: f64,
    ray: ParaxialRay,
) -> Vec<ParaxialRay> {
    let indices = system.indices_at(wavelength_nm);
    let mut states = Vec::with_capacity(system.interfaces.len() + 1);
    states.push(ray);
    let mut current = ray;
    for index in 0..system.interfaces.len() {
        current = refract_and_transfer(system, &indices, index, current);
        states.push(current);
    }
    states
}

/// The first-order properties at `wavelength_nm`.
pub fn paraxial_properties(system: &OpticalSystem, wavelength_nm: f64) -> ParaxialProperties {
    let last = system.interfaces.len() - 1;
    let last_z = system.interfaces[last].vertex_z_mm;
    let final_index = system.indices_at(wavelength_nm)[last];
    let marginal = trace_paraxial(
        system,
        wavelength_nm,
        ParaxialRay {
            height_mm: 1.0,
            slope: 0.0,
        },
    );
    let final_slope = marginal[last + 1].slope;
    let height_at_last = marginal[last].height_mm;
    let efl_mm = -1.0 / (final_index * final_slope);
    let bfl_mm = -height_at_last / final_slope;
    let tilted = trace_paraxial(
        system,
        wavelength_nm,
        ParaxialRay {
            height_mm: 0.0,
            slope: 1.0,
        },
    );
    let stop = system.stop_index;
    let marginal_at_stop = marginal[stop].height_mm;
    let tilted_at_stop = tilted[stop].height_mm;
    let entrance_pupil_z_mm = tilted_at_stop / marginal_at_stop;
    let entrance_pupil_radius_mm =
        system.interfaces[stop].semi_aperture_mm / marginal_at_stop.abs();
    ParaxialProperties {
        efl_mm,
        bfl_mm,
        sensor_distance_mm: system.sensor_z_mm - last_z,
        entrance_pupil_z_mm,
        entrance_pupil_radius_mm,
        f_number: efl_mm.abs() / (2.0 * entrance_pupil_radius_mm),
        wavelength_nm,
    }
}
