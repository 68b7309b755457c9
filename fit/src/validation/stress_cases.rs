//! The stress suite of `flarefit validate --stress`: stiff and extreme cases, each with the
//! behaviour that is right for it, a measured value, a bound, and a verdict. A case that
//! misses its bound is flagged with its reason, never hidden. No case may put NaN or ∞ in a
//! table, a predicted ray grid or an image: that is checked in every case that makes one.
//!
//! The cases (ARCHITECTURE.md lists them with their bounds):
//! - `extreme_angles`: lights at the last zone, past it and near grazing (89.5°). Right
//!   behaviour: the runtime clamps θ to the fitted range and reports it; ray grids and
//!   images stay finite; the tracer reports grazing rays as missed or clipped.
//! - `aperture_edges`: rays at ρ ≈ 1 and at the stop edge. Right behaviour: where the
//!   runtime's validity (ρ̂ ≤ 1, |a| ≤ 1) disagrees with the tracer, the ray is near an
//!   edge: at least 90 % of disagreements have a traced aperture ratio in [0.9, 1.1].
//! - `total_internal_reflection`: fisheye-nikon10-5 from 0° to 89°, plain path and its
//!   brightest ghosts. Right behaviour: TIR is a status, outputs stay finite or absent.
//! - `caustic`: the ghost of heliar-tronnier with the smallest on-axis spot. Right
//!   behaviour: degenerate quads are clamped (counted), the image is finite and holds no
//!   more flux than enters its domain times its peak τ (1 % slack).
//! - `focal_length_extremes`: fisheye-nikon10-5 and kreitzer-tele, brightest 2 ghosts.
//!   Bound: finite table; held-out p99 sensor error ≤ 2 px at 1920×1080.
//! - `curvature_extremes`: a synthetic lens with a near-flat, a very strong and a nearly
//!   index-matched cemented surface (R ≈ 4·10⁻⁹). Bound: finite table; p99 sensor error
//!   ≤ 2 px and p99 relative τ error ≤ 5 % for every ghost.
//! - `f32_high_exponents`: a heliar table with every exponent of (1 − r_p) raised by 10
//!   and coefficients scaled by ±10³. Bound: every |f32 − f64| within the runtime's a-priori
//!   bound (`precision_bound`), all finite.
//! - `few_valid_samples`: heliar over 0–60° (the ghosts fade out). Bound: every zone with
//!   under half valid samples is flagged, every empty zone copies a neighbour, predicted
//!   grids at every zone centre are finite.
//! - `lens_file_edges`: a stop larger than its neighbours, and a zero-thickness gap.
//!   Right behaviour: accepted (both are legal prescriptions) and traced and fitted with
//!   finite values.
//! - `sag_crossings`: every library lens checked for surfaces whose sags cross inside the
//!   clear aperture; each lens found is flagged with the interfaces and depth.

use anyhow::Result;
use flarefit_lenses::collimated_beam::beam_ray;
use flarefit_lenses::library::library_names;
use flarefit_lenses::{Ghost, PreparedPath, RayPath, RayStatus};
use flarefit_runtime::coefficient_interpolation::interpolate_domain;
use flarefit_runtime::monomial_evaluation::EvaluationScratch;
use flarefit_runtime::precision_bound::f32_error_bound;
use flarefit_runtime::zone_blend_evaluation::{evaluate_zone_blend, zone_terms, ZoneTerm};
use flarefit_runtime::{
    evaluate_ray_grids, rasterize_ray_grids, FlareTable, GhostStructure, HdrImage,
    InterpolationMode, Light, PreparedLight, RasterMethod, RenderSettings, SpectralWeights,
};
use flarefit_schemas::coefficient_table::{CoefficientTable, SamplingDomain, ZoneFlag};
use indicatif::ProgressBar;
use serde::Serialize;

