// Stage 1: blend each ghost's sampling domain between zones for every light (linearly,
// `interpolate_domain` in `coefficient_interpolation.rs`):
// blended = domain_weights.x · d[domain_zones.x] + domain_weights.y · d[domain_zones.y],
// (x_min, x_max, y_min, y_max) in entrance-plane mm. Read by `ghost_raster.wgsl` and
// `tiled_frame_primitives.wgsl`. Coefficients are not blended: `grid_evaluation.wgsl`
// evaluates each zone of the blend itself. One invocation per (ghost, light).


@group(0) @binding(0) var<uniform> frame: Frame;
@group(0) @binding(1) var<storage, read> lights: array<LightParameters>;
@group(0) @binding(2) var<storage, read> ghost_words: array<u32>;
@group(0) @binding(3) var<storage, read> domains: array<vec4<f32>>;
@group(0) @binding(4) var<storage, read_write> blended_domains: array<vec4<f32>>;

@compute @workgroup_size(64)
fn main(@builtin(global_invocation_id) id: vec3<u32>) {
    let ghost = id.x;
    let light_index = id.y;
    if (ghost >= frame.ghost_count || light_index >= frame.light_count) {
        return;
    }
    let light = lights[light_index];
    let domain_offset = ghost_words[ghost * GHOST_STRIDE + 17u];
    let first = domains[domain_offset + light.domain_zones.x];
    let second = domains[domain_offset + light.domain_zones.y];
    blended_domains[light_index * frame.ghost_count + ghost] =
        light.domain_weights.x * first + light.domain_weights.y * second;
}
