// Tiled stage 2 (merging), fused with stage 1 for the merged frame: three entry points over
// every grid, dispatched in order. `mark` (per cell): whether the level-0 quad may merge
// (regular, and its four rays valid and unmasked: ρ fade and iris weight exactly 1).
// `merge_level` (per 2 × 2 block of level `level`, once per level): the block merges when
// its four children did, the two edges along each side agree within γ on the sensor, and
// the merged quad is regular. `emit` (per cell): the cell's quad at its highest merged level,
// written once by the cell at its corner v0, colour = slot flux × 4ᵏ cells × gain, into a
// compacted list through an atomic counter (order differs from the CPU mirror, merge.rs);
// quads beyond `capacity` are counted, not written, and the host reports the overflow.

struct Merge {
    grid_size: u32,
    slot_count: u32,
    capacity: u32,
    level: u32,
    level_count: u32,
    cells: u32,
    blades: u32,
    padding0: u32,
    mm_per_pixel: f32,
    centre_x: f32,
    centre_y: f32,
    min_quad_area_mm2: f32,
    cos_gamma: f32,
    rotation_rad: f32,
    roundness: f32,
    opening: f32,
    iris_softness: f32,
    rho_fade_width: f32,
    padding1: f32,
    padding2: f32,
    // Offset of level k's flags (k = 0..7) in `flags`, four per vector.
    level_base: array<vec4<u32>, 2>,
}

// counters: 0 quads emitted (written or not), 1..7 blocks merged at level k, 8 level-0 quads
// considered, 9 degenerate, 10 folded, 11 culled.
@group(0) @binding(0) var<uniform> merge: Merge;
@group(0) @binding(1) var<storage, read> rays: array<Ray>;
@group(0) @binding(2) var<storage, read> slot_flux: array<vec4<f32>>;
@group(0) @binding(3) var<storage, read_write> quads: array<TiledQuad>;
@group(0) @binding(4) var<storage, read_write> counters: array<atomic<u32>, 16>;
@group(0) @binding(5) var<storage, read_write> flags: array<u32>;

const REGULAR: u32 = 0u;
const DEGENERATE: u32 = 1u;
const FOLDED: u32 = 2u;
const CULLED: u32 = 3u;

fn level_base(k: u32) -> u32 {
    return merge.level_base[k / 4u][k % 4u];
}

fn ray_at(slot: u32, row: u32, column: u32) -> Ray {
    let n = merge.grid_size;
    return rays[slot * n * n + row * n + column];
}

fn signed_triangle_area(a: vec2<f32>, b: vec2<f32>, c: vec2<f32>) -> f32 {
    return 0.5 * ((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x));
}

// The corner rays v0..v3 of the quad of `size` cells with corner v0 at (row, column).
fn quad_corners(slot: u32, row: u32, column: u32, size: u32) -> array<Ray, 4> {
    return array<Ray, 4>(
        ray_at(slot, row, column),
        ray_at(slot, row, column + size),
        ray_at(slot, row + size, column + size),
        ray_at(slot, row + size, column),
    );
}

// (kind, gain) of a quad, as quad_setup.rs.
fn corner_gain(corners: array<Ray, 4>) -> vec2<f32> {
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
    if (!finite || all_clipped || all_dark) {
        return vec2<f32>(f32(CULLED), 0.0);
    }
    let a1 = signed_triangle_area(corners[0].sensor_mm, corners[1].sensor_mm, corners[2].sensor_mm);
    let a2 = signed_triangle_area(corners[0].sensor_mm, corners[2].sensor_mm, corners[3].sensor_mm);
    let area = abs(a1) + abs(a2);
    var kind = REGULAR;
    if (a1 * a2 < 0.0) {
        kind = FOLDED;
    } else if (area < merge.min_quad_area_mm2) {
        kind = DEGENERATE;
    }
    return vec2<f32>(f32(kind), 1.0 / max(area, merge.min_quad_area_mm2));
}

