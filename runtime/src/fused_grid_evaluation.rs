//! The f32 grid evaluator of CPUs with AVX2 and FMA (detected at run time): one grid (one
//! light, ghost and wavelength) in packets of [`LANES`] rays, two `__m256` registers of 8
//! per value (each coefficient, index and loop step serves 16 rays), every multiply-add one
//! `vfmadd` rounded once.
//!
//! Per grid, before any ray: the zones of the blend are grouped by normalization and their
//! coefficients blended with the weights folded in ([`crate::normalization_groups`]), and
//! the monomials are a list of two-factor products ([`crate::monomial_products`]). Per
//! packet and group: the normalized coordinates (x_p, y_p) of the entrance points (mm,
//! azimuth-0 lens frame), r_p and 1 − r_p, the powers up to each input's largest exponent,
//! the products, then every output's terms as one chain of fused multiply-adds; the groups'
//! sums are added in group order (a group of outer zones alone has no linear part and skips
//! it). A cubic blend also sums each group's corrections of the sensor position and, for
//! each outer zone in the group, its own rim ratios, whose trust s (the least over the zones)
//! then scales the corrections into the sensor position. Then the azimuth rotation (unfused, as
//! [`crate::grid_evaluation`] rotates), ρ = √max(ρ²_k, 0) (NaN stays NaN) and the samples.
//!
//! Between zone centres a ray costs one polynomial evaluation where the two zones share
//! their domain, and two where they do not; at a centre, one. The bits differ from the
//! unfused one-ray evaluator's (fused roundings, coefficients blended before evaluating,
//! another order of monomial products); they are held against f64 within
//! [`crate::precision_bound::f32_error_bound`] (tested), they depend only on the inputs,
//! and a grid's bits do not depend on the other grids of a frame.

use flarefit_schemas::coefficient_table::{FIRST_RIM_RATIO_OUTPUT, OUTPUT_COUNT};

use crate::flare_table::GhostStructure;
use crate::monomial_products::{MonomialProducts, POWER_SLOTS, POWER_VALUES};
use crate::normalization_groups::NormalizationGroups;
use crate::ray_grid::RaySample;
use crate::zone_blend_evaluation::{DomainPlacement, CUBIC_OUTPUTS};

#[cfg(target_arch = "x86_64")]
use std::arch::x86_64::{
    __m256, _mm256_add_ps, _mm256_andnot_ps, _mm256_blendv_ps, _mm256_cmp_ps, _mm256_fmadd_ps,
    _mm256_loadu_ps, _mm256_max_ps, _mm256_min_ps, _mm256_mul_ps, _mm256_or_ps, _mm256_set1_ps,
    _mm256_setzero_ps, _mm256_sqrt_ps, _mm256_storeu_ps, _mm256_sub_ps, _CMP_GT_OQ, _CMP_LT_OQ,
    _CMP_UNORD_Q,
};

/// f32 lanes of one AVX register.
const REGISTER_LANES: usize = 8;

/// Registers per value.
const REGISTERS: usize = 2;

/// Rays per packet.
pub const LANES: usize = REGISTER_LANES * REGISTERS;

/// One value of a packet.
#[cfg(target_arch = "x86_64")]
type Packet = [__m256; REGISTERS];

/// Whether [`evaluate_grid_fused`] runs on this CPU: x86-64 with AVX2 and FMA.
pub fn fused_evaluation_available() -> bool {
    #[cfg(target_arch = "x86_64")]
    {
        std::is_x86_feature_detected!("avx2") && std::is_x86_feature_detected!("fma")
    }
    #[cfg(not(target_arch = "x86_64"))]
    {
        false
    }
}

/// One term of one group: its blended coefficient and the value of its monomial.
#[derive(Debug, Clone, Copy)]
struct PackedTerm {
    coefficient: f32,
    value: u32,
}

/// Reusable storage of [`evaluate_grid_fused`]: a frame allocates it once.
#[derive(Debug, Default)]
pub struct FusedGridScratch {
    #[cfg(target_arch = "x86_64")]
    values: Vec<Packet>,
    terms: Vec<PackedTerm>,
    correction_terms: Vec<PackedTerm>,
    outer_zone_terms: Vec<PackedTerm>,
    row_x_mm: Vec<f32>,
}

