//! Lens, fit and sampling facts shared by every ghost of a coefficient table.

use std::collections::BTreeMap;

use serde::{Deserialize, Serialize};

use super::outputs::{OUTPUT_COUNT, OUTPUT_NAMES};
use super::validation_problem::{
    require, require_finite, require_finite_in, require_in_range, ValidationProblem,
};

/// Most zones a table may have (zone indices are `u16`).
pub const MAX_ZONES: usize = 1 << 16;

/// Most wavelengths a table may have (wavelength indices are `u16`).
pub const MAX_WAVELENGTHS: usize = u16::MAX as usize;

/// Largest allowed zone centre angle, degrees (exclusive).
pub const MAX_ZONE_ANGLE_DEG: f32 = 90.0;

/// Relative tolerance on each zone gap against `zone_spacing_deg`, and absolute
/// tolerance (degrees) on `zone_range_deg` against the first and last zone angles; both
/// cover f32 rounding of angles computed in f64.
pub const ZONE_ANGLE_TOLERANCE: f32 = 1e-3;

/// Most halvings of `zone_spacing_deg` a gap between neighbouring zone centres may be.
pub const MAX_ZONE_GAP_HALVINGS: u32 = 4;

/// Everything the ghosts of one table share.
///
/// Polynomial inputs, in exponent order: `x_p, y_p, r_p, 1 − r_p` (see
/// [`super::SamplingDomain`]). Outputs, in storage order (`output_count` = 8):
/// `x_a, y_a` (position at the aperture stop over the stop's semi-aperture), `x_s, y_s`
/// (sensor position, mm), `tau` (transmitted fraction), `rho_sq_1, rho_sq_2, rho_sq_rest`
/// (squared rim ratios; the relative radius ρ is the root of their maximum, see
/// [`super::relative_radius_of`]).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TableHeader {
    /// Name of the lens prescription.
    pub lens_name: String,
    /// Zoom or focus position the table was fitted at, if the lens has several.
    pub lens_position: Option<String>,
    /// SHA-256 of the lens prescription file's bytes (`codec::content_hash`).
    pub lens_hash: [u8; 32],
    /// SHA-256 of `fit_config_toml`'s bytes.
    pub fit_config_hash: [u8; 32],
    /// The fit configuration used, as TOML text, for reproducibility.
    pub fit_config_toml: String,
    /// Wavelengths, nm, in the order of the coefficient arrays; distinct.
    pub wavelengths_nm: Vec<f32>,
    /// Zone centre angles of incidence, degrees, strictly increasing, in [0, 90). Each gap
    /// between neighbours is `zone_spacing_deg` / 2ᵏ for some k in
    /// 0..=[`MAX_ZONE_GAP_HALVINGS`]: evenly spaced centres, with centres added between
    /// them where a ghost needs them (the fit config's `zones.refine`).
    pub zone_angles_deg: Vec<f32>,
    /// First and last zone centre angle, degrees.
    pub zone_range_deg: [f32; 2],
    /// Distance between neighbouring evenly spaced zone centres, degrees (0 for a single
    /// zone); refined gaps are this halved.
    pub zone_spacing_deg: f32,
    /// Sensor width (x), mm.
    pub sensor_width_mm: f32,
    /// Sensor height (y), mm.
    pub sensor_height_mm: f32,
    /// z of the entrance plane on which sampling domains lie, mm (z = 0 at the first
    /// interface's vertex, +z toward the sensor).
    pub entrance_plane_z_mm: f32,
    /// Clear semi-aperture of the aperture stop, mm; `x_a, y_a` are in units of it.
    pub stop_semi_aperture_mm: f32,
    /// Effective focal length, mm.
    pub efl_mm: f32,
    /// Number of outputs, always 6 (`x_a, y_a, x_s, y_s, tau, rho`).
    pub output_count: u8,
    /// Tool and version that wrote the table, e.g. `flarefit 0.1.0`.
    pub generator: String,
}