use super::finite_checks::{grid_non_finite, image_non_finite, table_non_finite, trace_non_finite};
use super::ghost_subset_fit::fit_ghost_subset;
use super::held_out_error::{measure_held_out_error, HeldOutOptions};
use super::held_out_sampling::{held_out_angles_deg, jittered_pupil_samples};
use super::sag_crossing::find_sag_crossings;
use super::stress_fixtures::{
    brightest_ghosts, lens_from_toml, stress_fit_config, CURVATURE_EXTREMES_LENS,
};
use super::validity_agreement::predicted_valid;
use crate::lens_argument::{resolve_lens_argument, ResolvedLens};
use crate::rendering::{render_on_cpu, traced_ray_grid, FittedTableSource, RayGridSource};
use crate::training::sample_classification::aperture_ratio;
use crate::training::GhostTracer;

/// What one case found.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct StressOutcome {
    /// The case.
    pub name: String,
    /// The right behaviour.
    pub expected: String,
    /// What was measured.
    pub measured: String,
    /// The bound it is held to.
    pub bound: String,
    /// Met the bound (and no non-finite value).
    pub passed: bool,
    /// Why it is flagged, when it did not pass.
    pub flag_reason: Option<String>,
    /// Non-finite values found in tables, predicted grids and images (must be 0).
    pub non_finite_values: usize,
}

impl StressOutcome {
    fn new(
        name: &str,
        expected: &str,
        measured: String,
        bound: &str,
        met: bool,
        non_finite_values: usize,
        reason: impl FnOnce() -> String,
    ) -> StressOutcome {
        let passed = met && non_finite_values == 0;
        StressOutcome {
            name: name.into(),
            expected: expected.into(),
            measured,
            bound: bound.into(),
            passed,
            flag_reason: (!passed).then(|| {
                if non_finite_values > 0 {
                    format!("{non_finite_values} non-finite values; {}", reason())
                } else {
                    reason()
                }
            }),
            non_finite_values,
        }
    }
}

/// The names of the cases, in suite order.
pub const STRESS_CASES: [&str; 10] = [
    "extreme_angles",
    "aperture_edges",
    "total_internal_reflection",
    "caustic",
    "focal_length_extremes",
    "curvature_extremes",
    "f32_high_exponents",
    "few_valid_samples",
    "lens_file_edges",
    "sag_crossings",
];

/// Runs the cases named in `only` (every case when empty), ticking `progress`.
pub fn run_stress_suite(only: &[String], progress: &ProgressBar) -> Result<Vec<StressOutcome>> {
    let chosen: Vec<&str> = STRESS_CASES
        .iter()
        .copied()
        .filter(|c| only.is_empty() || only.iter().any(|o| o == c))
        .collect();
    if let Some(unknown) = only.iter().find(|o| !STRESS_CASES.contains(&o.as_str())) {
        anyhow::bail!(
            "--stress-case `{unknown}`: not a case; the cases are {}",
            STRESS_CASES.join(", ")
        );
    }
    progress.set_length(chosen.len() as u64);
    let heliar = resolve_lens_argument("heliar-tronnier")?;
    let needs_heliar_table = chosen.iter().any(|c| {
        matches!(
            *c,
            "extreme_angles" | "aperture_edges" | "f32_high_exponents"
        )
    });
    let heliar_table = if needs_heliar_table {
        Some(fit_ghost_subset(
            &heliar,
            &brightest_ghosts(&heliar.system, 3),
            &stress_fit_config(30.0, 4),
        )?)
    } else {
        None
    };
    let mut outcomes = Vec::new();
    for case in chosen {
        progress.set_message(case.to_string());
        let table = heliar_table.as_ref();
        let outcome = match (case, table) {
            ("extreme_angles", Some(t)) => vec![extreme_angles(&heliar, t)?],
            ("aperture_edges", Some(t)) => vec![aperture_edges(&heliar, t)?],
            ("total_internal_reflection", _) => vec![total_internal_reflection()?],
            ("caustic", _) => vec![caustic(&heliar)?],
            ("focal_length_extremes", _) => focal_length_extremes()?,
            ("curvature_extremes", _) => vec![curvature_extremes()?],
            ("f32_high_exponents", Some(t)) => vec![f32_high_exponents(t)?],
            ("few_valid_samples", _) => vec![few_valid_samples(&heliar)?],
            ("lens_file_edges", _) => lens_file_edges()?,
            ("sag_crossings", _) => sag_crossings()?,
            _ => Vec::new(),
        };
        outcomes.extend(outcome);
        progress.inc(1);
    }
    progress.finish_and_clear();
    Ok(outcomes)
}

