//! Per-frame ghost culling: the predicted energy of every ghost at the current light
//! angles, estimated from the table itself, and the choice of the ghosts worth drawing
//! (the top N, or those above a threshold).
//!
//! Energy of a ghost in one zone (unit: τ · mm² of entrance plane, the unit of the
//! fitter's `energy_rank`): the zone's sampling-domain area, times the share of valid rays
//! the table stores for the zone (`valid_fraction`, traced when the table was fitted),
//! times the mean predicted τ over the rays of an n × n grid spanning the domain that the
//! polynomials predict to light the sensor (ρ ≤ 1, the stop position inside the unit disk,
//! the sensor position within [`SENSOR_MARGIN`] × the sensor's half size, at azimuth 0);
//! the mean over wavelengths. The valid share is taken from the table rather than from the
//! predicted ρ and stop position because those over-predict where the tracer clips (for a
//! quick-preset itoh-zoom@mid fit, half to nine tenths of the predicted-valid held-out rays
//! are clipped), which made a purely predicted estimate a median 28 times the traced
//! energy. Multiplied by a light's entrance irradiance (intensity × cos θ) it is the
//! ghost's flux on the sensor. Between zones the energy is blended linearly, like the
//! sampling domains. [`GhostEnergyTable::estimate_with_iris`] narrows the stop to an iris
//! opened to part of the stop's semi-aperture.

use flarefit_schemas::coefficient_table::{relative_radius_of, CoefficientTable, OUTPUT_COUNT};

use crate::flare_table::FlareTable;
use crate::monomial_evaluation::{evaluate_outputs, polynomial_inputs, EvaluationScratch};
use crate::prepared_light::PreparedLight;
use crate::ray_grid::grid_coordinate;
use crate::runtime_error::RuntimeError;
use crate::zone_interpolation::{zone_weights, InterpolationMode};

/// Rays landing beyond this multiple of the sensor's half width or half height carry no
/// energy (the fitter's margin for valid rays).
pub const SENSOR_MARGIN: f64 = 1.1;

/// Default rays per side of the energy estimate.
pub const DEFAULT_ENERGY_SAMPLES_PER_AXIS: usize = 16;

/// Predicted energy of every ghost in every zone of a table.
#[derive(Debug, Clone, PartialEq)]
pub struct GhostEnergyTable {
    /// Zone centre angles, degrees (the table's).
    pub zone_angles_deg: Vec<f32>,
    /// `energy[ghost][zone]`, τ · mm², ghosts in table order.
    pub energy: Vec<Vec<f64>>,
}

impl GhostEnergyTable {
    /// Estimates the energy of every ghost and zone of `table` on a `samples_per_axis`²
    /// grid (2 to 1024).
    pub fn estimate(
        table: &FlareTable,
        samples_per_axis: usize,
    ) -> Result<GhostEnergyTable, RuntimeError> {
        GhostEnergyTable::estimate_with_iris(table, samples_per_axis, 1.0)
    }

    /// The same with the iris open to `iris_radius` stop semi-apertures (0 < r ≤ 1): rays
    /// whose predicted stop position lies outside it carry no energy, and the table's valid
    /// share is scaled by the predicted share that passes the smaller iris.
    pub fn estimate_with_iris(
        table: &FlareTable,
        samples_per_axis: usize,
        iris_radius: f64,
    ) -> Result<GhostEnergyTable, RuntimeError> {
        crate::grid_evaluation::check_grid_size(samples_per_axis).map_err(|_| {
            RuntimeError::setting(
                "energy samples_per_axis",
                samples_per_axis,
                "must be 2 to 1024",
            )
        })?;
        if !(iris_radius > 0.0 && iris_radius <= 1.0) {
            return Err(RuntimeError::setting(
                "energy iris_radius",
                iris_radius,
                "must be in (0, 1] stop semi-apertures",
            ));
        }
        let energy = (0..table.ghosts().len())
            .map(|ghost| {
                (0..table.header().zone_count())
                    .map(|zone| zone_energy(table, ghost, zone, samples_per_axis, iris_radius))
                    .collect()
            })
            .collect();
        Ok(GhostEnergyTable {
            zone_angles_deg: table.header().zone_angles_deg.clone(),
            energy,
        })
    }

