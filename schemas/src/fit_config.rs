//! The fit configuration: every knob of training-data generation and of the greedy search,
//! as a TOML file (`flarefit fit LENS --config FIT.toml`). Absent keys take the defaults
//! below; the defaults beat the public reference implementation's (DESIGN.md, "Fitting").

use serde::{Deserialize, Serialize};

use crate::input_limits::MAX_SELECTION_SAMPLES_PER_GHOST;
use crate::located_error::{DocumentKind, LocatedError};
use crate::rule_violation::RuleViolation;
use crate::source_location::locate_field;

/// The value of `format` in a fit config file.
pub const FIT_CONFIG_FORMAT_NAME: &str = "flarefit-fit-config";

/// Incidence-angle zones: `count` zone centres spread evenly over `[min_deg, max_deg]`,
/// plus the centres that [`ZoneRefinementConfig`] adds where a ghost needs them.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct ZoneConfig {
    /// Smallest incidence angle, degrees.
    pub min_deg: f64,
    /// Largest incidence angle, degrees.
    pub max_deg: f64,
    /// Number of evenly spread zone centres (≥ 1; 1 puts the single zone at `min_deg`).
    pub count: usize,
    /// Zone centres added between the even ones.
    pub refine: ZoneRefinementConfig,
}

impl Default for ZoneConfig {
    fn default() -> Self {
        ZoneConfig {
            min_deg: 0.0,
            max_deg: 60.0,
            count: 241,
            refine: ZoneRefinementConfig::default(),
        }
    }
}

/// Most halvings of an interval between two even zone centres: the table format's
/// [`crate::coefficient_table::MAX_ZONE_GAP_HALVINGS`].
pub const MAX_ZONE_REFINEMENT_DEPTH: u32 = crate::coefficient_table::MAX_ZONE_GAP_HALVINGS;

/// Zone centres added where linear interpolation between two neighbouring centres misses
/// the tracer. The runtime blends two zones' outputs linearly in θ; where a ghost's rays
/// fan out fast as the light moves (heliar-tronnier's (4,0) leaving the sensor near 39°:
/// y_s −7.30, −15.81, −30.42 mm at 38.75°, 39.0°, 39.25° for one entrance point), that
/// blend is tens of pixels off halfway, however exact each zone's polynomials are. Before
/// fitting, each interval's midpoint error is traced for the brightest ghosts, and the
/// worst interval is halved until every interval is within `tolerance_px`, the budget of
/// added zones is spent, or intervals are `max_depth` halvings deep.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct ZoneRefinementConfig {
    /// Most zone centres added (0: the even centres only). Each costs every ghost one
    /// zone of table bytes and fit time (heliar-tronnier at the reference preset: 42 KB
    /// per ghost with 12, 47.7 KB with 48, 54.8 KB with 96; the quick preset's 96 take it
    /// from 0.5° to 1/32° zones where its (4,0) and (8,6) ghosts leave the sensor).
    /// The reference default is 96: held out, 48 → 96 took heliar-tronnier's worst bright
    /// max 3.3 → 1.7 px and between/centre ratio 3.5 → 1.9, double-gauss-angenieux's
    /// worst bright RMSE 0.115 → 0.082 px, and itoh-zoom@mid's worst validity 0.51 →
    /// 0.47 %; double-gauss met the 0.1 px tolerance everywhere with 93.
    pub max_added_zones: usize,
    /// Halve no interval whose traced midpoint error is at or below this, pixels at
    /// 1920 px across the sensor width (RMS over the interval's rays).
    pub tolerance_px: f64,
    /// Most halvings of one even interval (1..=[`MAX_ZONE_REFINEMENT_DEPTH`]).
    pub max_depth: u32,
    /// Rays per side of the grid traced over each interval's domain.
    pub rays_per_side: usize,
    /// The ghosts that may ask for a zone: the brightest ones carrying this share of the
    /// light the refinement's rays bring to the sensor, in (0, 1].
    pub energy_share: f64,
}

impl Default for ZoneRefinementConfig {
    fn default() -> Self {
        ZoneRefinementConfig {
            max_added_zones: 96,
            tolerance_px: 0.1,
            max_depth: 3,
            rays_per_side: 10,
            energy_share: 0.95,
        }
    }
}