/// Pixel errors of the suite are at this resolution.
const STRESS_RESOLUTION: [u32; 2] = [1920, 1080];

fn held_out(table: &CoefficientTable) -> HeldOutOptions {
    HeldOutOptions {
        angles_deg: held_out_angles_deg(&table.header.zone_angles_deg, 2, 11),
        pupil_samples_per_axis: 12,
        seed: 11,
        resolution: STRESS_RESOLUTION,
    }
}

/// Lights at and past the fitted range.
pub fn extreme_angles(lens: &ResolvedLens, table: &CoefficientTable) -> Result<StressOutcome> {
    let flare = FlareTable::new(table.clone())?;
    let last = table.header.zone_range_deg[1] as f64;
    let angles = [last, last + 15.0, 75.0, 89.5];
    let source = FittedTableSource::new(flare.clone());
    let settings = RenderSettings::new(160, 90, source.sensor_mm());
    let (mut non_finite, mut clamps_missing) = (0, 0);
    for &angle in &angles {
        let light = Light::white(angle, 20.0, 1.0);
        let prepared = PreparedLight::new(
            &light,
            &table.header.zone_angles_deg,
            InterpolationMode::Linear,
        )?;
        if angle > last + 1e-3 && prepared.clamp.is_none() {
            clamps_missing += 1;
        }
        let lights = std::slice::from_ref(&prepared);
        non_finite += grid_non_finite(&evaluate_ray_grids::<f32>(&flare, lights, 16)?);
        non_finite += grid_non_finite(&evaluate_ray_grids::<f64>(&flare, lights, 16)?);
        let frame = render_on_cpu(
            &source,
            &light,
            InterpolationMode::Linear,
            16,
            &settings,
            &RasterMethod::PerGhost,
        )?;
        non_finite += image_non_finite(&frame.image);
    }
    let grazing_bad = grazing_traces_non_finite(lens, 89.5);
    let mut options = held_out(table);
    options.angles_deg = vec![last, last + 15.0];
    let errors = measure_held_out_error(&lens.system, table, &options)?;
    let p99 = |i: usize| {
        let worst = errors
            .iter()
            .map(|e| e.per_angle[i].1.p99)
            .fold(0.0, f64::max);
        let rays: usize = errors.iter().map(|e| e.per_angle[i].1.samples).sum();
        format!("{worst:.3} px over {rays} rays")
    };
    Ok(StressOutcome::new(
        "extreme_angles",
        "θ past the fitted range is clamped to it and reported (never extrapolated); grids and images finite; grazing rays reported missed/clipped",
        format!("clamp missing for {clamps_missing} of 3 lights past {last:.1}°; p99 sensor error at {last:.1}°: {}, at {:.1}° (clamped prediction): {}; {grazing_bad} non-finite traced outputs at 89.5°", p99(0), last + 15.0, p99(1)),
        "every light past the range clamped and reported; 0 non-finite values",
        clamps_missing == 0 && grazing_bad == 0,
        non_finite,
        || format!("{clamps_missing} lights past the range were not clamped, {grazing_bad} non-finite traced outputs"),
    ))
}

fn grazing_traces_non_finite(lens: &ResolvedLens, angle_deg: f64) -> usize {
    let system = &lens.system;
    let path = PreparedPath::new(system, &RayPath::plain(system.interface_count()), 550.0);
    let front = system.interfaces[0].semi_aperture_mm;
    let entrance = system.entrance_plane_z_mm();
    jittered_pupil_samples(16, 5)
        .into_iter()
        .map(|[x, y]| {
            trace_non_finite(&path.trace(beam_ray(
                angle_deg.to_radians(),
                entrance,
                x * front,
                y * front,
            )))
        })
        .sum()
}

