// Tiled stage 1 (primitives): the quad of every 2 × 2 neighbourhood of every ray grid,
// kept unless the baseline culls it (a corner not finite, every corner ρ ≥ 1, or every
// corner τ ≤ 0), with the flux-conserving gain of quad_setup.rs, written as a level-0
// TiledQuad (corners in pixels, colour = slot flux × gain) into a compacted list through an
// atomic counter (so the order differs from the CPU mirror, primitives.rs + merge.rs with
// merging off). Quads beyond `capacity` are counted, not written: the host reports the
// overflow. One invocation per (cell, grid), flattened over a 2D dispatch.

struct Primitives {
    grid_size: u32,
    slot_count: u32,
    capacity: u32,
    padding: u32,
    mm_per_pixel: f32,
    centre_x: f32,
    centre_y: f32,
    min_quad_area_mm2: f32,
}

// counters: 0 quads kept (written or not), 1 quads considered, 2 degenerate, 3 folded,
// 4 culled.
@group(0) @binding(0) var<uniform> primitives: Primitives;
@group(0) @binding(1) var<storage, read> rays: array<Ray>;
@group(0) @binding(2) var<storage, read> slot_flux: array<vec4<f32>>;
@group(0) @binding(3) var<storage, read_write> quads: array<TiledQuad>;
@group(0) @binding(4) var<storage, read_write> counters: array<atomic<u32>, 5>;

fn signed_triangle_area(a: vec2<f32>, b: vec2<f32>, c: vec2<f32>) -> f32 {
    return 0.5 * ((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x));
}

fn to_pixel(sensor_mm: vec2<f32>) -> vec2<f32> {
    return vec2<f32>(
        primitives.centre_x + sensor_mm.x / primitives.mm_per_pixel,
        primitives.centre_y - sensor_mm.y / primitives.mm_per_pixel,
    );
}

@compute @workgroup_size(64)
fn main(
    @builtin(global_invocation_id) id: vec3<u32>,
    @builtin(num_workgroups) groups: vec3<u32>,
) {
    let n = primitives.grid_size;
    let cells = n - 1u;
    let index = flat_index(id, groups);
    if (index >= cells * cells * primitives.slot_count) {
        return;
    }
    let slot = index / (cells * cells);
    let cell = index % (cells * cells);
    let row = cell / cells;
    let column = cell % cells;
    let first = slot * n * n + row * n + column;
    let corners = array<Ray, 4>(rays[first], rays[first + 1u], rays[first + n + 1u], rays[first + n]);
    var finite = true;
    var all_clipped = true;
    var all_dark = true;
    for (var k = 0u; k < 4u; k++) {
        let r = corners[k];
        finite = finite && is_finite_f32(r.sensor_mm.x) && is_finite_f32(r.sensor_mm.y)
            && is_finite_f32(r.stop.x) && is_finite_f32(r.stop.y) && is_finite_f32(r.tau)
            && is_finite_f32(r.rho);
        all_clipped = all_clipped && r.rho >= 1.0;
        all_dark = all_dark && r.tau <= 0.0;
    }
    atomicAdd(&counters[1], 1u);
    if (!finite || all_clipped || all_dark) {
        atomicAdd(&counters[4], 1u);
        return;
    }
    let a1 = signed_triangle_area(corners[0].sensor_mm, corners[1].sensor_mm, corners[2].sensor_mm);
    let a2 = signed_triangle_area(corners[0].sensor_mm, corners[2].sensor_mm, corners[3].sensor_mm);
    let area = abs(a1) + abs(a2);
    var flags = 0u;
    if (a1 * a2 < 0.0) {
        flags = 1u;
        atomicAdd(&counters[3], 1u);
    } else if (area < primitives.min_quad_area_mm2) {
        atomicAdd(&counters[2], 1u);
    }
    let gain = 1.0 / max(area, primitives.min_quad_area_mm2);
    let at = atomicAdd(&counters[0], 1u);
    if (at >= primitives.capacity) {
        return;
    }
    var quad: TiledQuad;
    for (var k = 0u; k < 4u; k++) {
        let r = corners[k];
        quad.corners[k] = to_pixel(r.sensor_mm);
        quad.attributes[k] = vec4<f32>(r.tau, r.rho, r.stop.x, r.stop.y);
    }
    quad.colour = vec4<f32>(slot_flux[slot].xyz * gain, 0.0);
    quad.slot = slot;
    quad.level = 0u;
    quad.origin = vec2<u32>(row, column);
    quad.flags = flags;
    quad.padding0 = 0u;
    quad.padding1 = 0u;
    quad.padding2 = 0u;
    quads[at] = quad;
}
