//! Small synthetic coefficient tables for the tests of this crate: ghosts whose outputs are
//! given polynomials, so that images and fluxes have analytic values.

use flarefit_schemas::codec::content_hash;
use flarefit_schemas::coefficient_table::{
    uniform_zone_angles_deg, CoefficientTable, GhostTable, GhostTableParts, SamplingDomain,
    TableHeader, ZoneFlag, DEDICATED_RIM_COUNT, NO_RIM_INTERFACE, OUTPUT_COUNT,
};

use crate::flare_table::FlareTable;

/// One term of a synthetic output: exponents of (x_p, y_p, r_p, 1 − r_p) and coefficient.
pub(crate) type Term = ([u8; 4], f32);

/// A header with `zones` zones over `[first_deg, last_deg]`, the wavelengths, and a
/// 36 × 24 mm sensor.
pub(crate) fn header(
    zones: usize,
    first_deg: f64,
    last_deg: f64,
    wavelengths_nm: &[f32],
) -> TableHeader {
    let (zone_angles_deg, zone_spacing_deg) = uniform_zone_angles_deg(first_deg, last_deg, zones);
    let fit_config_toml = "synthetic = true\n".to_string();
    TableHeader {
        lens_name: "synthetic".into(),
        lens_position: None,
        lens_hash: content_hash(b"synthetic lens"),
        fit_config_hash: content_hash(fit_config_toml.as_bytes()),
        fit_config_toml,
        wavelengths_nm: wavelengths_nm.to_vec(),
        zone_range_deg: [zone_angles_deg[0], zone_angles_deg[zones - 1]],
        zone_angles_deg,
        zone_spacing_deg,
        sensor_width_mm: 36.0,
        sensor_height_mm: 24.0,
        entrance_plane_z_mm: -1.0,
        stop_semi_aperture_mm: 8.0,
        efl_mm: 50.0,
        output_count: OUTPUT_COUNT as u8,
        generator: "flarefit-runtime tests".into(),
    }
}

/// How a synthetic ghost's coefficients change between zones and wavelengths: term `t` of
/// output `o` in zone `z` at wavelength `w` is `base · (1 + zone_slope·z + wavelength_slope·w
/// + wobble·sin(z + 2o + 3t))`.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Variation {
    pub zone_slope: f32,
    pub wavelength_slope: f32,
    pub wobble: f32,
}

/// No change at all.
pub(crate) const CONSTANT: Variation = Variation {
    zone_slope: 0.0,
    wavelength_slope: 0.0,
    wobble: 0.0,
};

/// A ghost whose output `o` is `Σ outputs[o]` terms, over `domain` in every zone.
pub(crate) fn ghost(
    header: &TableHeader,
    interfaces: [u16; 2],
    outputs: [Vec<Term>; OUTPUT_COUNT],
    variation: Variation,
    domain: SamplingDomain,
) -> GhostTable {
    let mut monomials: Vec<[u8; 4]> = Vec::new();
    let output_terms: Vec<Vec<u16>> = outputs
        .iter()
        .map(|terms| {
            terms
                .iter()
                .map(|(exponents, _)| {
                    let index = monomials
                        .iter()
                        .position(|m| m == exponents)
                        .unwrap_or_else(|| {
                            monomials.push(*exponents);
                            monomials.len() - 1
                        });
                    index as u16
                })
                .collect()
        })
        .collect();
    let zones = header.zone_count();
    let coefficients = (0..zones)
        .map(|z| {
            (0..header.wavelength_count())
                .map(|w| {
                    outputs
                        .iter()
                        .enumerate()
                        .map(|(o, terms)| {
                            terms
                                .iter()
                                .enumerate()
                                .map(|(t, (_, base))| {
                                    let wobble =
                                        variation.wobble * ((z + 2 * o + 3 * t) as f32).sin();
                                    base * (1.0
                                        + variation.zone_slope * z as f32
                                        + variation.wavelength_slope * w as f32
                                        + wobble)
                                })
                                .collect()
                        })
                        .collect()
                })
                .collect()
        })
        .collect();
    let parts = GhostTableParts {
        interfaces,
        rim_interfaces: [NO_RIM_INTERFACE; DEDICATED_RIM_COUNT],
        domains: (0..zones)
            .map(|z| SamplingDomain {
                x_min_mm: domain.x_min_mm - 0.05 * z as f32 * variation.zone_slope,
                x_max_mm: domain.x_max_mm + 0.05 * z as f32 * variation.zone_slope,
                ..domain
            })
            .collect(),
        monomials,
        output_terms,
        coefficients,
        coefficient_steps: [0.0; OUTPUT_COUNT],
        rmse: vec![[1e-4; OUTPUT_COUNT]; zones],
        zone_flags: vec![ZoneFlag::Ok; zones],
        zone_condition: vec![10.0; zones],
        peak_tau: 0.5,
        energy_rank: 1.0,
        valid_fraction: vec![1.0; zones],
    };
    GhostTable::from_parts(parts, header).expect("synthetic ghost is valid")
}