/// What one grid is evaluated from.
#[derive(Debug, Clone, Copy)]
pub struct FusedGrid<'a> {
    /// The ghost's term structure.
    pub structure: &'a GhostStructure,
    /// Its monomials as products ([`MonomialProducts::of`] of `structure`).
    pub products: &'a MonomialProducts,
    /// The blend at this light and wavelength.
    pub groups: &'a NormalizationGroups,
    /// The blended domain the grid covers.
    pub placement: DomainPlacement<f32>,
    /// Normalized grid coordinates, −1 to 1 (`ray_grid::grid_coordinate_f32`), one per
    /// column and row.
    pub coordinates: &'a [f32],
    /// (cos φ, sin φ) of the light's azimuth.
    pub rotation: [f32; 2],
}

/// Appends the G × G samples of `grid` (row-major, G = `coordinates.len()`) to `samples`
/// and returns true; returns false and appends nothing where the CPU lacks AVX2 or FMA or
/// the parts of `grid` do not fit together (then the caller evaluates it another way).
pub fn evaluate_grid_fused(
    grid: &FusedGrid<'_>,
    samples: &mut Vec<RaySample<f32>>,
    scratch: &mut FusedGridScratch,
) -> bool {
    if !fused_evaluation_available() || !parts_fit_together(grid) {
        return false;
    }
    let total_terms = grid.structure.total_terms();
    for (packed, coefficients) in [
        (&mut scratch.terms, &grid.groups.coefficients),
        (
            &mut scratch.correction_terms,
            &grid.groups.cubic_corrections,
        ),
        (
            &mut scratch.outer_zone_terms,
            &grid.groups.outer_zone_coefficients,
        ),
    ] {
        packed.clear();
        for group in coefficients.chunks_exact(total_terms.max(1)) {
            packed.extend(
                group
                    .iter()
                    .zip(&grid.products.term_values)
                    .map(|(&coefficient, &value)| PackedTerm { coefficient, value }),
            );
        }
    }
    // Entrance x depends on the column alone; lanes past the row's end repeat its last ray
    // and are dropped.
    let columns = grid.coordinates.len();
    scratch.row_x_mm.clear();
    scratch.row_x_mm.extend(
        grid.coordinates
            .iter()
            .map(|&x_p| grid.placement.entrance_mm(x_p, x_p)[0]),
    );
    let last = scratch.row_x_mm.last().copied().unwrap_or(0.0);
    scratch
        .row_x_mm
        .resize(columns.div_ceil(LANES) * LANES, last);
    samples.reserve(columns * columns);
    #[cfg(target_arch = "x86_64")]
    {
        scratch
            .values
            .resize(grid.products.value_count(), [zeroed_register(); REGISTERS]);
        // SAFETY: the CPU has AVX2 and FMA (checked above), and `parts_fit_together` checked
        // every index the kernel reads: products and term values below `value_count`, terms
        // of every group within `scratch.terms` (and `scratch.correction_terms` where the
        // blend is cubic), `total_terms` per group, and `total_terms` per outer zone within
        // `scratch.outer_zone_terms`, each outer zone's group below the group count.
        unsafe { evaluate_with_avx2_fma(grid, samples, scratch) };
        true
    }
    #[cfg(not(target_arch = "x86_64"))]
    {
        false
    }
}

/// A register of eight zeros, made without an AVX instruction.
#[cfg(target_arch = "x86_64")]
fn zeroed_register() -> __m256 {
    // SAFETY: `__m256` is eight f32, for which all-zero bytes are 0.0.
    unsafe { std::mem::zeroed() }
}

