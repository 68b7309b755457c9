// Tiled stage 1 of the GPU-resident frame (tiled_frame.rs): the level-0 quads of the ray
// grids the per-ghost stages left in the ray buffer (batch 0 of the renderer: grid g =
// light · batch_slot_count + slot), compacted in the CPU mirror's order (grid, row,
// column) without a sort: `flag` writes 1 for every quad the baseline keeps (every corner
// finite, not every ρ ≥ 1, not every τ ≤ 0) and counts them as the baseline does, the
// host runs an exclusive scan over the flags, and `emit` writes each kept quad at its
// scanned position. The colour is the grid's flux per cell (entrance irradiance × cell
// area of the blended domain × the wavelength's RGB weight × the light's colour) × the
// quad's flux-conserving gain, as in primitives.rs and quad_setup.rs. One invocation
// per (cell, grid), flattened over a 2D dispatch.

struct Raster {
    size_px: vec2<f32>,
    centre_px: vec2<f32>,
    mm_per_pixel: f32,
    blades: u32,
    rotation_rad: f32,
    roundness: f32,
    opening: f32,
    iris_softness: f32,
    rho_fade_width: f32,
    padding: f32,
}

// counts: 0 kept quads (the scan's total), 1 coarse entries needed, 2 fine entries needed,
// 3 overflow bits, 4 quads considered, 5 degenerate, 6 folded, 7 culled.
@group(0) @binding(0) var<uniform> frame: Frame;
@group(0) @binding(1) var<uniform> raster: Raster;
@group(0) @binding(2) var<storage, read> lights: array<LightParameters>;
@group(0) @binding(3) var<storage, read> rays: array<Ray>;
@group(0) @binding(4) var<storage, read> blended_domains: array<vec4<f32>>;
@group(0) @binding(5) var<storage, read> spectral_rgb: array<vec4<f32>>;
@group(0) @binding(6) var<storage, read_write> kept_offsets: array<u32>;
@group(0) @binding(7) var<storage, read_write> quads: array<TiledQuad>;
@group(0) @binding(8) var<storage, read_write> counts: array<atomic<u32>>;

struct Cell {
    inside: bool,
    grid: u32,
    row: u32,
    column: u32,
    first_ray: u32,
}

fn cell_of(index: u32) -> Cell {
    let n = frame.grid_size;
    let cells = n - 1u;
    var cell: Cell;
    cell.inside = index < cells * cells * frame.batch_slot_count * frame.light_count;
    cell.grid = index / (cells * cells);
    let within = index % (cells * cells);
    cell.row = within / cells;
    cell.column = within % cells;
    cell.first_ray = cell.grid * n * n + cell.row * n + cell.column;
    return cell;
}

fn corner_rays(cell: Cell) -> array<Ray, 4> {
    let n = frame.grid_size;
    let first = cell.first_ray;
    return array<Ray, 4>(rays[first], rays[first + 1u], rays[first + n + 1u], rays[first + n]);
}

fn kept(corners: array<Ray, 4>) -> bool {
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
    return finite && !all_clipped && !all_dark;
}

fn signed_triangle_area(a: vec2<f32>, b: vec2<f32>, c: vec2<f32>) -> f32 {
    return 0.5 * ((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x));
}

fn to_pixel(sensor_mm: vec2<f32>) -> vec2<f32> {
    return vec2<f32>(
        raster.centre_px.x + sensor_mm.x / raster.mm_per_pixel,
        raster.centre_px.y - sensor_mm.y / raster.mm_per_pixel,
    );
}

// The grid's flux per cell, linear RGB.
fn grid_flux(grid: u32) -> vec3<f32> {
    let light_index = grid / frame.batch_slot_count;
    let slot = frame.slot_base + grid % frame.batch_slot_count;
    let ghost = slot / frame.wavelength_count;
    let wavelength = slot % frame.wavelength_count;
    let domain = blended_domains[light_index * frame.ghost_count + ghost];
    let cells = f32(frame.grid_size - 1u);
    let cell_area = (domain.y - domain.x) * (domain.w - domain.z) / (cells * cells);
    let light = lights[light_index];
    return light.entrance_irradiance * cell_area * spectral_rgb[wavelength].rgb * light.colour.rgb;
}

@compute @workgroup_size(64)
fn flag(@builtin(global_invocation_id) id: vec3<u32>, @builtin(num_workgroups) groups: vec3<u32>) {
    let index = flat_index(id, groups);
    let cell = cell_of(index);
    if (!cell.inside) {
        return;
    }
    let corners = corner_rays(cell);
    atomicAdd(&counts[4], 1u);
    if (!kept(corners)) {
        kept_offsets[index] = 0u;
        atomicAdd(&counts[7], 1u);
        return;
    }
    kept_offsets[index] = 1u;
    let a1 = signed_triangle_area(corners[0].sensor_mm, corners[1].sensor_mm, corners[2].sensor_mm);
    let a2 = signed_triangle_area(corners[0].sensor_mm, corners[2].sensor_mm, corners[3].sensor_mm);
    if (a1 * a2 < 0.0) {
        atomicAdd(&counts[6], 1u);
    } else if (abs(a1) + abs(a2) < frame.min_quad_area_mm2) {
        atomicAdd(&counts[5], 1u);
    }
}

@compute @workgroup_size(64)
fn emit(@builtin(global_invocation_id) id: vec3<u32>, @builtin(num_workgroups) groups: vec3<u32>) {
    let index = flat_index(id, groups);
    let cell = cell_of(index);
    if (!cell.inside) {
        return;
    }
    let corners = corner_rays(cell);
    if (!kept(corners)) {
        return;
    }
    let a1 = signed_triangle_area(corners[0].sensor_mm, corners[1].sensor_mm, corners[2].sensor_mm);
    let a2 = signed_triangle_area(corners[0].sensor_mm, corners[2].sensor_mm, corners[3].sensor_mm);
    let area = abs(a1) + abs(a2);
    let gain = 1.0 / max(area, frame.min_quad_area_mm2);
    var quad: TiledQuad;
    for (var k = 0u; k < 4u; k++) {
        let r = corners[k];
        quad.corners[k] = to_pixel(r.sensor_mm);
        quad.attributes[k] = vec4<f32>(r.tau, r.rho, r.stop.x, r.stop.y);
    }
    quad.colour = vec4<f32>(grid_flux(cell.grid) * gain, 0.0);
    quad.slot = cell.grid;
    quad.level = 0u;
    quad.origin = vec2<u32>(cell.row, cell.column);
    quad.flags = select(0u, 1u, a1 * a2 < 0.0);
    quad.padding0 = 0u;
    quad.padding1 = 0u;
    quad.padding2 = 0u;
    quads[kept_offsets[index]] = quad;
}