/// The domain x ∈ [−10, 10], y ∈ [−8, 8] mm (320 mm²).
pub(crate) const DOMAIN: SamplingDomain = SamplingDomain {
    x_min_mm: -10.0,
    x_max_mm: 10.0,
    y_min_mm: -8.0,
    y_max_mm: 8.0,
};

const X: [u8; 4] = [1, 0, 0, 0];
const Y: [u8; 4] = [0, 1, 0, 0];
const ONE: [u8; 4] = [0, 0, 0, 0];

/// Outputs of an affine ghost: sensor `(sx·x_p + cx, sy·y_p + cy)` mm, stop
/// `(a·x_p, a·y_p)`, constant τ, and ρ² = `rho` as its first squared rim ratio (the others
/// are 0).
pub(crate) fn affine_outputs(
    scale_mm: [f32; 2],
    centre_mm: [f32; 2],
    stop_scale: f32,
    tau: f32,
    rho: f32,
) -> [Vec<Term>; OUTPUT_COUNT] {
    [
        vec![(X, stop_scale)],
        vec![(Y, stop_scale)],
        vec![(X, scale_mm[0]), (ONE, centre_mm[0])],
        vec![(Y, scale_mm[1]), (ONE, centre_mm[1])],
        vec![(ONE, tau)],
        vec![(ONE, rho)],
        vec![(ONE, 0.0)],
        vec![(ONE, 0.0)],
        vec![(ONE, 0.0)],
    ]
}

/// A table of the given ghosts over one header.
pub(crate) fn table(header: TableHeader, ghosts: Vec<GhostTable>) -> FlareTable {
    FlareTable::new(CoefficientTable { header, ghosts }).expect("synthetic table is valid")
}

/// Deterministic pseudo-random numbers in [−1, 1) (a 64-bit LCG, Knuth's MMIX constants).
pub(crate) struct Lcg(pub u64);

impl Lcg {
    pub(crate) fn next(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((self.0 >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0
    }
}

/// A ghost with `terms` random terms per output (exponents up to 5), coefficients in
/// [−1, 1) scaled per output, varying over 5 zones.
pub(crate) fn random_ghost(
    header: &TableHeader,
    interfaces: [u16; 2],
    terms: usize,
    seed: u64,
) -> GhostTable {
    let mut random = Lcg(seed);
    let scales = [1.0f32, 1.0, 20.0, 20.0, 0.01, 1.0, 1.0, 1.0, 1.0];
    let outputs: [Vec<Term>; OUTPUT_COUNT] = std::array::from_fn(|o| {
        let mut chosen: Vec<Term> = Vec::new();
        while chosen.len() < terms {
            let exponents =
                std::array::from_fn(|_| ((random.next() + 1.0) * 3.0).floor().min(5.0) as u8);
            if chosen.iter().all(|(m, _)| *m != exponents) {
                chosen.push((exponents, scales[o] * random.next() as f32));
            }
        }
        chosen
    });
    let variation = Variation {
        zone_slope: 0.05,
        wavelength_slope: 0.02,
        wobble: 0.1,
    };
    ghost(header, interfaces, outputs, variation, DOMAIN)
}

/// A random ghost over 3 zones at 0°, 1° and 2° (one wavelength) whose domains widen from
/// zone to zone.
pub(crate) fn ghost_table_with_moving_domains() -> GhostTable {
    random_ghost(&header(3, 0.0, 2.0, &[550.0]), [3, 1], 4, 7)
}