/// Where the runtime's validity disagrees with the tracer.
pub fn aperture_edges(lens: &ResolvedLens, table: &CoefficientTable) -> Result<StressOutcome> {
    let options = held_out(table);
    let wavelengths: Vec<f64> = table
        .header
        .wavelengths_nm
        .iter()
        .map(|&w| w as f64)
        .collect();
    let (mut disagreements, mut near_edge, mut rays, mut non_finite) =
        (0usize, 0usize, 0usize, 0usize);
    let mut terms: Vec<ZoneTerm<f64>> = Vec::new();
    let mut scratch = EvaluationScratch::<f64>::default();
    for ghost in &table.ghosts {
        let structure = GhostStructure::of(ghost);
        let [a, b] = ghost.interfaces.map(|i| i as usize);
        let tracer = GhostTracer::new(&lens.system, Ghost { a, b }, &wavelengths);
        for &angle in &options.angles_deg {
            let light = PreparedLight::new(
                &Light::white(angle, 0.0, 1.0),
                &table.header.zone_angles_deg,
                InterpolationMode::Linear,
            )?;
            let domain = interpolate_domain(ghost, &light.weights);
            for (w, path) in tracer.paths.iter().enumerate() {
                zone_terms(ghost, &light.weights, w, &mut terms);
                for [x_p, y_p] in jittered_pupil_samples(options.pupil_samples_per_axis, 3) {
                    let [x, y] = domain.denormalize(x_p, y_p);
                    let p = evaluate_zone_blend(&structure, &terms, [x, y], &mut scratch);
                    non_finite += p.iter().filter(|v| !v.is_finite()).count();
                    let trace =
                        path.trace(beam_ray(angle.to_radians(), tracer.entrance_z_mm, x, y));
                    rays += 1;
                    let traced = trace.status == RayStatus::ReachedSensor;
                    if predicted_valid(&p) != traced {
                        disagreements += 1;
                        if let Some(o) = trace.outputs {
                            let ratio = aperture_ratio(o.stop_normalized, o.relative_radius());
                            if (0.9..=1.1).contains(&ratio) {
                                near_edge += 1;
                            }
                        }
                    }
                }
            }
        }
    }
    let fraction = if disagreements == 0 {
        1.0
    } else {
        near_edge as f64 / disagreements as f64
    };
    Ok(StressOutcome::new(
        "aperture_edges",
        "validity disagreements between the runtime (ρ̂ ≤ 1, |â| ≤ 1) and the tracer sit at the stop and rim edges, where the ρ fade hides them",
        format!("{disagreements} of {rays} held-out rays disagree; {:.1} % of them have a traced aperture ratio in [0.9, 1.1]", 100.0 * fraction),
        "≥ 90 % of disagreements within 10 % of an edge",
        fraction >= 0.9,
        non_finite,
        || format!("only {:.1} % of the disagreements are near an edge: the predicted ρ or stop position is off well inside the aperture", 100.0 * fraction),
    ))
}

/// TIR on a fisheye.
pub fn total_internal_reflection() -> Result<StressOutcome> {
    let lens = resolve_lens_argument("fisheye-nikon10-5")?;
    let system = &lens.system;
    let count = system.interface_count();
    let mut paths = vec![RayPath::plain(count)];
    for [a, b] in brightest_ghosts(system, 2) {
        paths.push(RayPath::ghost(
            count,
            Ghost {
                a: a as usize,
                b: b as usize,
            },
        ));
    }
    let front = system.interfaces[0].semi_aperture_mm;
    let entrance = system.entrance_plane_z_mm();
    let (mut tir, mut rays, mut bad, mut tir_with_outputs) = (0usize, 0usize, 0usize, 0usize);
    for path in &paths {
        let prepared = PreparedPath::new(system, path, 550.0);
        for angle in (0..=89).step_by(4) {
            for [x, y] in jittered_pupil_samples(12, angle as u64) {
                let trace = prepared.trace(beam_ray(
                    (angle as f64).to_radians(),
                    entrance,
                    x * front,
                    y * front,
                ));
                rays += 1;
                bad += trace_non_finite(&trace);
                if matches!(
                    trace.unbounded_status,
                    RayStatus::TotalInternalReflection { .. }
                ) {
                    tir += 1;
                    tir_with_outputs += usize::from(trace.outputs.is_some());
                }
            }
        }
    }
    Ok(StressOutcome::new(
        "total_internal_reflection",
        "total internal reflection ends a ray with status `tir` and no outputs; nothing becomes NaN",
        format!("{tir} of {rays} rays (plain path and 2 brightest ghosts, 0–89°) totally reflected; {tir_with_outputs} of them carried outputs; {bad} non-finite outputs"),
        "0 non-finite outputs, TIR rays without outputs",
        bad == 0 && tir_with_outputs == 0,
        bad,
        || format!("{tir_with_outputs} TIR rays carried outputs"),
    ))
}