    /// Energy of `ghost` at incidence `incidence_deg` (clamped to the zone range), blended
    /// linearly between the neighbouring zones; 0 for a ghost index out of range.
    pub fn energy_at(&self, ghost: usize, incidence_deg: f64) -> f64 {
        let Some(per_zone) = self.energy.get(ghost) else {
            return 0.0;
        };
        let weights = zone_weights(
            &self.zone_angles_deg,
            incidence_deg,
            InterpolationMode::Linear,
        );
        weights
            .domain_zones
            .iter()
            .zip(weights.domain_weights)
            .map(|(&zone, weight)| weight * per_zone.get(zone as usize).copied().unwrap_or(0.0))
            .sum()
    }

    /// Largest energy of `ghost` over the zones whose centres lie in
    /// `[first_deg, last_deg]`, and over the blended energies at both ends of the range.
    pub fn peak_energy_in(&self, ghost: usize, range_deg: [f64; 2]) -> f64 {
        let Some(per_zone) = self.energy.get(ghost) else {
            return 0.0;
        };
        let inside = self
            .zone_angles_deg
            .iter()
            .zip(per_zone)
            .filter(|(&angle, _)| (range_deg[0]..=range_deg[1]).contains(&(angle as f64)))
            .map(|(_, &energy)| energy);
        let ends = range_deg.map(|angle| self.energy_at(ghost, angle));
        inside.chain(ends).fold(0.0, f64::max)
    }

    /// Predicted flux of every ghost for the frame's lights: Σ over lights of entrance
    /// irradiance × energy at the light's incidence.
    pub fn frame_flux(&self, lights: &[PreparedLight]) -> Vec<f64> {
        (0..self.energy.len())
            .map(|ghost| {
                lights
                    .iter()
                    .map(|light| {
                        light.entrance_irradiance() * self.energy_at(ghost, light.weights.angle_deg)
                    })
                    .sum()
            })
            .collect()
    }
}

/// Energy of `ghost` in `zone` (see the module documentation).
fn zone_energy(
    table: &FlareTable,
    ghost: usize,
    zone: usize,
    samples_per_axis: usize,
    iris_radius: f64,
) -> f64 {
    let ghost_table = &table.ghosts()[ghost];
    let structure = &table.structures()[ghost];
    let wavelengths = table.wavelength_count();
    let total_terms = structure.total_terms();
    let domain = ghost_table.domains[zone];
    let area = (domain.x_max_mm as f64 - domain.x_min_mm as f64)
        * (domain.y_max_mm as f64 - domain.y_min_mm as f64);
    let valid_share = ghost_table.valid_fraction[zone] as f64;
    let coordinates: Vec<f64> = (0..samples_per_axis)
        .map(|index| grid_coordinate(index, samples_per_axis))
        .collect();
    let half_sensor_mm = [
        SENSOR_MARGIN * 0.5 * table.header().sensor_width_mm as f64,
        SENSOR_MARGIN * 0.5 * table.header().sensor_height_mm as f64,
    ];
    let mut scratch = EvaluationScratch::default();
    let mut mean_tau_sum = 0.0;
    for wavelength in 0..wavelengths {
        let start = (zone * wavelengths + wavelength) * total_terms;
        let coefficients: Vec<f64> = ghost_table.coefficients[start..start + total_terms]
            .iter()
            .map(|&c| c as f64)
            .collect();
        let (mut sum, mut count, mut full_stop_count) = (0.0, 0usize, 0usize);
        for &y_p in &coordinates {
            for &x_p in &coordinates {
                let outputs: [f64; OUTPUT_COUNT] = evaluate_outputs(
                    structure,
                    &coefficients,
                    polynomial_inputs(x_p, y_p),
                    &mut scratch,
                );
                if predicted_valid(&outputs)
                    && outputs[2].abs() <= half_sensor_mm[0]
                    && outputs[3].abs() <= half_sensor_mm[1]
                {
                    full_stop_count += 1;
                    if outputs[0].hypot(outputs[1]) <= iris_radius {
                        sum += outputs[4].clamp(0.0, 1.0);
                        count += 1;
                    }
                }
            }
        }
        if count > 0 {
            // Mean τ inside the iris, times the share of the full stop's rays it passes.
            mean_tau_sum += sum / count as f64 * (count as f64 / full_stop_count as f64);
        }
    }
    area * valid_share * mean_tau_sum / wavelengths.max(1) as f64
}