/// Whether every index the kernel reads is in range: term values and product factors
/// below the value count (factors below their own product), every power they read one the
/// kernel computes (exponent at most its input's largest), one term value per term, the
/// output ranges within the terms, and one coefficient per term of every group.
fn parts_fit_together(grid: &FusedGrid<'_>) -> bool {
    let products = grid.products;
    let total_terms = grid.structure.total_terms();
    let values = products.value_count();
    let computed = |value: u32| {
        let value = value as usize;
        value >= POWER_VALUES
            || value % POWER_SLOTS <= products.max_exponents[value / POWER_SLOTS] as usize
    };
    products.products.iter().enumerate().all(|(p, factors)| {
        factors
            .iter()
            .all(|&f| (f as usize) < POWER_VALUES + p && computed(f))
    }) && products.term_values.len() == total_terms
        && products
            .term_values
            .iter()
            .all(|&v| (v as usize) < values && computed(v))
        && products
            .max_exponents
            .iter()
            .all(|&e| (e as usize) < POWER_SLOTS)
        && grid
            .structure
            .output_term_starts
            .windows(2)
            .all(|w| w[0] <= w[1] && w[1] <= total_terms)
        && grid.groups.coefficients.len() == grid.groups.group_count() * total_terms
        && (grid.groups.cubic_corrections.is_empty()
            || grid.groups.cubic_corrections.len() == grid.groups.coefficients.len())
        && grid.groups.outer_zone_coefficients.len()
            == grid.groups.outer_zone_groups.len() * total_terms
        && grid
            .groups
            .outer_zone_groups
            .iter()
            .all(|&group| group < grid.groups.group_count())
        && grid.groups.has_linear_part.len() == grid.groups.group_count()
}