/// The ghost that focuses nearest the sensor.
pub fn caustic(lens: &ResolvedLens) -> Result<StressOutcome> {
    let system = &lens.system;
    let ghost =
        flarefit_lenses::enumerate_ghosts(system, flarefit_lenses::GhostRule::SameSideOfStop)
            .into_iter()
            .map(|g| {
                (
                    flarefit_lenses::ghost_intensity::estimate_ghost_intensity(
                        system, g, 550.0, 24,
                    ),
                    g,
                )
            })
            .filter(|(e, _)| e.valid_fraction > 0.0 && e.spot_rms_radius_mm.is_finite())
            .min_by(|a, b| a.0.spot_rms_radius_mm.total_cmp(&b.0.spot_rms_radius_mm))
            .map(|(e, g)| (g, e.spot_rms_radius_mm));
    let Some((ghost, spot)) = ghost else {
        anyhow::bail!("caustic: heliar-tronnier has no ghost reaching the sensor");
    };
    let wavelengths_nm = [450.0f32, 550.0, 650.0];
    let tracer = GhostTracer::new(system, ghost, &wavelengths_nm.map(|w| w as f64));
    let front = system.interfaces[0].semi_aperture_mm as f32;
    let domain = SamplingDomain {
        x_min_mm: -front,
        x_max_mm: front,
        y_min_mm: -front,
        y_max_mm: front,
    };
    let light = PreparedLight::new(
        &Light::white(0.0, 0.0, 1.0),
        &[0.0],
        InterpolationMode::Linear,
    )?;
    let grid = 96;
    let rays = traced_ray_grid(std::slice::from_ref(&tracer), &[domain], &light, grid);
    let peak_tau = rays
        .samples
        .iter()
        .map(|s| s.tau as f64)
        .filter(|t| t.is_finite())
        .fold(0.0, f64::max);
    let settings = RenderSettings::new(480, 320, system.sensor_size_mm.map(|v| v as f32));
    let mut image = HdrImage::black(settings.width, settings.height);
    let stats = rasterize_ray_grids(
        &rays,
        std::slice::from_ref(&light),
        &SpectralWeights::new(&wavelengths_nm),
        &settings,
        &mut image,
    )?;
    let flux = image.total_flux(settings.mapping.pixel_area_mm2() as f64);
    let area = (2.0 * front as f64).powi(2);
    let ceiling = light.entrance_irradiance() * area * peak_tau;
    let largest = flux.iter().copied().fold(0.0, f64::max);
    Ok(StressOutcome::new(
        "caustic",
        "a ghost focused near the sensor (sensor area → 0) is drawn with clamped quad areas: finite pixels, flux not above what enters",
        format!("ghost ({},{}), spot RMS {spot:.3} mm: {} of {} quads clamped as degenerate, {} folded; image flux {largest:.4e} vs entering flux × peak τ {ceiling:.4e}", ghost.a, ghost.b, stats.degenerate, stats.quads, stats.folded),
        "finite image; flux ≤ 1.01 × entering flux × peak τ",
        largest <= 1.01 * ceiling,
        image_non_finite(&image),
        || format!("the image holds {:.2} × the flux that can enter", largest / ceiling),
    ))
}