/// Whether the runtime draws a ray with predicted outputs
/// `[x_a, y_a, x_s, y_s, tau, rho_sq_1, rho_sq_2, rho_sq_rest]`: the rule of [`ray_is_drawn`]
/// on its stop position, τ and relative radius ρ (the root of the largest squared rim ratio). For a ray of a
/// [`crate::RayGrid`], [`crate::RaySample::predicted_valid`] applies the same rule.
pub fn predicted_valid(outputs: &[f64; OUTPUT_COUNT]) -> bool {
    ray_is_drawn(
        [outputs[0], outputs[1]],
        outputs[4],
        relative_radius_of(outputs),
    )
}

/// Whether the runtime draws a ray at stop position `stop` (over the stop's semi-aperture)
/// with transmittance `tau` and relative radius `rho`: it passes the stop (inside the unit
/// disk, round iris fully open), every rim (ρ ≤ 1), and carries light (τ > 0; zones a ghost
/// never reaches store τ = 0).
pub fn ray_is_drawn(stop: [f64; 2], tau: f64, rho: f64) -> bool {
    stop[0] * stop[0] + stop[1] * stop[1] <= 1.0 && rho <= 1.0 && tau > 0.0
}

/// Which ghosts a frame draws.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum CullRule {
    /// The `n` ghosts of largest predicted flux (ties: the earlier ghost).
    TopN(usize),
    /// Ghosts whose predicted flux is at least this share of the brightest ghost's.
    RelativeThreshold(f64),
    /// Ghosts whose predicted flux is at least this much (the image's units times mm²).
    AbsoluteThreshold(f64),
}

/// The ghosts to draw this frame, by `rule` on the predicted flux for `lights`, as indices
/// in table order.
pub fn cull_ghosts(
    energy: &GhostEnergyTable,
    lights: &[PreparedLight],
    rule: CullRule,
) -> Result<Vec<usize>, RuntimeError> {
    let flux = energy.frame_flux(lights);
    let mut kept: Vec<usize> = match rule {
        CullRule::TopN(count) => {
            let mut order: Vec<usize> = (0..flux.len()).collect();
            order.sort_by(|&a, &b| flux[b].total_cmp(&flux[a]).then(a.cmp(&b)));
            order.truncate(count);
            order
        }
        CullRule::RelativeThreshold(share) => {
            if !(share.is_finite() && (0.0..=1.0).contains(&share)) {
                return Err(RuntimeError::setting(
                    "cull relative threshold",
                    share,
                    "must be in [0, 1]",
                ));
            }
            let brightest = flux.iter().copied().fold(0.0, f64::max);
            (0..flux.len())
                .filter(|&ghost| flux[ghost] > 0.0 && flux[ghost] >= share * brightest)
                .collect()
        }
        CullRule::AbsoluteThreshold(level) => {
            if !(level.is_finite() && level >= 0.0) {
                return Err(RuntimeError::setting(
                    "cull absolute threshold",
                    level,
                    "must be finite and ≥ 0",
                ));
            }
            (0..flux.len())
                .filter(|&ghost| flux[ghost] > 0.0 && flux[ghost] >= level)
                .collect()
        }
    };
    kept.sort_unstable();
    Ok(kept)
}