/// `count` evenly spaced zone centre angles from `first_deg` to `last_deg` (computed in
/// f64, stored as f32), and their spacing; a single zone has spacing 0.
pub fn uniform_zone_angles_deg(first_deg: f64, last_deg: f64, count: usize) -> (Vec<f32>, f32) {
    if count <= 1 {
        return (vec![first_deg as f32; count], 0.0);
    }
    let spacing = (last_deg - first_deg) / (count - 1) as f64;
    let angles = (0..count)
        .map(|index| (first_deg + index as f64 * spacing) as f32)
        .collect();
    (angles, spacing as f32)
}

impl TableHeader {
    /// Number of angle zones.
    pub fn zone_count(&self) -> usize {
        self.zone_angles_deg.len()
    }

    /// The zone centres that lie between the evenly spaced ones (added by the fit's zone
    /// refinement), degrees, increasing.
    pub fn added_zone_angles_deg(&self) -> Vec<f32> {
        let spacing = self.zone_spacing_deg;
        if !(spacing > 0.0) {
            return Vec::new();
        }
        let first = self.zone_range_deg[0];
        self.zone_angles_deg
            .iter()
            .copied()
            .filter(|&angle| {
                let steps = (angle - first) / spacing;
                (steps - steps.round()).abs() > ZONE_ANGLE_TOLERANCE
            })
            .collect()
    }

    /// Number of wavelengths.
    pub fn wavelength_count(&self) -> usize {
        self.wavelengths_nm.len()
    }

    /// Checks every field (see the field documentation for the rules).
    pub fn validate(&self) -> Result<(), ValidationProblem> {
        require(
            !self.lens_name.is_empty(),
            || "header.lens_name".into(),
            || "is empty".into(),
        )?;
        if let Some(position) = &self.lens_position {
            require(
                !position.is_empty(),
                || "header.lens_position".into(),
                || "is empty".into(),
            )?;
        }
        let config_hash = crate::codec::content_hash(self.fit_config_toml.as_bytes());
        require(
            config_hash == self.fit_config_hash,
            || "header.fit_config_toml".into(),
            || {
                format!(
                    "its SHA-256 {} differs from header.fit_config_hash {}: the stored fit config was changed",
                    crate::codec::hash_to_hex(&config_hash),
                    crate::codec::hash_to_hex(&self.fit_config_hash)
                )
            },
        )?;
        require(
            !self.generator.is_empty(),
            || "header.generator".into(),
            || "is empty".into(),
        )?;
        require_in_range(
            self.output_count as usize == OUTPUT_COUNT,
            self.output_count,
            || format!("{OUTPUT_COUNT} ({})", OUTPUT_NAMES.join(", ")),
            || "header.output_count".into(),
        )?;
        validate_wavelengths("header", &self.wavelengths_nm)?;
        validate_zone_angles("header", &self.zone_angles_deg)?;
        self.validate_zone_range_and_spacing()?;
        self.validate_optics()
    }

    fn validate_zone_range_and_spacing(&self) -> Result<(), ValidationProblem> {
        let angles = &self.zone_angles_deg;
        let (first, last) = (angles[0], angles[angles.len() - 1]);
        for (index, (bound, expected)) in self.zone_range_deg.iter().zip([first, last]).enumerate()
        {
            require_finite(*bound as f64, || format!("header.zone_range_deg[{index}]"))?;
            require(
                (bound - expected).abs() <= ZONE_ANGLE_TOLERANCE,
                || format!("header.zone_range_deg[{index}]"),
                || format!("is {bound}, but the zone angles run from {first} to {last}"),
            )?;
        }
        let spacing = self.zone_spacing_deg;
        if angles.len() == 1 {
            return require_in_range(
                spacing == 0.0,
                spacing,
                || "0 for a single zone".into(),
                || "header.zone_spacing_deg".into(),
            );
        }
        require_finite_in(
            spacing as f64,
            |value| value > 0.0,
            "> 0",
            || "header.zone_spacing_deg".into(),
        )?;
        for (index, pair) in angles.windows(2).enumerate() {
            let gap = pair[1] - pair[0];
            require(
                (0..=MAX_ZONE_GAP_HALVINGS).any(|halvings| {
                    let expected = spacing / (1u32 << halvings) as f32;
                    (gap - expected).abs() <= ZONE_ANGLE_TOLERANCE * spacing
                }),
                || format!("header.zone_angles_deg[{}]", index + 1),
                || {
                    format!(
                        "gap {gap} to the previous zone is not zone_spacing_deg {spacing} halved 0 to {MAX_ZONE_GAP_HALVINGS} times"
                    )
                },
            )?;
        }
        Ok(())
    }

