// Tiled stage 3 (coarse binning): every quad of [quad_start, quad_start + quad_count) into
// each coarse tile it overlaps by the exact quad–tile test (tiled_common.wgsl), in three
// entry points dispatched in order: `count` (per quad: atomic per-tile counts), `scan`
// (one invocation: exclusive prefix sum into offsets; offsets[tiles] is the entries
// needed; the counts are reset to serve as fill cursors), `fill` (per quad: its index at
// its tiles' cursors, written only below `capacity`, in the order the atomics give; the
// host sorts each list ascending, as in the CPU mirror coarse_binning.rs). Entries needed
// beyond `capacity` are never written: the host reads offsets[tiles] back and reports the
// overflow.

struct Binning {
    quad_start: u32,
    quad_count: u32,
    capacity: u32,
    tile_count: u32,
    columns: u32,
    rows: u32,
    tile_px: u32,
    width: u32,
    height: u32,
    padding0: u32,
    padding1: u32,
    padding2: u32,
}

@group(0) @binding(0) var<uniform> binning: Binning;
@group(0) @binding(1) var<storage, read> quads: array<TiledQuad>;
@group(0) @binding(2) var<storage, read_write> tile_counts: array<atomic<u32>>;
@group(0) @binding(3) var<storage, read_write> tile_offsets: array<u32>;
@group(0) @binding(4) var<storage, read_write> tile_quads: array<u32>;

// Visits (count: `fill` false) or fills the tiles quad `index` overlaps.
fn visit_tiles(index: u32, fill: bool) {
    let quad = quads[index];
    let span = tiles_of_pixels(quad_pixel_bounds(quad, binning.width, binning.height), binning.tile_px);
    for (var row = span.z; row < span.w; row++) {
        for (var column = span.x; column < span.y; column++) {
            let rect = centre_box(column, row, binning.tile_px, binning.width, binning.height);
            if (!quad_meets_box(quad, rect)) {
                continue;
            }
            let tile = row * binning.columns + column;
            let at = atomicAdd(&tile_counts[tile], 1u);
            if (fill) {
                let position = tile_offsets[tile] + at;
                if (position < binning.capacity) {
                    tile_quads[position] = index;
                }
            }
        }
    }
}

@compute @workgroup_size(64)
fn count(@builtin(global_invocation_id) id: vec3<u32>, @builtin(num_workgroups) groups: vec3<u32>) {
    let k = flat_index(id, groups);
    if (k < binning.quad_count) {
        visit_tiles(binning.quad_start + k, false);
    }
}

@compute @workgroup_size(1)
fn scan() {
    var sum = 0u;
    for (var tile = 0u; tile < binning.tile_count; tile++) {
        tile_offsets[tile] = sum;
        // Saturating: a total past u32 reads as 0xffffffff, above any capacity.
        let count = atomicLoad(&tile_counts[tile]);
        sum = select(sum + count, 0xffffffffu, count > 0xffffffffu - sum);
        atomicStore(&tile_counts[tile], 0u);
    }
    tile_offsets[binning.tile_count] = sum;
}

@compute @workgroup_size(64)
fn fill(@builtin(global_invocation_id) id: vec3<u32>, @builtin(num_workgroups) groups: vec3<u32>) {
    let k = flat_index(id, groups);
    if (k < binning.quad_count) {
        visit_tiles(binning.quad_start + k, true);
    }
}
