// Stage 2: evaluate the G × G ray grid of every (light, ghost, wavelength) slot. Mirrors
// `zone_blend_evaluation.rs`, `monomial_evaluation.rs` and `cpu_evaluator.rs`: the grid
// spans the blended domain; at each grid ray's entrance point every zone of the blend with
// a non-zero weight evaluates its own polynomials in its own normalized coordinates (the
// powers of each input once, each distinct monomial once from them, every output's terms
// reusing them) and the outputs are blended with the zone weights, a cubic blend's weighed
// by the ray's trust in its zones (the outer zones' rims, every zone's domain); positions are rotated by the light's azimuth. One invocation per (ray, slot, light).

// Largest exponent + 1 (the table format's bound is 15).
const POWER_SLOTS: u32 = 16u;
// Most distinct monomials per ghost on the GPU (checked when the table is uploaded).
const MAX_MONOMIALS: u32 = 144u;

@group(0) @binding(0) var<uniform> frame: Frame;
@group(0) @binding(1) var<storage, read> lights: array<LightParameters>;
@group(0) @binding(2) var<storage, read> ghost_words: array<u32>;
@group(0) @binding(3) var<storage, read> monomials: array<u32>;
@group(0) @binding(4) var<storage, read> term_monomials: array<u32>;
@group(0) @binding(5) var<storage, read> coefficients: array<f32>;
@group(0) @binding(6) var<storage, read_write> rays: array<Ray>;
@group(0) @binding(7) var<storage, read> domains: array<vec4<f32>>;

// Squared rim ratio past 1 over which an outer zone's trust falls to 0
// (`OUTER_ZONE_TRUST_BAND`, 1/32).
const OUTER_ZONE_TRUST_BAND: f32 = 0.03125;

// An outer zone's trust at a ray from its own outputs (`outer_zone_trust`):
// (1 + band − largest ρ²) / band within [0, 1].
fn outer_zone_trust(outputs: array<f32, OUTPUT_COUNT>) -> f32 {
    // The largest ratio as `largest_rim_ratio_squared` chooses it: a NaN ratio replaces the
    // largest so far (WGSL's max leaves NaN to the implementation), and then gives trust 0.
    var largest = outputs[5];
    for (var ratio = 6u; ratio < OUTPUT_COUNT; ratio = ratio + 1u) {
        if (outputs[ratio] > largest || outputs[ratio] != outputs[ratio]) {
            largest = outputs[ratio];
        }
    }
    return unit_clamped(((1.0 + OUTER_ZONE_TRUST_BAND) - largest) * (1.0 / OUTER_ZONE_TRUST_BAND));
}

// Normalized distance past a zone's domain edge over which the cubic's trust in it falls
// to 0 (`OUTER_ZONE_DOMAIN_MARGIN`, 1/16; every zone of a cubic blend).
const OUTER_ZONE_DOMAIN_MARGIN: f32 = 0.0625;

// The trust in a zone at a ray from its normalized coordinates (`outer_zone_domain_trust`).
fn outer_zone_domain_trust(x_p: f32, y_p: f32) -> f32 {
    // |y_p| where it is the larger, else |x_p| (NaN included), as the CPU rule chooses.
    var farther = abs(x_p);
    if (abs(y_p) > farther) {
        farther = abs(y_p);
    }
    return unit_clamped(((1.0 + OUTER_ZONE_DOMAIN_MARGIN) - farther) * (1.0 / OUTER_ZONE_DOMAIN_MARGIN));
}

// `value` clamped to [0, 1], 0 for NaN (`clamped_to_unit`; WGSL's clamp leaves NaN to the
// implementation).
fn unit_clamped(value: f32) -> f32 {
    if (value >= 1.0) {
        return 1.0;
    }
    if (value > 0.0) {
        return value;
    }
    return 0.0;
}