/// The kernel, compiled for AVX2 and FMA.
///
/// # Safety
/// The CPU must have AVX2 and FMA; `parts_fit_together(grid)` must hold, `scratch.values`
/// must hold `grid.products.value_count()` registers, `scratch.terms` the packed terms of
/// every group (`scratch.correction_terms` too where the blend is cubic),
/// `scratch.outer_zone_terms` those of every outer zone, and `scratch.row_x_mm` a whole
/// number of packets.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
unsafe fn evaluate_with_avx2_fma(
    grid: &FusedGrid<'_>,
    samples: &mut Vec<RaySample<f32>>,
    scratch: &mut FusedGridScratch,
) {
    let columns = grid.coordinates.len();
    let total_terms = grid.structure.total_terms();
    let starts = &grid.structure.output_term_starts;
    let values = scratch.values.as_mut_ptr();
    let one = _mm256_set1_ps(1.0);
    let minus_one = _mm256_set1_ps(-1.0);
    let zero = _mm256_setzero_ps();
    let cos = _mm256_set1_ps(grid.rotation[0]);
    let sin = _mm256_set1_ps(grid.rotation[1]);
    let cubic = !grid.groups.cubic_corrections.is_empty();
    let outer_groups = &grid.groups.outer_zone_groups;
    for input in 0..4 {
        *values.add(input * POWER_SLOTS) = [one; REGISTERS];
    }
    for &y_p in grid.coordinates {
        let y_mm = _mm256_set1_ps(grid.placement.entrance_mm(y_p, y_p)[1]);
        for start in (0..columns).step_by(LANES) {
            let mut x_mm = [zero; REGISTERS];
            for (register, x) in x_mm.iter_mut().enumerate() {
                *x = _mm256_loadu_ps(
                    scratch
                        .row_x_mm
                        .as_ptr()
                        .add(start + register * REGISTER_LANES),
                );
            }
            let mut outputs = [[zero; REGISTERS]; OUTPUT_COUNT];
            let mut corrections = [[zero; REGISTERS]; OUTPUT_COUNT];
            let mut trust = [one; REGISTERS];
            for (group, normalization) in grid.groups.normalizations.iter().enumerate() {
                let origin_x = _mm256_set1_ps(normalization.origin_mm[0]);
                let scale_x = _mm256_set1_ps(normalization.scale[0]);
                let y_p = _mm256_fmadd_ps(
                    _mm256_sub_ps(y_mm, _mm256_set1_ps(normalization.origin_mm[1])),
                    _mm256_set1_ps(normalization.scale[1]),
                    minus_one,
                );
                let y_p_squared = _mm256_mul_ps(y_p, y_p);
                let mut inputs = [[zero; REGISTERS]; 4];
                for register in 0..REGISTERS {
                    let x_p = _mm256_fmadd_ps(
                        _mm256_sub_ps(x_mm[register], origin_x),
                        scale_x,
                        minus_one,
                    );
                    let r_p = _mm256_sqrt_ps(_mm256_fmadd_ps(x_p, x_p, y_p_squared));
                    inputs[0][register] = x_p;
                    inputs[1][register] = y_p;
                    inputs[2][register] = r_p;
                    inputs[3][register] = _mm256_sub_ps(one, r_p);
                }
                for (input, value) in inputs.iter().enumerate() {
                    let base = values.add(input * POWER_SLOTS);
                    let mut power = *value;
                    for exponent in 1..=grid.products.max_exponents[input] as usize {
                        if exponent > 1 {
                            for register in 0..REGISTERS {
                                power[register] = _mm256_mul_ps(power[register], value[register]);
                            }
                        }
                        *base.add(exponent) = power;
                    }
                }
                for (p, &[a, b]) in grid.products.products.iter().enumerate() {
                    let left = &*values.add(a as usize);
                    let right = &*values.add(b as usize);
                    let mut product = [zero; REGISTERS];
                    for register in 0..REGISTERS {
                        product[register] = _mm256_mul_ps(left[register], right[register]);
                    }
                    *values.add(POWER_VALUES + p) = product;
                }
                if grid.groups.has_linear_part[group] {
                    let terms = scratch.terms.as_ptr().add(group * total_terms);
                    add_group_outputs(terms, starts, 0..OUTPUT_COUNT, values, group, &mut outputs);
                }
                if cubic {
                    // Every zone of a cubic blend is trusted only inside its domain.
                    for register in 0..REGISTERS {
                        let inside =
                            outer_zone_domain_trust(inputs[0][register], inputs[1][register]);
                        trust[register] = _mm256_min_ps(trust[register], inside);
                    }
                    let terms = scratch.correction_terms.as_ptr().add(group * total_terms);
                    add_group_outputs(
                        terms,
                        starts,
                        CUBIC_OUTPUTS,
                        values,
                        group,
                        &mut corrections,
                    );
                }
                for (outer, _) in outer_groups
                    .iter()
                    .enumerate()
                    .filter(|(_, &outer_group)| outer_group == group)
                {
                    let terms = scratch.outer_zone_terms.as_ptr().add(outer * total_terms);
                    let mut own = [[zero; REGISTERS]; OUTPUT_COUNT];
                    add_group_outputs(terms, starts, TRUST_OUTPUTS, values, 0, &mut own);
                    for register in 0..REGISTERS {
                        let zone_trust =
                            outer_zone_trust(std::array::from_fn(|o| own[o][register]));
                        trust[register] = _mm256_min_ps(trust[register], zone_trust);
                    }
                }
            }
            if cubic {
                for output in CUBIC_OUTPUTS {
                    let (sum, correction) = (&mut outputs[output], &corrections[output]);
                    for register in 0..REGISTERS {
                        sum[register] =
                            _mm256_fmadd_ps(trust[register], correction[register], sum[register]);
                    }
                }
            }
            let by_register: [[__m256; OUTPUT_COUNT]; REGISTERS] =
                std::array::from_fn(|register| std::array::from_fn(|o| outputs[o][register]));
            let mut lanes = [[0.0f32; LANES]; 6];
            for (register, output) in by_register.iter().enumerate() {
                let [stop_x, stop_y] = rotated(output[0], output[1], cos, sin);
                let [sensor_x, sensor_y] = rotated(output[2], output[3], cos, sin);
                let rho = relative_radius(output);
                for (lane_values, value) in lanes
                    .iter_mut()
                    .zip([stop_x, stop_y, sensor_x, sensor_y, output[4], rho])
                {
                    _mm256_storeu_ps(
                        lane_values.as_mut_ptr().add(register * REGISTER_LANES),
                        value,
                    );
                }
            }
            let [stop_x, stop_y, sensor_x, sensor_y, tau, rho] = &lanes;
            samples.extend((0..LANES.min(columns - start)).map(|lane| RaySample {
                stop: [stop_x[lane], stop_y[lane]],
                sensor_mm: [sensor_x[lane], sensor_y[lane]],
                tau: tau[lane],
                rho: rho[lane],
            }));
        }
    }
}

/// The outputs an outer zone's trust is found from: the squared rim ratios.
const TRUST_OUTPUTS: std::ops::Range<usize> = FIRST_RIM_RATIO_OUTPUT..OUTPUT_COUNT;

