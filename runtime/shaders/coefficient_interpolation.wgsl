// Stage 1: blend each ghost's coefficients between zones for every light, and its sampling
// domain (linearly). Mirrors `coefficient_interpolation.rs`:
// blended[k] = ((w0·c[z0][k] + w1·c[z1][k]) + w2·c[z2][k]) + w3·c[z3][k],
// k over the ghost's wavelengths × terms. One invocation per (k, ghost, light).


@group(0) @binding(0) var<uniform> frame: Frame;
@group(0) @binding(1) var<storage, read> lights: array<LightParameters>;
@group(0) @binding(2) var<storage, read> ghost_words: array<u32>;
@group(0) @binding(3) var<storage, read> coefficients: array<f32>;
@group(0) @binding(4) var<storage, read> domains: array<vec4<f32>>;
@group(0) @binding(5) var<storage, read_write> blended: array<f32>;
@group(0) @binding(6) var<storage, read_write> blended_domains: array<vec4<f32>>;

@compute @workgroup_size(64)
fn main(@builtin(global_invocation_id) id: vec3<u32>) {
    let ghost = id.y;
    let light_index = id.z;
    if (ghost >= frame.ghost_count || light_index >= frame.light_count) {
        return;
    }
    let base = ghost * GHOST_STRIDE;
    let coefficient_offset = ghost_words[base];
    let total_terms = ghost_words[base + 1u];
    let per_zone = frame.wavelength_count * total_terms;
    let k = id.x;
    let light = lights[light_index];
    if (k < per_zone) {
        var value = 0.0;
        for (var j = 0u; j < 4u; j = j + 1u) {
            value = value + light.weights[j] * coefficients[coefficient_offset + light.zones[j] * per_zone + k];
        }
        blended[light_index * frame.blended_stride + ghost_words[base + 2u] + k] = value;
    }
    if (k == 0u) {
        let domain_offset = ghost_words[base + 17u];
        let first = domains[domain_offset + light.domain_zones.x];
        let second = domains[domain_offset + light.domain_zones.y];
        blended_domains[light_index * frame.ghost_count + ghost] =
            light.domain_weights.x * first + light.domain_weights.y * second;
    }
}