/// Shortest and longest focal lengths of the library.
pub fn focal_length_extremes() -> Result<Vec<StressOutcome>> {
    ["fisheye-nikon10-5", "kreitzer-tele"]
        .iter()
        .map(|name| {
            let lens = resolve_lens_argument(name)?;
            let table = fit_ghost_subset(&lens, &brightest_ghosts(&lens.system, 2), &stress_fit_config(30.0, 4))?;
            fitted_case(
                &format!("focal_length_extremes: {name}"),
                "very short / very long focal lengths fit like any lens: finite table, pixel-level error",
                &lens,
                &table,
                None,
            )
        })
        .collect()
}

/// Near-flat, strong and index-matched surfaces.
pub fn curvature_extremes() -> Result<StressOutcome> {
    let lens = lens_from_toml(CURVATURE_EXTREMES_LENS, "stress-curvatures")?;
    let ghosts: Vec<[u16; 2]> =
        flarefit_lenses::enumerate_ghosts(&lens.system, flarefit_lenses::GhostRule::SameSideOfStop)
            .into_iter()
            .map(|g| [g.a as u16, g.b as u16])
            .collect();
    let table = fit_ghost_subset(&lens, &ghosts, &stress_fit_config(20.0, 3))?;
    fitted_case(
        "curvature_extremes",
        "near-flat (R = 1e5 mm), strong (R = −9 mm at 8 mm) and index-matched cemented (reflectance ≈ 4e-9) surfaces fit with finite coefficients; τ relative to each ghost's own peak",
        &lens,
        &table,
        Some(0.05),
    )
}

fn fitted_case(
    name: &str,
    expected: &str,
    lens: &ResolvedLens,
    table: &CoefficientTable,
    tau_bound: Option<f64>,
) -> Result<StressOutcome> {
    let errors = measure_held_out_error(&lens.system, table, &held_out(table))?;
    let worst_px = errors.iter().map(|e| e.sensor_px.p99).fold(0.0, f64::max);
    let worst_tau = errors
        .iter()
        .map(|e| e.tau_relative.p99)
        .fold(0.0, f64::max);
    let ghosts: Vec<String> = errors
        .iter()
        .map(|e| {
            format!(
                "({},{}) {:.3} px / τ {:.2e}",
                e.ghost.0, e.ghost.1, e.sensor_px.p99, e.tau_relative.p99
            )
        })
        .collect();
    let met = worst_px <= 2.0 && tau_bound.is_none_or(|b| worst_tau <= b);
    let bound = match tau_bound {
        Some(b) => format!("finite table; p99 sensor ≤ 2 px and p99 τ relative ≤ {b} per ghost"),
        None => "finite table; p99 sensor ≤ 2 px per ghost".to_string(),
    };
    Ok(StressOutcome::new(
        name,
        expected,
        format!("p99 per ghost: {}", ghosts.join(", ")),
        &bound,
        met,
        table_non_finite(table),
        || {
            format!("worst p99 {worst_px:.3} px, τ {worst_tau:.3e} with the suite's small fit config (few zones, 20² grid); a finer fit may meet the bound")
        },
    ))
}