/// Adds one group's sums of the outputs in `outputs_range` to `sums` (or sets them, for
/// group 0): per output, its terms of `terms` as one chain of fused multiply-adds over the
/// monomial values `values`.
///
/// # Safety
/// The CPU must have AVX2 and FMA; `terms` must hold the group's `total_terms` packed terms
/// and every value they name must be within `values`.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
unsafe fn add_group_outputs(
    terms: *const PackedTerm,
    starts: &[usize],
    outputs_range: std::ops::Range<usize>,
    values: *const Packet,
    group: usize,
    sums: &mut [Packet; OUTPUT_COUNT],
) {
    let zero = _mm256_setzero_ps();
    for output in outputs_range {
        let mut partial = [zero; REGISTERS];
        for term in starts[output]..starts[output + 1] {
            let PackedTerm { coefficient, value } = *terms.add(term);
            let coefficient = _mm256_set1_ps(coefficient);
            let monomial = &*values.add(value as usize);
            for register in 0..REGISTERS {
                partial[register] =
                    _mm256_fmadd_ps(coefficient, monomial[register], partial[register]);
            }
        }
        for register in 0..REGISTERS {
            sums[output][register] = if group == 0 {
                partial[register]
            } else {
                _mm256_add_ps(sums[output][register], partial[register])
            };
        }
    }
}

/// An outer zone's trust in each lane from its own outputs (`crate::zone_blend_evaluation::
/// outer_zone_trust`): (1 + band − largest ρ²) / band within [0, 1], 0 where a ratio is NaN.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
fn outer_zone_trust(outputs: [__m256; OUTPUT_COUNT]) -> __m256 {
    use crate::zone_blend_evaluation::OUTER_ZONE_TRUST_BAND;
    let mut largest = outputs[FIRST_RIM_RATIO_OUTPUT];
    let mut unordered = _mm256_cmp_ps(largest, largest, _CMP_UNORD_Q);
    for &ratio in &outputs[FIRST_RIM_RATIO_OUTPUT + 1..] {
        largest = _mm256_max_ps(largest, ratio);
        unordered = _mm256_or_ps(unordered, _mm256_cmp_ps(ratio, ratio, _CMP_UNORD_Q));
    }
    let trust = _mm256_mul_ps(
        _mm256_sub_ps(
            _mm256_set1_ps((1.0 + OUTER_ZONE_TRUST_BAND) as f32),
            largest,
        ),
        _mm256_set1_ps((1.0 / OUTER_ZONE_TRUST_BAND) as f32),
    );
    let clamped = _mm256_min_ps(
        _mm256_max_ps(trust, _mm256_setzero_ps()),
        _mm256_set1_ps(1.0),
    );
    _mm256_blendv_ps(clamped, _mm256_setzero_ps(), unordered)
}

/// The trust in each lane from a zone's normalized coordinates
/// (`crate::zone_blend_evaluation::outer_zone_domain_trust`): (1 + margin − max(|x_p|, |y_p|))
/// / margin within [0, 1].
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
fn outer_zone_domain_trust(x_p: __m256, y_p: __m256) -> __m256 {
    use crate::zone_blend_evaluation::OUTER_ZONE_DOMAIN_MARGIN;
    let sign = _mm256_set1_ps(-0.0);
    let (x, y) = (_mm256_andnot_ps(sign, x_p), _mm256_andnot_ps(sign, y_p));
    // |y| where it is the larger, else |x| (NaN included), as the scalar rule chooses.
    let farther = _mm256_blendv_ps(x, y, _mm256_cmp_ps(y, x, _CMP_GT_OQ));
    let trust = _mm256_mul_ps(
        _mm256_sub_ps(
            _mm256_set1_ps((1.0 + OUTER_ZONE_DOMAIN_MARGIN) as f32),
            farther,
        ),
        _mm256_set1_ps((1.0 / OUTER_ZONE_DOMAIN_MARGIN) as f32),
    );
    _mm256_min_ps(
        _mm256_max_ps(trust, _mm256_setzero_ps()),
        _mm256_set1_ps(1.0),
    )
}

/// (x, y) rotated by (cos φ, sin φ) in each lane, each product and sum rounded, as
/// `grid_evaluation` rotates a sample.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
fn rotated(x: __m256, y: __m256, cos: __m256, sin: __m256) -> [__m256; 2] {
    [
        _mm256_sub_ps(_mm256_mul_ps(cos, x), _mm256_mul_ps(sin, y)),
        _mm256_add_ps(_mm256_mul_ps(sin, x), _mm256_mul_ps(cos, y)),
    ]
}