impl ZoneConfig {
    /// The zone centre angles, degrees, increasing.
    pub fn centres_deg(&self) -> Vec<f64> {
        if self.count <= 1 {
            return vec![self.min_deg];
        }
        let step = (self.max_deg - self.min_deg) / (self.count - 1) as f64;
        (0..self.count)
            .map(|i| self.min_deg + step * i as f64)
            .collect()
    }

    /// Spacing between zone centres, degrees (0 for one zone).
    pub fn spacing_deg(&self) -> f64 {
        if self.count <= 1 {
            0.0
        } else {
            (self.max_deg - self.min_deg) / (self.count - 1) as f64
        }
    }
}

/// Weights w_r of the validity classes (DESIGN.md: w(r) = w_r if y_min ≤ y(r) ≤ y_max, else
/// `outside_range`), where [y_min, y_max] is the range of the output over the valid rays.
///
/// Measured on heliar-tronnier (21 zones, 48² grid, 8 terms): exterior 0.25 / outside 0.05
/// gave a median sensor RMSE of 0.16 px at 1920 px, 0.05 / 0.01 gave 0.12 px, and the
/// defaults 0.02 / 0 give 0.09 px while keeping clipped rays slightly constrained.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct ClassWeights {
    /// Valid rays whose grid neighbours are all valid.
    pub interior: f64,
    /// Valid rays next to an invalid one.
    pub boundary: f64,
    /// Clipped rays, fitted with their unclipped outputs.
    pub exterior: f64,
    /// Weight of an exterior ray whose output lies outside the valid rays' range.
    pub outside_range: f64,
}

impl Default for ClassWeights {
    fn default() -> Self {
        ClassWeights {
            interior: 1.0,
            boundary: 1.0,
            exterior: 0.02,
            outside_range: 0.0,
        }
    }
}

/// The refits of each squared rim ratio towards its rim after a zone's plain solve
/// (`fit/src/fitting/rim_crossing_reweighting.rs`): the training rays the fit puts on the
/// wrong side of 1 weigh `weight_factor` times more in each further solve.
///
/// Measured held out on double-gauss-angenieux at the reference preset (worst bright
/// validity on the sensor; 0.86 % with `passes = 0`): factor 4 0.79 %, 8 0.75 %, 16
/// 0.61 %, 64 0.41 %, 256 0.50 %. The rays near a rim are few against the interior ones the
/// ratio also fits, so only a large factor moves its crossing.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct RimRefitConfig {
    /// How much more a misclassified ray weighs in the next solve than in the last, ≥ 1.
    pub weight_factor: f64,
    /// Most refits per rim-ratio output, zone and wavelength (0: none).
    pub passes: usize,
    /// Below this share of a block's valid τ on the wrong side of one rim, the plain solve
    /// stands. Measured with factor 4 on canon-zoom@long: refitting every block with any
    /// misclassified ray (0) cost its zone solves 23 % more than no refit, 1e-3 16 %, for
    /// the same held-out figures.
    pub min_misclassified_share: f64,
}

impl Default for RimRefitConfig {
    fn default() -> Self {
        RimRefitConfig {
            weight_factor: 64.0,
            passes: 2,
            min_misclassified_share: 1e-3,
        }
    }
}