/// High exponents in f32.
pub fn f32_high_exponents(table: &CoefficientTable) -> Result<StressOutcome> {
    let mut stiff = table.clone();
    for ghost in &mut stiff.ghosts {
        for monomial in &mut ghost.monomials {
            monomial[3] = (monomial[3] + 10).min(15);
        }
        for (i, c) in ghost.coefficients.iter_mut().enumerate() {
            *c *= if i % 2 == 0 { 1e3 } else { -1e3 };
        }
        ghost
            .requantize(&[0.0; flarefit_schemas::coefficient_table::OUTPUT_COUNT])
            .map_err(|p| anyhow::anyhow!("f32_high_exponents: {p}"))?;
    }
    let flare = FlareTable::new(stiff)?;
    let (mut worst_ratio, mut violations, mut non_finite, mut compared) =
        (0.0f64, 0usize, 0usize, 0usize);
    for angle in held_out_angles_deg(&table.header.zone_angles_deg, 1, 2) {
        let light = PreparedLight::new(
            &Light::white(angle, 0.0, 1.0),
            &table.header.zone_angles_deg,
            InterpolationMode::Linear,
        )?;
        let lights = std::slice::from_ref(&light);
        let single = evaluate_ray_grids::<f32>(&flare, lights, 33)?;
        let double = evaluate_ray_grids::<f64>(&flare, lights, 33)?;
        non_finite += grid_non_finite(&single) + grid_non_finite(&double);
        for (slot_index, slot) in double.slots.iter().enumerate() {
            let ghost = &flare.ghosts()[slot.ghost];
            let bound = f32_error_bound(
                ghost,
                &flare.structures()[slot.ghost],
                &light.weights,
                slot.wavelength,
            );
            for (s, d) in single.grid(slot_index).iter().zip(double.grid(slot_index)) {
                let pairs = [
                    (s.stop[0] as f64, d.stop[0], bound[0]),
                    (s.stop[1] as f64, d.stop[1], bound[1]),
                    (s.sensor_mm[0] as f64, d.sensor_mm[0], bound[2]),
                    (s.sensor_mm[1] as f64, d.sensor_mm[1], bound[3]),
                    (s.tau as f64, d.tau, bound[4]),
                    // ρ² is the largest squared rim ratio, off by at most the largest of their
                    // bounds, plus the f32 square root's rounding (ρ² relative 2⁻²³).
                    {
                        let (f, d) = ((s.rho as f64).powi(2), d.rho.powi(2));
                        let rounding = 2f64.powi(-23) * f.max(d);
                        (f, d, bound[5].max(bound[6]).max(bound[7]) + rounding)
                    },
                ];
                for (f, d, b) in pairs {
                    compared += 1;
                    let ratio = if b > 0.0 { (f - d).abs() / b } else { 0.0 };
                    worst_ratio = worst_ratio.max(ratio);
                    violations += usize::from((f - d).abs() > b);
                }
            }
        }
    }
    Ok(StressOutcome::new(
        "f32_high_exponents",
        "with exponents of (1 − r_p) up to 15 and ±1e3 coefficients (cancellation), f32 stays within the runtime's a-priori f32 error bound",
        format!("{compared} outputs compared; largest |f32 − f64| / bound = {worst_ratio:.3}; {violations} over the bound"),
        "|f32 − f64| ≤ precision_bound::f32_error_bound for every output",
        violations == 0,
        non_finite,
        || format!("{violations} outputs exceed the f32 bound"),
    ))
}

/// Zones where ghosts fade out.
pub fn few_valid_samples(lens: &ResolvedLens) -> Result<StressOutcome> {
    let table = fit_ghost_subset(
        lens,
        &brightest_ghosts(&lens.system, 2),
        &stress_fit_config(60.0, 7),
    )?;
    let (mut weak, mut unflagged, mut empty, mut empty_not_copied) = (0, 0, 0, 0);
    for ghost in &table.ghosts {
        for (fraction, flag) in ghost.valid_fraction.iter().zip(&ghost.zone_flags) {
            if *fraction < 0.5 {
                weak += 1;
                unflagged += usize::from(matches!(flag, ZoneFlag::Ok));
            }
            if *fraction == 0.0 {
                empty += 1;
                empty_not_copied += usize::from(!matches!(flag, ZoneFlag::UsedNeighbour { .. }));
            }
        }
    }
    let flare = FlareTable::new(table.clone())?;
    let mut non_finite = table_non_finite(&table);
    for &angle in &table.header.zone_angles_deg {
        let light = PreparedLight::new(
            &Light::white(angle as f64, 0.0, 1.0),
            &table.header.zone_angles_deg,
            InterpolationMode::Linear,
        )?;
        non_finite += grid_non_finite(&evaluate_ray_grids::<f32>(
            &flare,
            std::slice::from_ref(&light),
            16,
        )?);
    }
    Ok(StressOutcome::new(
        "few_valid_samples",
        "zones with under half valid samples are flagged; zones without any copy the nearest zone; predictions stay finite",
        format!("{weak} weak zones ({unflagged} unflagged), {empty} empty zones ({empty_not_copied} not copied from a neighbour) over 0–60°, 2 ghosts"),
        "every weak zone flagged, every empty zone `UsedNeighbour`",
        unflagged == 0 && empty_not_copied == 0,
        non_finite,
        || format!("{unflagged} weak zones not flagged, {empty_not_copied} empty zones not copied"),
    ))
}