fn smooth_step(t: f32) -> f32 {
    let c = clamp(t, 0.0, 1.0);
    return c * c * (3.0 - 2.0 * c);
}

fn edge_radius(angle: f32) -> f32 {
    if (merge.blades < 3u) {
        return merge.opening;
    }
    let sector = 2.0 * 3.14159265358979 / f32(merge.blades);
    let relative = angle - merge.rotation_rad;
    let within = relative - floor(relative / sector) * sector - 0.5 * sector;
    let polygon = cos(0.5 * sector) / cos(within);
    return merge.opening * (polygon + merge.roundness * (1.0 - polygon));
}

// Valid (finite outputs, τ > 0, ρ < 1) and neither the ρ fade nor the iris dims it.
fn ray_is_unmasked(r: Ray) -> bool {
    let finite = is_finite_f32(r.sensor_mm.x) && is_finite_f32(r.sensor_mm.y)
        && is_finite_f32(r.stop.x) && is_finite_f32(r.stop.y);
    if (!(finite && r.tau > 0.0 && r.rho < 1.0)) {
        return false;
    }
    let rho_weight = smooth_step((1.0 - r.rho) / merge.rho_fade_width);
    let radius = sqrt(r.stop.x * r.stop.x + r.stop.y * r.stop.y);
    let iris_weight = smooth_step((edge_radius(atan2(r.stop.y, r.stop.x)) - radius) / merge.iris_softness);
    return rho_weight == 1.0 && iris_weight == 1.0;
}

fn edges_agree(first: vec2<f32>, second: vec2<f32>) -> bool {
    let dot_product = first.x * second.x + first.y * second.y;
    let lengths = sqrt(first.x * first.x + first.y * first.y) * sqrt(second.x * second.x + second.y * second.y);
    return lengths > 0.0 && dot_product >= merge.cos_gamma * lengths;
}

fn side_agrees(slot: u32, row: u32, column: u32, a: vec2<u32>, b: vec2<u32>, c: vec2<u32>) -> bool {
    let pa = ray_at(slot, row + a.x, column + a.y).sensor_mm;
    let pb = ray_at(slot, row + b.x, column + b.y).sensor_mm;
    let pc = ray_at(slot, row + c.x, column + c.y).sensor_mm;
    return edges_agree(pb - pa, pc - pb);
}

@compute @workgroup_size(64)
fn mark(@builtin(global_invocation_id) id: vec3<u32>, @builtin(num_workgroups) groups: vec3<u32>) {
    let cells = merge.cells;
    let index = flat_index(id, groups);
    if (index >= cells * cells * merge.slot_count) {
        return;
    }
    let slot = index / (cells * cells);
    let cell = index % (cells * cells);
    let row = cell / cells;
    let column = cell % cells;
    let corners = quad_corners(slot, row, column, 1u);
    var mergeable = u32(corner_gain(corners).x) == REGULAR;
    for (var k = 0u; k < 4u; k++) {
        mergeable = mergeable && ray_is_unmasked(corners[k]);
    }
    flags[level_base(0u) + index] = select(0u, 1u, mergeable);
}