@compute @workgroup_size(64)
fn main(@builtin(global_invocation_id) id: vec3<u32>) {
    let n = frame.grid_size;
    let ray_index = id.x;
    let local_slot = id.y;
    let slot = frame.slot_base + local_slot;
    let light_index = id.z;
    if (ray_index >= n * n || local_slot >= frame.batch_slot_count || slot >= frame.slot_count
        || light_index >= frame.light_count) {
        return;
    }
    let ghost = slot / frame.wavelength_count;
    let wavelength = slot % frame.wavelength_count;
    let base = ghost * GHOST_STRIDE;
    let total_terms = ghost_words[base + 1u];
    let per_zone = frame.wavelength_count * total_terms;
    let coefficient_base = ghost_words[base] + wavelength * total_terms;
    let monomial_offset = ghost_words[base + 3u];
    let monomial_count = ghost_words[base + 4u];
    let term_offset = ghost_words[base + 5u];
    let max_exponents = ghost_words[base + 16u];
    let domain_offset = ghost_words[base + 17u];
    let light = lights[light_index];

    // The entrance point of this grid ray, on the blended domain (x_min, x_max, y_min, y_max).
    let blended_domain = light.domain_weights.x * domains[domain_offset + light.domain_zones.x]
        + light.domain_weights.y * domains[domain_offset + light.domain_zones.y];
    let step = 2.0 / f32(n - 1u);
    let grid_x = f32(ray_index % n) * step - 1.0;
    let grid_y = f32(ray_index / n) * step - 1.0;
    let entrance_x = blended_domain.x + (grid_x + 1.0) * (0.5 * (blended_domain.y - blended_domain.x));
    let entrance_y = blended_domain.z + (grid_y + 1.0) * (0.5 * (blended_domain.w - blended_domain.z));

    // Every zone of the blend with a weight (cubic) or a fallback weight (linear) evaluates
    // its own outputs; the outer zones of a cubic blend (fallback weight 0) set the ray's
    // trust in them.
    var zone_outputs: array<array<f32, OUTPUT_COUNT>, 4>;
    var trust = 1.0;
    let cubic = any(light.weights != light.fallback_weights);
    for (var k = 0u; k < 4u; k = k + 1u) {
        let weight = light.weights[k];
        let fallback = light.fallback_weights[k];
        if (weight == 0.0 && fallback == 0.0) {
            continue;
        }
        let zone = light.zones[k];
        let zone_domain = domains[domain_offset + zone];
        let x_p = (entrance_x - zone_domain.x) * (2.0 / (zone_domain.y - zone_domain.x)) - 1.0;
        let y_p = (entrance_y - zone_domain.z) * (2.0 / (zone_domain.w - zone_domain.z)) - 1.0;
        let r_p = sqrt(x_p * x_p + y_p * y_p);
        let inputs = array<f32, 4>(x_p, y_p, r_p, 1.0 - r_p);

        var powers: array<f32, 64>;
        for (var input = 0u; input < 4u; input = input + 1u) {
            let highest = (max_exponents >> (8u * input)) & 0xffu;
            powers[input * POWER_SLOTS] = 1.0;
            for (var e = 1u; e <= highest; e = e + 1u) {
                powers[input * POWER_SLOTS + e] = powers[input * POWER_SLOTS + e - 1u] * inputs[input];
            }
        }
        var values: array<f32, 144>;
        for (var m = 0u; m < monomial_count; m = m + 1u) {
            let packed = monomials[monomial_offset + m];
            values[m] = powers[packed & 0xffu]
                * powers[POWER_SLOTS + ((packed >> 8u) & 0xffu)]
                * powers[2u * POWER_SLOTS + ((packed >> 16u) & 0xffu)]
                * powers[3u * POWER_SLOTS + (packed >> 24u)];
        }
        let zone_base = coefficient_base + zone * per_zone;
        // A dark zone (every τ coefficient 0) is trusted nowhere.
        var dark = true;
        for (var output = 0u; output < OUTPUT_COUNT; output = output + 1u) {
            // An outer zone (fallback weight 0) weighs only in the sensor position, and its
            // τ and rim ratios decide its trust; its stop outputs are not needed.
            if (fallback == 0.0 && output < 2u) {
                continue;
            }
            var sum = 0.0;
            let first = ghost_words[base + 6u + output];
            let last = ghost_words[base + 7u + output];
            for (var term = first; term < last; term = term + 1u) {
                let coefficient = coefficients[zone_base + term];
                if (output == 4u && coefficient != 0.0) {
                    dark = false;
                }
                sum = sum + coefficient * values[term_monomials[term_offset + term]];
            }
            zone_outputs[k][output] = sum;
        }
        // In a cubic blend every zone is trusted only inside its domain, and an outer zone
        // only where it draws the ray.
        if (cubic) {
            trust = min(trust, outer_zone_domain_trust(x_p, y_p));
        }
        if (fallback == 0.0) {
            var zone_trust = 0.0;
            if (!dark) {
                zone_trust = outer_zone_trust(zone_outputs[k]);
            }
            trust = min(trust, zone_trust);
        }
    }
    var outputs = array<f32, OUTPUT_COUNT>(0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0);
    for (var k = 0u; k < 4u; k = k + 1u) {
        let weight = light.weights[k];
        let fallback = light.fallback_weights[k];
        if (weight == 0.0 && fallback == 0.0) {
            continue;
        }
        var blend_weight = weight;
        if (weight != fallback) {
            blend_weight = fallback + trust * (weight - fallback);
        }
        // The cubic blends the sensor position (outputs 2 and 3); the others blend linearly.
        for (var output = 0u; output < OUTPUT_COUNT; output = output + 1u) {
            var output_weight = fallback;
            if (output == 2u || output == 3u) {
                output_weight = blend_weight;
            }
            outputs[output] = outputs[output] + output_weight * zone_outputs[k][output];
        }
    }
    let c = lights[light_index].rotation.x;
    let s = lights[light_index].rotation.y;
    var ray: Ray;
    ray.stop = vec2<f32>(c * outputs[0] - s * outputs[1], s * outputs[0] + c * outputs[1]);
    ray.sensor_mm = vec2<f32>(c * outputs[2] - s * outputs[3], s * outputs[2] + c * outputs[3]);
    ray.tau = outputs[4];
    // ρ is the root of the largest squared rim ratio, taken here rather than fitted
    // (`relative_radius_of`).
    ray.rho = sqrt(max(max(max(outputs[5], outputs[6]), max(outputs[7], outputs[8])), 0.0));
    rays[(light_index * frame.batch_slot_count + local_slot) * n * n + ray_index] = ray;
}