/// A table of only the ghosts `indices` (in the given order), for the evaluators; the
/// slots of its ray grids index into `indices`.
pub fn culled_table(table: &FlareTable, indices: &[usize]) -> Result<FlareTable, RuntimeError> {
    let ghosts = indices
        .iter()
        .map(|&index| {
            table.ghosts().get(index).cloned().ok_or_else(|| {
                RuntimeError::setting(
                    "culled ghost index",
                    index,
                    format!("the table has {} ghosts", table.ghosts().len()),
                )
            })
        })
        .collect::<Result<Vec<_>, _>>()?;
    FlareTable::new(CoefficientTable {
        header: table.header().clone(),
        ghosts,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::light::Light;
    use crate::test_tables::{affine_outputs, ghost, header, table, Variation, CONSTANT, DOMAIN};
    use flarefit_schemas::coefficient_table::{GhostTable, TableHeader};

    const DOMAIN_AREA_MM2: f64 = 320.0;

    /// τ = `tau` everywhere, stop = 0.5·(x_p, y_p) (always inside), ρ = 0.5, sensor within
    /// ±5 mm: every ray is predicted valid.
    fn bright(header: &TableHeader, pair: [u16; 2], tau: f32) -> GhostTable {
        ghost(
            header,
            pair,
            affine_outputs([5.0, 5.0], [0.0, 0.0], 0.5, tau, 0.5),
            CONSTANT,
            DOMAIN,
        )
    }

    fn close(found: f64, expected: f64, relative: f64) {
        assert!(
            (found - expected).abs() <= relative * expected,
            "{found} vs {expected}"
        );
    }

    #[test]
    fn energy_is_area_times_the_stored_valid_share_times_mean_tau() {
        let header = header(3, 0.0, 20.0, &[500.0, 600.0]);
        let mut ghost = bright(&header, [3, 1], 0.02);
        ghost.valid_fraction[1] = 0.25;
        let flare = table(header.clone(), vec![ghost]);
        let energy = GhostEnergyTable::estimate(&flare, 11).unwrap();
        close(energy.energy[0][0], 0.02 * DOMAIN_AREA_MM2, 1e-6);
        close(energy.energy[0][1], 0.25 * 0.02 * DOMAIN_AREA_MM2, 1e-6);
        close(energy.energy[0][2], 0.02 * DOMAIN_AREA_MM2, 1e-6);
        // An iris open to a quarter of the stop: stop = 0.5·(x_p, y_p) passes it for
        // r_p ≤ 1/2, π/16 of the domain.
        let narrow = GhostEnergyTable::estimate_with_iris(&flare, 201, 0.25).unwrap();
        let share = std::f64::consts::PI / 16.0;
        close(narrow.energy[0][0], share * 0.02 * DOMAIN_AREA_MM2, 0.02);
        assert!(GhostEnergyTable::estimate_with_iris(&flare, 11, 0.0).is_err());
        assert!(GhostEnergyTable::estimate_with_iris(&flare, 11, 1.5).is_err());
    }

    #[test]
    fn mean_tau_is_over_rays_predicted_to_pass_the_stop_rims_and_sensor() {
        let header = header(2, 0.0, 10.0, &[550.0]);
        let (x, y, x2) = ([1, 0, 0, 0], [0, 1, 0, 0], [2, 0, 0, 0]);
        let r = [0, 0, 1, 0];
        let outputs = |stop: f32, sensor: f32, tau: Vec<([u8; 4], f32)>, rho: f32| {
            [
                vec![(x, stop)],
                vec![(y, stop)],
                vec![(x, sensor)],
                vec![(y, sensor)],
                tau,
                vec![([0, 0, 0, 0], rho)],
                vec![([0, 0, 0, 0], 0.0)],
                vec![([0, 0, 0, 0], 0.0)],
                vec![([0, 0, 0, 0], 0.0)],
            ]
        };
        // Stop = 2·(x_p, y_p): inside the unit disk only where r_p ≤ 1/2, where τ = 0.2 r_p
        // averages 0.2 · 1/3.
        let stop_limited = ghost(
            &header,
            [4, 2],
            outputs(2.0, 5.0, vec![(r, 0.2)], 0.5),
            CONSTANT,
            DOMAIN,
        );
        // ρ = 1.5 everywhere: every ray clipped.
        let clipped = ghost(
            &header,
            [5, 2],
            outputs(0.5, 5.0, vec![(r, 0.2)], 1.5),
            CONSTANT,
            DOMAIN,
        );
        // Sensor = 30·(x_p, y_p) mm on a 36 × 24 mm sensor: only |x_p| ≤ 0.66 and
        // |y_p| ≤ 0.44 land within 1.1 × its half size, where τ = 0.1 x_p² averages
        // 0.1 · 0.66² / 3.
        let sensor_limited = ghost(
            &header,
            [6, 2],
            outputs(0.5, 30.0, vec![(x2, 0.1)], 0.5),
            CONSTANT,
            DOMAIN,
        );
        let flare = table(header, vec![stop_limited, clipped, sensor_limited]);
        let energy = GhostEnergyTable::estimate(&flare, 201).unwrap();
        close(energy.energy[0][0], DOMAIN_AREA_MM2 * 0.2 / 3.0, 0.02);
        assert_eq!(energy.energy[1], vec![0.0, 0.0]);
        close(
            energy.energy[2][1],
            DOMAIN_AREA_MM2 * 0.1 * 0.66 * 0.66 / 3.0,
            0.03,
        );
    }

    #[test]
    fn energy_blends_linearly_between_zones_and_culls_by_flux() {
        let header = header(3, 0.0, 20.0, &[550.0]);
        let rising = Variation {
            zone_slope: 1.0,
            wavelength_slope: 0.0,
            wobble: 0.0,
        };
        // Every coefficient of the rising ghost grows with the zone (τ 0.01, 0.02, 0.03; the
        // stop, ρ and sensor stay inside their limits) and its domain widens.
        let grow = ghost(
            &header,
            [2, 1],
            affine_outputs([2.0, 2.0], [0.0; 2], 0.2, 0.01, 0.3),
            rising,
            DOMAIN,
        );
        let steady = bright(&header, [3, 1], 0.015);
        let faint = bright(&header, [4, 1], 0.0001);
        let flare = table(header.clone(), vec![grow, steady, faint]);
        let energy = GhostEnergyTable::estimate(&flare, 9).unwrap();
        let halfway = energy.energy_at(0, 5.0);
        close(
            halfway,
            0.5 * (energy.energy[0][0] + energy.energy[0][1]),
            1e-12,
        );
        assert_eq!(energy.peak_energy_in(0, [0.0, 20.0]), energy.energy[0][2]);
        assert_eq!(energy.energy_at(0, 99.0), energy.energy[0][2]);

        let zones = &header.zone_angles_deg;
        let lights = |angle: f64| {
            crate::prepare_lights(
                &[Light::white(angle, 30.0, 2.0)],
                zones,
                InterpolationMode::Linear,
            )
            .unwrap()
        };
        // On axis the steady ghost is brightest; at 20° the rising one is.
        let top = |angle: f64, n: usize| cull_ghosts(&energy, &lights(angle), CullRule::TopN(n));
        assert_eq!(top(0.0, 1).unwrap(), vec![1]);
        assert_eq!(top(20.0, 1).unwrap(), vec![0]);
        assert_eq!(top(0.0, 2).unwrap(), vec![0, 1]);
        let relative = CullRule::RelativeThreshold(0.01);
        assert_eq!(
            cull_ghosts(&energy, &lights(0.0), relative).unwrap(),
            vec![0, 1]
        );
        let flux = energy.frame_flux(&lights(0.0));
        close(flux[1], 2.0 * energy.energy[1][0], 1e-12);
        let absolute = CullRule::AbsoluteThreshold(0.5 * (flux[2] + flux[0]));
        assert_eq!(
            cull_ghosts(&energy, &lights(0.0), absolute).unwrap(),
            vec![0, 1]
        );
        let negative = CullRule::RelativeThreshold(-0.1);
        assert!(cull_ghosts(&energy, &lights(0.0), negative).is_err());

        let culled = culled_table(&flare, &[1, 0]).unwrap();
        assert_eq!(culled.ghosts()[0].interfaces, [3, 1]);
        assert_eq!(culled.ghosts().len(), 2);
        assert!(culled_table(&flare, &[7]).is_err());
    }
}