@compute @workgroup_size(64)
fn merge_level(@builtin(global_invocation_id) id: vec3<u32>, @builtin(num_workgroups) groups: vec3<u32>) {
    let level = merge.level;
    let side = merge.cells >> level;
    let below_side = merge.cells >> (level - 1u);
    let index = flat_index(id, groups);
    if (index >= side * side * merge.slot_count) {
        return;
    }
    let slot = index / (side * side);
    let block = index % (side * side);
    let i = block / side;
    let j = block % side;
    let below = level_base(level - 1u) + slot * below_side * below_side;
    let children = flags[below + (2u * i) * below_side + 2u * j] != 0u
        && flags[below + (2u * i) * below_side + 2u * j + 1u] != 0u
        && flags[below + (2u * i + 1u) * below_side + 2u * j] != 0u
        && flags[below + (2u * i + 1u) * below_side + 2u * j + 1u] != 0u;
    var merged = false;
    if (children) {
        let s = 1u << (level - 1u);
        let row = 2u * i * s;
        let column = 2u * j * s;
        let straight = side_agrees(slot, row, column, vec2<u32>(0u, 0u), vec2<u32>(0u, s), vec2<u32>(0u, 2u * s))
            && side_agrees(slot, row, column, vec2<u32>(0u, 2u * s), vec2<u32>(s, 2u * s), vec2<u32>(2u * s, 2u * s))
            && side_agrees(slot, row, column, vec2<u32>(2u * s, 0u), vec2<u32>(2u * s, s), vec2<u32>(2u * s, 2u * s))
            && side_agrees(slot, row, column, vec2<u32>(0u, 0u), vec2<u32>(s, 0u), vec2<u32>(2u * s, 0u));
        if (straight) {
            merged = u32(corner_gain(quad_corners(slot, row, column, 2u * s)).x) == REGULAR;
        }
    }
    flags[level_base(level) + index] = select(0u, 1u, merged);
    if (merged) {
        atomicAdd(&counters[level], 1u);
    }
}

fn to_pixel(sensor_mm: vec2<f32>) -> vec2<f32> {
    return vec2<f32>(
        merge.centre_x + sensor_mm.x / merge.mm_per_pixel,
        merge.centre_y - sensor_mm.y / merge.mm_per_pixel,
    );
}

@compute @workgroup_size(64)
fn emit(@builtin(global_invocation_id) id: vec3<u32>, @builtin(num_workgroups) groups: vec3<u32>) {
    let cells = merge.cells;
    let index = flat_index(id, groups);
    if (index >= cells * cells * merge.slot_count) {
        return;
    }
    let slot = index / (cells * cells);
    let cell = index % (cells * cells);
    let row = cell / cells;
    let column = cell % cells;
    let unit = corner_gain(quad_corners(slot, row, column, 1u));
    atomicAdd(&counters[8], 1u);
    switch (u32(unit.x)) {
        case 1u: { atomicAdd(&counters[9], 1u); }
        case 2u: { atomicAdd(&counters[10], 1u); }
        case 3u: { atomicAdd(&counters[11], 1u); }
        default: {}
    }
    var level = 0u;
    for (var k = merge.level_count; k >= 1u; k--) {
        let side = cells >> k;
        let i = row >> k;
        let j = column >> k;
        if (i < side && j < side && flags[level_base(k) + slot * side * side + i * side + j] != 0u) {
            level = k;
            break;
        }
    }
    let span = 1u << level;
    if (row % span != 0u || column % span != 0u) {
        return;
    }
    let corners = quad_corners(slot, row, column, span);
    var gain = unit;
    if (level > 0u) {
        gain = corner_gain(corners);
    }
    let kind = u32(gain.x);
    if (kind == CULLED) {
        return;
    }
    let at = atomicAdd(&counters[0], 1u);
    if (at >= merge.capacity) {
        return;
    }
    var quad: TiledQuad;
    for (var k = 0u; k < 4u; k++) {
        let r = corners[k];
        quad.corners[k] = to_pixel(r.sensor_mm);
        quad.attributes[k] = vec4<f32>(r.tau, r.rho, r.stop.x, r.stop.y);
    }
    let cells_in_quad = f32(span * span);
    quad.colour = vec4<f32>((slot_flux[slot].xyz * cells_in_quad) * gain.y, 0.0);
    quad.slot = slot;
    quad.level = level;
    quad.origin = vec2<u32>(row, column);
    quad.flags = select(0u, 1u, kind == FOLDED);
    quad.padding0 = 0u;
    quad.padding1 = 0u;
    quad.padding2 = 0u;
    quads[at] = quad;
}
