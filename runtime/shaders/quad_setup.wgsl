// Stage 3: the flux-conserving gain of every quad (2 × 2 neighbourhood) of every ray grid,
// and the counts of degenerate, folded and culled quads. Mirrors `quad_setup.rs`.
// One invocation per (quad, slot of the batch, light).

// counters: 0 quads, 1 drawn, 2 degenerate, 3 folded, 4 culled.
@group(0) @binding(0) var<uniform> frame: Frame;
@group(0) @binding(1) var<storage, read> rays: array<Ray>;
@group(0) @binding(2) var<storage, read_write> gains: array<f32>;
@group(0) @binding(3) var<storage, read_write> counters: array<atomic<u32>, 5>;

fn signed_triangle_area(a: vec2<f32>, b: vec2<f32>, c: vec2<f32>) -> f32 {
    return 0.5 * ((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x));
}

fn is_finite(v: f32) -> bool {
    // NaN fails both comparisons; infinities exceed the largest finite f32.
    return abs(v) <= 3.4028234e38;
}

@compute @workgroup_size(64)
fn main(@builtin(global_invocation_id) id: vec3<u32>) {
    let n = frame.grid_size;
    let cells = n - 1u;
    let quad = id.x;
    let local_slot = id.y;
    let light_index = id.z;
    if (quad >= cells * cells || local_slot >= frame.batch_slot_count || light_index >= frame.light_count) {
        return;
    }
    let row = quad / cells;
    let column = quad % cells;
    let grid = light_index * frame.batch_slot_count + local_slot;
    let grid_base = grid * n * n;
    let first = grid_base + row * n + column;
    let corners = array<Ray, 4>(rays[first], rays[first + 1u], rays[first + n + 1u], rays[first + n]);
    var finite = true;
    var all_clipped = true;
    var all_dark = true;
    for (var k = 0u; k < 4u; k = k + 1u) {
        let r = corners[k];
        finite = finite && is_finite(r.sensor_mm.x) && is_finite(r.sensor_mm.y) && is_finite(r.stop.x)
            && is_finite(r.stop.y) && is_finite(r.tau) && is_finite(r.rho);
        all_clipped = all_clipped && r.rho >= 1.0;
        all_dark = all_dark && r.tau <= 0.0;
    }
    let output_index = grid * cells * cells + quad;
    atomicAdd(&counters[0], 1u);
    if (!finite || all_clipped || all_dark) {
        gains[output_index] = 0.0;
        atomicAdd(&counters[4], 1u);
        return;
    }
    let a1 = signed_triangle_area(corners[0].sensor_mm, corners[1].sensor_mm, corners[2].sensor_mm);
    let a2 = signed_triangle_area(corners[0].sensor_mm, corners[2].sensor_mm, corners[3].sensor_mm);
    let area = abs(a1) + abs(a2);
    if (a1 * a2 < 0.0) {
        atomicAdd(&counters[3], 1u);
    } else if (area < frame.min_quad_area_mm2) {
        atomicAdd(&counters[2], 1u);
    }
    atomicAdd(&counters[1], 1u);
    gains[output_index] = 1.0 / max(area, frame.min_quad_area_mm2);
}
