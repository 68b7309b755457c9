//! The scene file's serde types, mirroring the TOML a person writes (see the module
//! documentation of [`super`] for an example). Lengths in mm, angles in degrees.

use serde::{Deserialize, Serialize};

/// The value of the `format` key of every scene file.
pub const SCENE_FORMAT_NAME: &str = "flarefit-scene";
/// The scene file format version this crate reads.
pub const SCENE_FORMAT_VERSION: u32 = 1;
/// The wavelength `mode = "mono"` keeps the nearest table wavelength to, nm.
pub const MONO_WAVELENGTH_NM: f64 = 550.0;

/// A whole scene file.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SceneFile {
    /// Always [`SCENE_FORMAT_NAME`].
    pub format: String,
    /// Always [`SCENE_FORMAT_VERSION`].
    pub format_version: u32,
    /// Name of the scene, e.g. `third-person-35mm`.
    pub name: String,
    /// One line for people.
    #[serde(default)]
    pub description: String,
    /// The camera's sensor and output image.
    pub camera: SceneCamera,
    /// The light angles the scene can reach.
    pub angles: SceneAngles,
    /// The iris the scene renders with.
    pub iris: SceneIris,
    /// Which wavelengths the scene renders.
    pub colour: SceneColour,
    /// How far the exported asset may be from what the full table (or the tracer) gives.
    pub budget: SceneBudget,
    /// Which ghosts are too faint to ship.
    pub threshold: SceneThreshold,
}

/// The camera: sensor and output resolution.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SceneCamera {
    /// Sensor width (x), mm.
    pub sensor_width_mm: f64,
    /// Sensor height (y), mm.
    pub sensor_height_mm: f64,
    /// Output image width and height, pixels.
    #[serde(deserialize_with = "crate::fixed_array::exactly")]
    pub resolution: [u32; 2],
}

/// The light angles: a field of view plus a margin, or an explicit range. Exactly one of
/// `field_of_view_deg` and `range_deg` is given.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SceneAngles {
    /// Full diagonal field of view of the image, degrees, in (0, 180).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub field_of_view_deg: Option<f64>,
    /// Extra incidence angle beyond the half field of view for lights outside the frame,
    /// degrees (≥ 0; only with `field_of_view_deg`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub margin_deg: Option<f64>,
    /// Smallest and largest incidence angle, degrees, `0 ≤ first ≤ last < 90`.
    #[serde(
        default,
        skip_serializing_if = "Option::is_none",
        deserialize_with = "crate::fixed_array::optional_exactly"
    )]
    pub range_deg: Option<[f64; 2]>,
}

/// Shape of the iris.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum IrisShape {
    /// A circle.
    Round,
    /// A regular polygon with `blades` corners.
    Polygon,
}

/// The iris.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SceneIris {
    /// Round or polygonal.
    pub shape: IrisShape,
    /// Number of blades, 3 to 32, for a polygonal iris only.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub blades: Option<u32>,
    /// Smallest and largest f-number the scene uses, `0 < first ≤ last`.
    #[serde(deserialize_with = "crate::fixed_array::exactly")]
    pub f_number_range: [f64; 2],
}

/// Colour modes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum ColourMode {
    /// Every wavelength of the table.
    Spectral,
    /// One wavelength: the table's nearest to [`MONO_WAVELENGTH_NM`].
    Mono,
    /// The table wavelengths named in `wavelengths_nm`.
    Wavelengths,
}

/// Which wavelengths the scene renders.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SceneColour {
    /// The mode.
    pub mode: ColourMode,
    /// For `mode = "wavelengths"` only: the wavelengths kept, nm, distinct, in (300, 1000).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub wavelengths_nm: Option<Vec<f64>>,
}

/// The error budget of the exported asset, as RMS over the valid rays of each ghost, zone
/// and wavelength.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SceneBudget {
    /// Sensor position error, pixels of the output image (> 0).
    pub sensor_px: f64,
    /// τ error relative to the ghost's peak τ (> 0, ≤ 1).
    pub tau_relative: f64,
}

/// When a ghost is too faint to ship. Exactly one of `relative` and `absolute` is given.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SceneThreshold {
    /// The dropped ghosts' summed peak energy stays below this share of the brightest
    /// ghost's peak energy over the scene's angles, in [0, 1).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub relative: Option<f64>,
    /// The same in absolute energy: τ times entrance-plane area, mm² (≥ 0).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub absolute: Option<f64>,
    /// Most ghosts the asset keeps (≥ 1), the brightest first.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub max_ghosts: Option<u32>,
}

impl SceneFile {
    /// Smallest and largest incidence angle the scene can reach, degrees: `range_deg`, or
    /// `[0, field_of_view_deg / 2 + margin_deg]`.
    pub fn angle_range_deg(&self) -> [f64; 2] {
        match (self.angles.range_deg, self.angles.field_of_view_deg) {
            (Some(range), _) => range,
            (None, Some(fov)) => [0.0, 0.5 * fov + self.angles.margin_deg.unwrap_or(0.0)],
            (None, None) => [0.0, 0.0],
        }
    }

    /// Size of one output pixel on the sensor, mm: the sensor fills the image with square
    /// pixels and is cropped along the overflowing axis, so a pixel is the smaller of
    /// width / columns and height / rows.
    pub fn pixel_size_mm(&self) -> f64 {
        let [columns, rows] = self.camera.resolution;
        (self.camera.sensor_width_mm / columns.max(1) as f64)
            .min(self.camera.sensor_height_mm / rows.max(1) as f64)
    }

    /// The sensor budget in mm.
    pub fn sensor_budget_mm(&self) -> f64 {
        self.budget.sensor_px * self.pixel_size_mm()
    }

    /// Indices into `table_wavelengths_nm` the colour mode keeps, increasing; `Err` holds
    /// the first requested wavelength the table lacks (matched within 0.5 nm).
    pub fn kept_wavelengths(&self, table_wavelengths_nm: &[f32]) -> Result<Vec<usize>, f64> {
        let nearest = |wanted: f64| {
            table_wavelengths_nm
                .iter()
                .enumerate()
                .min_by(|a, b| {
                    (*a.1 as f64 - wanted)
                        .abs()
                        .total_cmp(&(*b.1 as f64 - wanted).abs())
                })
                .map(|(index, &w)| (index, (w as f64 - wanted).abs()))
        };
        let mut kept = match self.colour.mode {
            ColourMode::Spectral => (0..table_wavelengths_nm.len()).collect(),
            ColourMode::Mono => nearest(MONO_WAVELENGTH_NM)
                .map(|(index, _)| vec![index])
                .ok_or(MONO_WAVELENGTH_NM)?,
            ColourMode::Wavelengths => {
                let mut kept = Vec::new();
                for &wanted in self.colour.wavelengths_nm.as_deref().unwrap_or(&[]) {
                    match nearest(wanted) {
                        Some((index, distance)) if distance <= 0.5 => kept.push(index),
                        _ => return Err(wanted),
                    }
                }
                kept
            }
        };
        kept.sort_unstable();
        kept.dedup();
        Ok(kept)
    }
}