/// ρ of each lane: √max(ρ²_k, 0), the largest squared rim ratio chosen as
/// `largest_rim_ratio_squared` chooses it (a NaN ratio replaces the largest so far).
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
fn relative_radius(outputs: &[__m256; OUTPUT_COUNT]) -> __m256 {
    let mut largest = outputs[FIRST_RIM_RATIO_OUTPUT];
    for &ratio in &outputs[FIRST_RIM_RATIO_OUTPUT + 1..] {
        let replaces = _mm256_or_ps(
            _mm256_cmp_ps(ratio, largest, _CMP_GT_OQ),
            _mm256_cmp_ps(ratio, ratio, _CMP_UNORD_Q),
        );
        largest = _mm256_blendv_ps(largest, ratio, replaces);
    }
    let negative = _mm256_cmp_ps(largest, _mm256_setzero_ps(), _CMP_LT_OQ);
    _mm256_blendv_ps(_mm256_sqrt_ps(largest), _mm256_setzero_ps(), negative)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::test_tables::ghost_table_with_moving_domains;
    use crate::zone_interpolation::{zone_weights, InterpolationMode};
    use flarefit_schemas::coefficient_table::{largest_rim_ratio_squared, SamplingDomain};

    /// ρ in lanes is the scalar rule's: the largest squared ratio (a NaN one wins), 0 below
    /// 0, else its root.
    #[test]
    fn lane_relative_radius_follows_the_scalar_rule() {
        if !fused_evaluation_available() {
            eprintln!("skipped: this CPU has no AVX2 and FMA");
            return;
        }
        let nan = f32::NAN;
        let cases: [[f32; 4]; 8] = [
            [0.25, 0.81, 0.0, 0.5],
            [-0.2, -0.1, -0.3, -0.05],
            [nan, 0.3, 0.2, 0.1],
            [0.3, nan, 0.2, 0.1],
            [0.3, 0.2, 0.1, nan],
            [1.44, 1.21, 2.25, 0.0],
            [0.0, -0.0, 0.0, 0.0],
            [f32::INFINITY, 0.5, 0.5, 0.5],
        ];
        let mut outputs = [[0.0f32; REGISTER_LANES]; OUTPUT_COUNT];
        for (lane, ratios) in cases.iter().enumerate() {
            for (k, &ratio) in ratios.iter().enumerate() {
                outputs[5 + k][lane] = ratio;
            }
        }
        // SAFETY: the CPU has AVX2 and FMA (checked above).
        let lanes = unsafe {
            let registers: [__m256; OUTPUT_COUNT] =
                std::array::from_fn(|o| _mm256_loadu_ps(outputs[o].as_ptr()));
            let mut lanes = [0.0f32; REGISTER_LANES];
            _mm256_storeu_ps(lanes.as_mut_ptr(), relative_radius(&registers));
            lanes
        };
        for (lane, ratios) in cases.iter().enumerate() {
            let mut ray = [0.0f32; OUTPUT_COUNT];
            ray[5..].copy_from_slice(ratios);
            let squared = largest_rim_ratio_squared(&ray);
            let expected = if squared < 0.0 { 0.0 } else { squared.sqrt() };
            assert_eq!(lanes[lane].to_bits(), expected.to_bits(), "{ratios:?}");
        }
    }

    /// Parts that do not fit together (coefficients for another term count) are refused
    /// and nothing is written.
    #[test]
    fn parts_that_do_not_fit_are_refused_without_writing() {
        let ghost = ghost_table_with_moving_domains();
        let structure = GhostStructure::of(&ghost);
        let products = MonomialProducts::of(&structure);
        let mut groups = NormalizationGroups::default();
        crate::normalization_groups::group_zones_by_normalization(
            &ghost,
            &zone_weights(&[0.0, 1.0, 2.0], 0.5, InterpolationMode::Linear),
            0,
            &mut groups,
            &mut Vec::new(),
        );
        groups.coefficients.pop();
        let coordinates = [-1.0f32, 0.0, 1.0];
        let grid = FusedGrid {
            structure: &structure,
            products: &products,
            groups: &groups,
            placement: DomainPlacement::of(&SamplingDomain {
                x_min_mm: -1.0,
                x_max_mm: 1.0,
                y_min_mm: -1.0,
                y_max_mm: 1.0,
            }),
            coordinates: &coordinates,
            rotation: [1.0, 0.0],
        };
        let mut samples = Vec::new();
        assert!(!evaluate_grid_fused(
            &grid,
            &mut samples,
            &mut FusedGridScratch::default()
        ));
        assert!(samples.is_empty());
    }
}