/// The greedy search.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct SearchConfig {
    /// Most terms per output, except the sensor position and `rho_sq_rest` (see
    /// `max_sensor_terms` and `max_rest_rim_terms`).
    pub max_terms: usize,
    /// Most terms of each sensor-position output (`x_s`, `y_s`): they decide where a ghost
    /// is drawn, in pixels, and a strongly aberrated ghost needs more of them than the other
    /// outputs do. heliar-tronnier's (4,0) at the reference preset, held out below 21°:
    /// 0.38 px RMSE with 12 terms, 0.05–0.10 px with 20 (its sensor outputs use all 20);
    /// over all its angles 0.207 px with 20, 0.146 px with 24 and 0.138 px with 26 (0.163 →
    /// 0.074 → 0.059 px at zone centres), once its coefficients were stored at their own
    /// step (table format 5). 26 keeps a ghost's worst case at 6 × 12 + 2 × 26 + 20 = 144
    /// distinct monomials, the GPU runtime's 144; ghosts that meet the stop error earlier
    /// stop earlier.
    pub max_sensor_terms: usize,
    /// Sensor-position sets up to this many terms are kept as the search gives them; a
    /// larger one (up to `max_sensor_terms`, searched only when the search used all of
    /// these) is kept only where it also fits better off its training rays: fitted on half
    /// of each selection block's grid (a checkerboard), its error on the other half must be
    /// lower in RMS and no higher at its worst ray (`fitting/held_out_term_check.rs`).
    /// Without the check, 24 terms took double-gauss-angenieux's (14,13) from 0.51 to
    /// 3.4 px held-out max (condition 6e6 → 1.7e8) while they took heliar-tronnier's (4,0)
    /// from 0.207 to 0.146 px RMSE (0.138 with 26). Values at or above `max_sensor_terms` turn the check
    /// off.
    pub sensor_terms_before_held_out_check: usize,
    /// Most terms of `rho_sq_rest`, the largest squared ratio over the rims without an
    /// output of their own: a maximum over many rims, kinked where the binding rim changes,
    /// it takes more terms than one rim's ratio does to keep ρ on the right side of 1.
    /// double-gauss-angenieux at the reference preset, held out: the share of energy in
    /// bright ghosts within 0.5 % validity went from 55.5 % with 12 terms to 93.9 % with 20
    /// (where it used all 20).
    pub max_rest_rim_terms: usize,
    /// Largest exponent of any input in any term.
    pub max_exponent: u8,
    /// Stop when every system's weighted RMSE of an output is at or below this, in the
    /// output's units, in the order of [`crate::coefficient_table::OUTPUT_NAMES`]: stop
    /// positions in stop semi-apertures, sensor positions in mm, τ relative to the ghost's
    /// peak τ, ρ absolute; the sixth value (ρ) serves every squared rim-ratio output
    /// (`rho_sq_1`, `rho_sq_2`, `rho_sq_rest`) doubled, since δ(ρ²) = 2ρ δρ at the rim. The
    /// defaults are what the product needs: 0.1 % of the iris,
    /// 1.5 µm on the sensor (0.08 px of a 36 mm sensor at 1920 px), τ within 0.5 %, ρ to
    /// 2e-3 in the band around ρ = 1 where it decides which rays are drawn (a band of δρ at
    /// the rim of a disk holds about 2 δρ of its light: 1e-2 lost or added 2.7 % of heliar
    /// (3,0)'s light held out, 2e-3 1.0 %).
    #[serde(deserialize_with = "crate::fixed_array::exactly")]
    pub stop_rmse: [f64; 6],
    /// A move is accepted only when it lowers Ω by at least this fraction.
    pub accept_margin: f64,
    /// How many zones (evenly spread) choose the monomials; all zones get coefficients.
    pub selection_zones: usize,
    /// Samples per zone used while choosing monomials (a fixed subsample of the grid).
    pub selection_samples: usize,
    /// Use the mirror symmetry of the lens: x outputs odd in x_p, the others even.
    pub use_symmetry: bool,
}

impl SearchConfig {
    /// Most terms of output `output` (storage index into
    /// [`crate::coefficient_table::OUTPUT_NAMES`]): [`SearchConfig::max_sensor_terms`] for
    /// `x_s` and `y_s`, [`SearchConfig::max_rest_rim_terms`] for `rho_sq_rest`,
    /// [`SearchConfig::max_terms`] for every other output.
    pub fn max_terms_of(&self, output: usize) -> usize {
        use crate::coefficient_table::Output;
        match Output::ALL.get(output) {
            Some(Output::SensorX | Output::SensorY) => self.max_sensor_terms,
            Some(Output::RimRatioRest) => self.max_rest_rim_terms,
            _ => self.max_terms,
        }
    }

    /// The stop error of output `output` (storage index into
    /// [`crate::coefficient_table::OUTPUT_NAMES`]), in its units: every squared rim ratio
    /// takes twice ρ's value (the sixth of [`SearchConfig::stop_rmse`]), an error of δρ at
    /// ρ = 1 being 2 δρ in ρ².
    pub fn stop_rmse_of(&self, output: usize) -> f64 {
        let first_rim = crate::coefficient_table::FIRST_RIM_RATIO_OUTPUT;
        if output >= first_rim {
            2.0 * self.stop_rmse[first_rim]
        } else {
            self.stop_rmse[output]
        }
    }
}