/// A stop larger than its neighbours, and a zero-thickness gap.
pub fn lens_file_edges() -> Result<Vec<StressOutcome>> {
    let base = flarefit_lenses::library::library_lens_source("brendel-tessar")
        .ok_or_else(|| anyhow::anyhow!("brendel-tessar is not in the library"))?;
    let big_stop = base.replacen(
        "semi_aperture_mm = 15.0\nstop = true",
        "semi_aperture_mm = 25.0\nstop = true",
        1,
    );
    let zero_gap = base.replacen("thickness_mm = 4.16", "thickness_mm = 0.0", 1);
    let mut outcomes = Vec::new();
    for (name, source, changed) in [
        (
            "lens_file_edges: stop larger than its neighbours",
            big_stop,
            base.contains("semi_aperture_mm = 15.0\nstop = true"),
        ),
        (
            "lens_file_edges: zero-thickness gap",
            zero_gap,
            base.contains("thickness_mm = 4.16"),
        ),
    ] {
        if !changed {
            anyhow::bail!(
                "{name}: the brendel-tessar library file changed; update the stress fixture"
            );
        }
        let outcome = match lens_from_toml(&source, name) {
            Err(error) => StressOutcome::new(
                name,
                "a legal prescription: accepted, traced and fitted finitely",
                format!("rejected: {error:#}"),
                "accepted",
                false,
                0,
                || "rejected by lens validation".into(),
            ),
            Ok(lens) => {
                let table = fit_ghost_subset(
                    &lens,
                    &brightest_ghosts(&lens.system, 2),
                    &stress_fit_config(20.0, 3),
                )?;
                let bad = table_non_finite(&table) + grazing_traces_non_finite(&lens, 20.0);
                StressOutcome::new(
                    name,
                    "a legal prescription: accepted, traced and fitted finitely",
                    format!("accepted; fitted {} ghosts", table.ghosts.len()),
                    "accepted with 0 non-finite values",
                    true,
                    bad,
                    String::new,
                )
            }
        };
        outcomes.push(outcome);
    }
    Ok(outcomes)
}

/// The library's lenses whose surfaces cross inside their clear aperture.
pub fn sag_crossings() -> Result<Vec<StressOutcome>> {
    let mut outcomes = Vec::new();
    let mut clean = Vec::new();
    for name in library_names() {
        let lens = resolve_lens_argument(name)?;
        let crossings = find_sag_crossings(&lens.system, 200);
        if crossings.is_empty() {
            clean.push(name);
            continue;
        }
        let described: Vec<String> = crossings
            .iter()
            .map(|c| {
                format!(
                    "{}→{} by {:.3} mm at h = {:.2} mm",
                    c.front,
                    c.front + 1,
                    -c.min_gap_mm,
                    c.at_height_mm
                )
            })
            .collect();
        outcomes.push(StressOutcome::new(
            &format!("sag_crossings: {name}"),
            "consecutive surfaces must not cross inside their clear apertures",
            described.join("; "),
            "no crossing",
            false,
            0,
            || format!("surfaces cross inside the clear aperture ({}); lens validation only checks the axial gap", described.join("; ")),
        ));
    }
    outcomes.push(StressOutcome::new(
        "sag_crossings: other library lenses",
        "consecutive surfaces must not cross inside their clear apertures",
        format!("no crossing in {}", clean.join(", ")),
        "no crossing",
        true,
        0,
        String::new,
    ));
    Ok(outcomes)
}