    fn validate_optics(&self) -> Result<(), ValidationProblem> {
        let positive = [
            ("header.sensor_width_mm", self.sensor_width_mm),
            ("header.sensor_height_mm", self.sensor_height_mm),
            ("header.stop_semi_aperture_mm", self.stop_semi_aperture_mm),
        ];
        for (field, value) in positive {
            require_finite_in(value as f64, |value| value > 0.0, "> 0", || field.into())?;
        }
        require_finite(self.entrance_plane_z_mm as f64, || {
            "header.entrance_plane_z_mm".into()
        })?;
        require_finite_in(
            self.efl_mm as f64,
            |value| value != 0.0,
            "non-zero",
            || "header.efl_mm".into(),
        )
    }
}

/// Between 1 and [`MAX_WAVELENGTHS`] finite, positive, distinct wavelengths; `owner`
/// prefixes field names in problems (`header`, `dataset`).
pub(crate) fn validate_wavelengths(
    owner: &str,
    wavelengths_nm: &[f32],
) -> Result<(), ValidationProblem> {
    require_in_range(
        (1..=MAX_WAVELENGTHS).contains(&wavelengths_nm.len()),
        wavelengths_nm.len(),
        || format!("1 to {MAX_WAVELENGTHS} wavelengths"),
        || format!("{owner}.wavelengths_nm (count)"),
    )?;
    let mut first_index_of_value = BTreeMap::new();
    for (index, wavelength) in wavelengths_nm.iter().enumerate() {
        require_finite_in(
            *wavelength as f64,
            |value| value > 0.0,
            "> 0 nm",
            || format!("{owner}.wavelengths_nm[{index}]"),
        )?;
        let first_index = *first_index_of_value
            .entry(wavelength.to_bits())
            .or_insert(index);
        require(
            first_index == index,
            || format!("{owner}.wavelengths_nm[{index}]"),
            || format!("{wavelength} nm repeats wavelengths_nm[{first_index}]"),
        )?;
    }
    Ok(())
}

/// Between 1 and [`MAX_ZONES`] finite angles in [0, 90) degrees, strictly increasing;
/// `owner` prefixes field names in problems.
pub(crate) fn validate_zone_angles(
    owner: &str,
    zone_angles_deg: &[f32],
) -> Result<(), ValidationProblem> {
    require_in_range(
        (1..=MAX_ZONES).contains(&zone_angles_deg.len()),
        zone_angles_deg.len(),
        || format!("1 to {MAX_ZONES} zones"),
        || format!("{owner}.zone_angles_deg (count)"),
    )?;
    for (index, angle) in zone_angles_deg.iter().enumerate() {
        require_finite_in(
            *angle as f64,
            |value| (0.0..MAX_ZONE_ANGLE_DEG as f64).contains(&value),
            "[0, 90) degrees",
            || format!("{owner}.zone_angles_deg[{index}]"),
        )?;
        if index > 0 {
            let previous = zone_angles_deg[index - 1];
            require(
                previous < *angle,
                || format!("{owner}.zone_angles_deg[{index}]"),
                || format!("{angle} is not above the previous zone angle {previous}"),
            )?;
        }
    }
    Ok(())
}