impl Default for SearchConfig {
    fn default() -> Self {
        SearchConfig {
            max_terms: 12,
            max_sensor_terms: 26,
            sensor_terms_before_held_out_check: 20,
            max_rest_rim_terms: 20,
            max_exponent: 5,
            stop_rmse: [1e-3, 1e-3, 1.5e-3, 1.5e-3, 5e-3, 2e-3],
            accept_margin: 1e-3,
            selection_zones: 13,
            selection_samples: 1600,
            use_symmetry: true,
        }
    }
}

/// The whole fit configuration.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct FitConfig {
    /// Always [`FIT_CONFIG_FORMAT_NAME`].
    pub format: String,
    /// Format version, 1.
    pub format_version: u32,
    /// Incidence-angle zones.
    pub zones: ZoneConfig,
    /// Wavelengths, nm.
    pub wavelengths_nm: Vec<f64>,
    /// Samples per side of the entrance-plane grid of each zone.
    pub grid: usize,
    /// Probe samples per side when bounding the sampling domain.
    pub probe_grid: usize,
    /// Include ghosts with reflections on both sides of the stop.
    pub all_pairs: bool,
    /// Class weights.
    pub weights: ClassWeights,
    /// The rim ratios' refits towards their rims.
    pub rim_refit: RimRefitConfig,
    /// The greedy search.
    pub search: SearchConfig,
    /// Seed of every random choice (subsampling); same seed, same bytes.
    pub seed: u64,
}

impl Default for FitConfig {
    fn default() -> Self {
        FitConfig {
            format: FIT_CONFIG_FORMAT_NAME.to_string(),
            format_version: 1,
            zones: ZoneConfig::default(),
            wavelengths_nm: vec![475.0, 550.0, 650.0],
            grid: 80,
            probe_grid: 48,
            all_pairs: false,
            weights: ClassWeights::default(),
            rim_refit: RimRefitConfig::default(),
            search: SearchConfig::default(),
            seed: 1,
        }
    }
}

/// Lays `overlay` over `base`: tables merge key by key at every depth, any other value
/// replaces `base`'s.
fn overlay_table(base: &mut toml::Table, overlay: toml::Table) {
    for (key, value) in overlay {
        match (base.get_mut(&key), value) {
            (Some(toml::Value::Table(inner)), toml::Value::Table(over)) => {
                overlay_table(inner, over)
            }
            (_, value) => {
                base.insert(key, value);
            }
        }
    }
}

/// A bad fit config: a [`LocatedError`] of kind [`DocumentKind::FitConfig`].
pub type FitConfigError = LocatedError;

impl FitConfig {
    /// The quick preset of `flarefit fit` with no arguments: under two minutes on 2 cores.
    pub fn quick_preset() -> FitConfig {
        FitConfig {
            zones: ZoneConfig {
                min_deg: 0.0,
                max_deg: 40.0,
                count: 81,
                refine: ZoneRefinementConfig {
                    // heliar-tronnier, held out: 64 left (4,0) at 1.40 px p99, 96 take it to
                    // 0.98 px, within the quick preset's 1 px (35.9 against 31.2 KB per ghost).
                    max_added_zones: 96,
                    max_depth: 4,
                    ..ZoneRefinementConfig::default()
                },
            },
            grid: 48,
            probe_grid: 32,
            search: SearchConfig {
                selection_zones: 7,
                selection_samples: 1200,
                ..SearchConfig::default()
            },
            ..FitConfig::default()
        }
    }

    /// Parses and validates a config held in `source`; absent keys take the reference
    /// defaults ([`FitConfig::default`]).
    pub fn from_toml_str(source: &str, file: &str) -> Result<FitConfig, FitConfigError> {
        FitConfig::from_toml_str_over(source, file, &FitConfig::default())
    }

