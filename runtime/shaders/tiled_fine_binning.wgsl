// Tiled stage 4 (fine binning): every (coarse tile, quad) entry of the coarse bins into the
// fine tiles of that coarse tile the quad overlaps (the exact test of tiled_common.wgsl),
// in the three entry points of the coarse stage: `count` (per coarse entry: atomic per-
// fine-tile counts), `scan` (one invocation: exclusive prefix sum; offsets[tiles] is the
// entries needed; counts reset as cursors), `fill` (per coarse entry, written only below
// `capacity`; the host sorts each list ascending, as in the CPU mirror fine_binning.rs).
// Entries beyond `capacity` are never written: the host reads offsets[tiles] back and
// reports the overflow.

struct FineBinning {
    entry_count: u32,
    capacity: u32,
    tile_count: u32,
    columns: u32,
    rows: u32,
    tile_px: u32,
    width: u32,
    height: u32,
    coarse_columns: u32,
    coarse_tile_count: u32,
    // Fine tiles per coarse tile side.
    ratio: u32,
    padding: u32,
}

@group(0) @binding(0) var<uniform> binning: FineBinning;
@group(0) @binding(1) var<storage, read> quads: array<TiledQuad>;
@group(0) @binding(2) var<storage, read_write> tile_counts: array<atomic<u32>>;
@group(0) @binding(3) var<storage, read_write> tile_offsets: array<u32>;
@group(0) @binding(4) var<storage, read_write> tile_quads: array<u32>;
@group(0) @binding(5) var<storage, read> coarse_offsets: array<u32>;
@group(0) @binding(6) var<storage, read> coarse_quads: array<u32>;

// The coarse tile whose range of coarse_offsets holds entry `entry`: the last tile t with
// coarse_offsets[t] <= entry (binary search; empty tiles share their offset).
fn coarse_tile_of(entry: u32) -> u32 {
    var low = 0u;
    var high = binning.coarse_tile_count;
    while (high - low > 1u) {
        let middle = (low + high) / 2u;
        if (coarse_offsets[middle] <= entry) {
            low = middle;
        } else {
            high = middle;
        }
    }
    return low;
}

// Visits (count: `fill` false) or fills the fine tiles of coarse entry `entry`.
fn visit_tiles(entry: u32, fill: bool) {
    let coarse_tile = coarse_tile_of(entry);
    let index = coarse_quads[entry];
    let quad = quads[index];
    let coarse_column = coarse_tile % binning.coarse_columns;
    let coarse_row = coarse_tile / binning.coarse_columns;
    let within = vec4<u32>(
        coarse_column * binning.ratio,
        min((coarse_column + 1u) * binning.ratio, binning.columns),
        coarse_row * binning.ratio,
        min((coarse_row + 1u) * binning.ratio, binning.rows),
    );
    let span = tiles_of_pixels(quad_pixel_bounds(quad, binning.width, binning.height), binning.tile_px);
    for (var row = max(span.z, within.z); row < min(span.w, within.w); row++) {
        for (var column = max(span.x, within.x); column < min(span.y, within.y); column++) {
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
    if (k < binning.entry_count) {
        visit_tiles(k, false);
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
    if (k < binning.entry_count) {
        visit_tiles(k, true);
    }
}