    /// Parses and validates a config held in `source` laid over `base`: every key the
    /// file sets replaces `base`'s, at any depth (a `[zones.refine]` table that sets one
    /// key keeps `base`'s other zone and refinement keys), and absent keys keep `base`'s.
    pub fn from_toml_str_over(
        source: &str,
        file: &str,
        base: &FitConfig,
    ) -> Result<FitConfig, FitConfigError> {
        let syntax_error = |e: toml::de::Error| LocatedError {
            kind: DocumentKind::FitConfig,
            file: file.to_string(),
            line: e
                .span()
                .map(|s| crate::source_location::line_column_of_offset(source, s.start).line),
            field: "(syntax)".to_string(),
            value: String::new(),
            problem: e.message().trim().to_string(),
        };
        // The file alone first: unknown keys and wrong types are reported at their line.
        toml::from_str::<FitConfig>(source).map_err(syntax_error)?;
        let overlay: toml::Table = toml::from_str(source).map_err(syntax_error)?;
        let mut merged = toml::Table::try_from(base).map_err(|e| LocatedError {
            kind: DocumentKind::FitConfig,
            file: file.to_string(),
            line: None,
            field: "(base config)".to_string(),
            value: String::new(),
            problem: e.to_string(),
        })?;
        overlay_table(&mut merged, overlay);
        let config: FitConfig = toml::Value::Table(merged)
            .try_into()
            .map_err(syntax_error)?;
        config.validate().map_err(|v| LocatedError {
            kind: DocumentKind::FitConfig,
            file: file.to_string(),
            line: locate_field(source, &v.field).map(|l| l.line),
            field: v.field,
            value: v.value,
            problem: v.problem,
        })?;
        Ok(config)
    }

    /// Reads (a regular file of at most [`crate::input_limits::MAX_TEXT_FILE_BYTES`]),
    /// parses and validates the config file at `path`.
    pub fn load(path: &std::path::Path) -> Result<FitConfig, FitConfigError> {
        FitConfig::load_over(path, &FitConfig::default())
    }

    /// [`FitConfig::load`] with absent keys taken from `base` (a preset), as
    /// [`FitConfig::from_toml_str_over`] lays them.
    pub fn load_over(
        path: &std::path::Path,
        base: &FitConfig,
    ) -> Result<FitConfig, FitConfigError> {
        let file = path.display().to_string();
        let source =
            crate::validated_toml::read_toml_source(path).map_err(|problem| LocatedError {
                kind: DocumentKind::FitConfig,
                file: file.clone(),
                line: None,
                field: "(file)".to_string(),
                value: String::new(),
                problem: problem.problem,
            })?;
        FitConfig::from_toml_str_over(&source, &file, base)
    }

    /// The config as TOML (what the table records, and what the content hash covers).
    pub fn to_toml_string(&self) -> String {
        toml::to_string(self).unwrap_or_default()
    }

    /// Checks every rule.
    pub fn validate(&self) -> Result<(), RuleViolation> {
        let finite_positive = |field: &str, v: f64| {
            if v.is_finite() && v > 0.0 {
                Ok(())
            } else {
                Err(RuleViolation::new(
                    field,
                    v,
                    "must be a finite number greater than 0",
                ))
            }
        };
        let finite_non_negative = |field: &str, v: f64| {
            if v.is_finite() && v >= 0.0 {
                Ok(())
            } else {
                Err(RuleViolation::new(field, v, "must be a finite number ≥ 0"))
            }
        };
        if self.format != FIT_CONFIG_FORMAT_NAME {
            return Err(RuleViolation::new(
                "format",
                format!("{:?}", self.format),
                format!("must be \"{FIT_CONFIG_FORMAT_NAME}\""),
            ));
        }
        if self.format_version != 1 {
            return Err(RuleViolation::new(
                "format_version",
                self.format_version,
                "this flarefit reads fit config version 1",
            ));
        }
        let z = &self.zones;
        if !(z.min_deg.is_finite()
            && z.max_deg.is_finite()
            && z.min_deg >= 0.0
            && z.max_deg < 90.0
            && z.min_deg <= z.max_deg)
        {
            return Err(RuleViolation::new(
                "zones.max_deg",
                z.max_deg,
                format!(
                    "zones need 0 ≤ min_deg ≤ max_deg < 90 (min_deg = {})",
                    z.min_deg
                ),
            ));
        }
        if z.count == 0 || z.count > 10_000 || (z.count > 1 && z.min_deg == z.max_deg) {
            return Err(RuleViolation::new(
                "zones.count",
                z.count,
                "must be 1..=10000, and > 1 only for a non-empty angle range",
            ));
        }
        let r = &z.refine;
        if r.max_added_zones > 1_000 {
            return Err(RuleViolation::new(
                "zones.refine.max_added_zones",
                r.max_added_zones,
                "must be at most 1000",
            ));
        }
        if !(1..=MAX_ZONE_REFINEMENT_DEPTH).contains(&r.max_depth) {
            return Err(RuleViolation::new(
                "zones.refine.max_depth",
                r.max_depth,
                format!("must be 1..={MAX_ZONE_REFINEMENT_DEPTH}"),
            ));
        }
        if !(2..=64).contains(&r.rays_per_side) {
            return Err(RuleViolation::new(
                "zones.refine.rays_per_side",
                r.rays_per_side,
                "must be 2..=64",
            ));
        }
        if !(r.tolerance_px.is_finite() && r.tolerance_px > 0.0) {
            return Err(RuleViolation::new(
                "zones.refine.tolerance_px",
                r.tolerance_px,
                "must be a finite number > 0",
            ));
        }
        if !(r.energy_share.is_finite() && r.energy_share > 0.0 && r.energy_share <= 1.0) {
            return Err(RuleViolation::new(
                "zones.refine.energy_share",
                r.energy_share,
                "must be in (0, 1]",
            ));
        }
        if self.wavelengths_nm.is_empty() || self.wavelengths_nm.len() > 64 {
            return Err(RuleViolation::new(
                "wavelengths_nm",
                self.wavelengths_nm.len(),
                "give 1 to 64 wavelengths",
            ));
        }
        for (i, w) in self.wavelengths_nm.iter().enumerate() {
            if !(w.is_finite() && (200.0..=2000.0).contains(w)) {
                return Err(RuleViolation::new(
                    format!("wavelengths_nm[{i}]"),
                    w,
                    "must be between 200 and 2000 nm",
                ));
            }
            let stored = *w as f32;
            if let Some(first) = self.wavelengths_nm[..i]
                .iter()
                .position(|earlier| *earlier as f32 == stored)
            {
                return Err(RuleViolation::new(
                    format!("wavelengths_nm[{i}]"),
                    w,
                    format!("repeats wavelengths_nm[{first}]; give each wavelength once"),
                ));
            }
        }
        if !(4..=1024).contains(&self.grid) {
            return Err(RuleViolation::new(
                "grid",
                self.grid,
                "samples per side must be 4..=1024",
            ));
        }
        if !(8..=1024).contains(&self.probe_grid) {
            return Err(RuleViolation::new(
                "probe_grid",
                self.probe_grid,
                "probe samples per side must be 8..=1024",
            ));
        }
        finite_non_negative("weights.interior", self.weights.interior)?;
        finite_non_negative("weights.boundary", self.weights.boundary)?;
        finite_non_negative("weights.exterior", self.weights.exterior)?;
        finite_non_negative("weights.outside_range", self.weights.outside_range)?;
        if self.weights.interior + self.weights.boundary == 0.0 {
            return Err(RuleViolation::new(
                "weights.interior",
                0,
                "valid rays need a weight above 0",
            ));
        }
        let rim = &self.rim_refit;
        if !(rim.weight_factor.is_finite() && (1.0..=1e6).contains(&rim.weight_factor)) {
            return Err(RuleViolation::new(
                "rim_refit.weight_factor",
                rim.weight_factor,
                "must be a finite number in 1..=1e6",
            ));
        }
        if rim.passes > 8 {
            return Err(RuleViolation::new(
                "rim_refit.passes",
                rim.passes,
                "must be at most 8",
            ));
        }
        if !(0.0..=1.0).contains(&rim.min_misclassified_share) {
            return Err(RuleViolation::new(
                "rim_refit.min_misclassified_share",
                rim.min_misclassified_share,
                "must be a share in 0..=1",
            ));
        }
        let s = &self.search;
        if !(1..=64).contains(&s.max_terms) {
            return Err(RuleViolation::new(
                "search.max_terms",
                s.max_terms,
                "must be 1..=64",
            ));
        }
        if !(1..=64).contains(&s.max_sensor_terms) {
            return Err(RuleViolation::new(
                "search.max_sensor_terms",
                s.max_sensor_terms,
                "must be 1..=64",
            ));
        }
        if !(1..=64).contains(&s.sensor_terms_before_held_out_check) {
            return Err(RuleViolation::new(
                "search.sensor_terms_before_held_out_check",
                s.sensor_terms_before_held_out_check,
                "must be 1..=64",
            ));
        }
        if !(1..=64).contains(&s.max_rest_rim_terms) {
            return Err(RuleViolation::new(
                "search.max_rest_rim_terms",
                s.max_rest_rim_terms,
                "must be 1..=64",
            ));
        }
        if !(1..=15).contains(&s.max_exponent) {
            return Err(RuleViolation::new(
                "search.max_exponent",
                s.max_exponent,
                "must be 1..=15",
            ));
        }
        for (i, v) in s.stop_rmse.iter().enumerate() {
            finite_non_negative(&format!("search.stop_rmse[{i}]"), *v)?;
        }
        finite_non_negative("search.accept_margin", s.accept_margin)?;
        if s.selection_zones == 0 {
            return Err(RuleViolation::new(
                "search.selection_zones",
                0,
                "must be at least 1",
            ));
        }
        let selection_samples = (s.selection_zones.min(z.count) as u128)
            * (self.wavelengths_nm.len() as u128)
            * (self.grid as u128)
            * (self.grid as u128);
        if selection_samples > MAX_SELECTION_SAMPLES_PER_GHOST as u128 {
            return Err(RuleViolation::new(
                "search.selection_zones",
                s.selection_zones,
                format!(
                    "selection zones × wavelengths × grid² = {selection_samples} training samples per ghost, more than the limit of {MAX_SELECTION_SAMPLES_PER_GHOST}"
                ),
            ));
        }
        if s.selection_samples < 16 {
            return Err(RuleViolation::new(
                "search.selection_samples",
                s.selection_samples,
                "must be at least 16",
            ));
        }
        finite_positive("zones.spacing", z.spacing_deg().max(f64::MIN_POSITIVE))?;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn defaults_validate_and_round_trip() {
        let config = FitConfig::default();
        config.validate().unwrap();
        FitConfig::quick_preset().validate().unwrap();
        let text = config.to_toml_string();
        assert_eq!(FitConfig::from_toml_str(&text, "x").unwrap(), config);
        assert_eq!(config.zones.centres_deg().len(), 241);
        assert!((config.zones.spacing_deg() - 0.25).abs() < 1e-12);
    }

    fn check_error(source: &str, field: &str, line: usize) {
        let error = FitConfig::from_toml_str(source, "fit.toml").unwrap_err();
        assert_eq!(error.field, field, "{error}");
        assert_eq!(error.line, Some(line), "{error}");
        assert!(error.to_string().starts_with("fit config `fit.toml`"));
    }

    #[test]
    fn bad_values_name_their_field_and_line() {
        check_error("grid = 2\n", "grid", 1);
        check_error("seed = 3\n[search]\nmax_terms = 0\n", "search.max_terms", 3);
        check_error(
            "[search]\nmax_sensor_terms = 65\n",
            "search.max_sensor_terms",
            2,
        );
        check_error(
            "[search]\nsensor_terms_before_held_out_check = 0\n",
            "search.sensor_terms_before_held_out_check",
            2,
        );
        check_error(
            "\n[search]\nmax_rest_rim_terms = 0\n",
            "search.max_rest_rim_terms",
            3,
        );
        check_error("wavelengths_nm = [550.0, nan]\n", "wavelengths_nm[1]", 1);
        check_error(
            "[zones]\nmin_deg = 10.0\nmax_deg = 5.0\n",
            "zones.max_deg",
            3,
        );
        check_error("[weights]\nexterior = -1.0\n", "weights.exterior", 2);
        check_error(
            "[rim_refit]\nweight_factor = 0.5\n",
            "rim_refit.weight_factor",
            2,
        );
        check_error("[rim_refit]\npasses = 9\n", "rim_refit.passes", 2);
        check_error(
            "[rim_refit]\nmin_misclassified_share = nan\n",
            "rim_refit.min_misclassified_share",
            2,
        );
        check_error(
            "[zones.refine]\nmax_depth = 5\n",
            "zones.refine.max_depth",
            2,
        );
        check_error(
            "[zones]\ncount = 9\n[zones.refine]\nrays_per_side = 1\n",
            "zones.refine.rays_per_side",
            4,
        );
        check_error(
            "[zones.refine]\ntolerance_px = 0.0\n",
            "zones.refine.tolerance_px",
            2,
        );
        check_error(
            "[zones.refine]\nenergy_share = 1.5\n",
            "zones.refine.energy_share",
            2,
        );
        let error = FitConfig::from_toml_str("[search]\nmax_term = 3\n", "fit.toml").unwrap_err();
        assert_eq!(error.line, Some(2), "{error}");
    }

    #[test]
    fn stop_rmse_takes_exactly_six_values() {
        let error = FitConfig::from_toml_str(
            "[search]\nstop_rmse = [1e-3, 1e-3, 1.5e-3, 1.5e-3, 5e-3, 1e-2, 1.0, 2.0]\n",
            "fit.toml",
        )
        .unwrap_err();
        assert_eq!(error.line, Some(2), "{error}");
        assert!(
            error
                .problem
                .contains("expected an array of 6 values, found 8"),
            "{error}"
        );
    }

    #[test]
    fn repeated_wavelengths_are_refused() {
        check_error(
            "wavelengths_nm = [475.0, 550.0, 550.0]\n",
            "wavelengths_nm[2]",
            1,
        );
        let error =
            FitConfig::from_toml_str("wavelengths_nm = [550.0, 550.0]\n", "fit.toml").unwrap_err();
        assert!(
            error.problem.contains("repeats wavelengths_nm[0]"),
            "{error}"
        );
    }

    #[test]
    fn training_samples_per_ghost_are_bounded() {
        let mut config = FitConfig::default();
        config.grid = 1024;
        config.wavelengths_nm = (0..64).map(|i| 400.0 + 5.0 * i as f64).collect();
        let violation = config.validate().unwrap_err();
        assert_eq!(violation.field, "search.selection_zones", "{violation:?}");
        assert!(
            violation.problem.contains("more than the limit"),
            "{violation:?}"
        );
    }

    #[test]
    fn config_errors_print_short_numbers_on_one_line() {
        let error = FitConfig::from_toml_str("[zones]\nmax_deg = 1e300\n", "fit.toml").unwrap_err();
        let text = error.to_string();
        assert!(text.contains("= 1e300"), "{text}");
        assert!(!text.contains('\n'), "{text}");
    }

    /// A file laid over the quick preset keeps the preset's keys it does not set, at every
    /// depth, and its own errors still name their line.
    #[test]
    fn a_file_over_a_preset_replaces_only_the_keys_it_sets() {
        let quick = FitConfig::quick_preset();
        let source = "[zones.refine]\nmax_added_zones = 7\n[search]\nmax_terms = 9\n";
        let config = FitConfig::from_toml_str_over(source, "fit.toml", &quick).unwrap();
        assert_eq!(config.zones.refine.max_added_zones, 7);
        assert_eq!(config.search.max_terms, 9);
        assert_eq!(
            (
                config.zones.count,
                config.zones.max_deg,
                config.zones.refine.max_depth
            ),
            (
                quick.zones.count,
                quick.zones.max_deg,
                quick.zones.refine.max_depth
            )
        );
        assert_eq!(
            (
                config.grid,
                config.probe_grid,
                config.search.selection_zones
            ),
            (quick.grid, quick.probe_grid, quick.search.selection_zones)
        );
        assert_ne!(config.zones.count, FitConfig::default().zones.count);
        let over_defaults = FitConfig::from_toml_str(source, "fit.toml").unwrap();
        assert_eq!(over_defaults.zones.count, FitConfig::default().zones.count);
        let unknown =
            FitConfig::from_toml_str_over("seed = 1\n[zones]\ncolour = 2\n", "fit.toml", &quick)
                .unwrap_err();
        assert_eq!(unknown.line, Some(3), "{unknown}");
        let bad =
            FitConfig::from_toml_str_over("\n[zones.refine]\nmax_depth = 9\n", "fit.toml", &quick)
                .unwrap_err();
        assert_eq!(bad.field, "zones.refine.max_depth", "{bad}");
        assert_eq!(bad.line, Some(3), "{bad}");
    }
}
