// Tiled stages 3 and 4 of the GPU-resident frame (tiled_frame.rs), both as count, scan,
// emit and stable sort, so that every tile's list is ascending without atomics deciding
// any order. Items are the kept quads (coarse stage) or the coarse entries sorted by tile
// (fine stage: `parents`, each (coarse tile, quad)). `count` writes the tiles each item
// overlaps (the exact quad–tile test of tiled_common.wgsl; fine tiles only within the
// item's coarse tile) to `item_tiles`; the host scans it in place; `emit` writes each
// item's (tile, quad) pairs from its scanned offset (only below `capacity`, counting each
// tile's written pairs in `tile_counts`), so the pairs come in item order; the host sorts
// them stably by tile (gpu_radix_sort.wgsl), which leaves every tile's quads ascending,
// and scans `tile_counts` into the tile offsets. `unpack` copies the sorted pairs' quads
// into the index list shading reads. Items and pairs past the counts of the previous
// stage are skipped (the dispatches are sized from those counts, indirectly).

struct FrameBinning {
    tile_count: u32,
    columns: u32,
    rows: u32,
    tile_px: u32,
    width: u32,
    height: u32,
    // Fine stage: the coarse grid's columns and fine tiles per coarse tile side.
    coarse_columns: u32,
    ratio: u32,
    // 0: coarse (items are quads), 1: fine (items are coarse entries).
    stage: u32,
    // Items: min(counts[item_count_index], item_limit).
    item_count_index: u32,
    item_limit: u32,
    // Pairs: at most `capacity`; counts[pair_count_index] is the pairs needed.
    capacity: u32,
    pair_count_index: u32,
    padding0: u32,
    padding1: u32,
    padding2: u32,
}

@group(0) @binding(0) var<uniform> binning: FrameBinning;
@group(0) @binding(1) var<storage, read> quads: array<TiledQuad>;
@group(0) @binding(2) var<storage, read> counts: array<u32>;
@group(0) @binding(3) var<storage, read_write> item_tiles: array<u32>;
@group(0) @binding(4) var<storage, read_write> pairs: array<vec2<u32>>;
@group(0) @binding(5) var<storage, read_write> tile_counts: array<atomic<u32>>;
@group(0) @binding(6) var<storage, read> parents: array<vec2<u32>>;
@group(0) @binding(7) var<storage, read_write> tile_quads: array<u32>;

fn item_count() -> u32 {
    return min(counts[binning.item_count_index], binning.item_limit);
}

// The quad of item `item` and the tile range [c0, c1) × [r0, r1) to test it against.
struct ItemTiles {
    quad_index: u32,
    span: vec4<u32>,
}

fn item_tiles_of(item: u32) -> ItemTiles {
    var result: ItemTiles;
    if (binning.stage == 0u) {
        result.quad_index = item;
    } else {
        result.quad_index = parents[item].y;
    }
    let quad = quads[result.quad_index];
    var span = tiles_of_pixels(quad_pixel_bounds(quad, binning.width, binning.height), binning.tile_px);
    if (binning.stage == 1u) {
        let coarse_tile = parents[item].x;
        let coarse_column = coarse_tile % binning.coarse_columns;
        let coarse_row = coarse_tile / binning.coarse_columns;
        span = vec4<u32>(
            max(span.x, coarse_column * binning.ratio),
            min(span.y, min((coarse_column + 1u) * binning.ratio, binning.columns)),
            max(span.z, coarse_row * binning.ratio),
            min(span.w, min((coarse_row + 1u) * binning.ratio, binning.rows)),
        );
    }
    result.span = span;
    return result;
}

// Counts (`emit_pairs` false) or emits the pairs of item `item`.
fn visit(item: u32, emit_pairs: bool) {
    let tiles = item_tiles_of(item);
    let quad = quads[tiles.quad_index];
    var written = 0u;
    var position = 0u;
    if (emit_pairs) {
        position = item_tiles[item];
    }
    for (var row = tiles.span.z; row < tiles.span.w; row++) {
        for (var column = tiles.span.x; column < tiles.span.y; column++) {
            let rect = centre_box(column, row, binning.tile_px, binning.width, binning.height);
            if (!quad_meets_box(quad, rect)) {
                continue;
            }
            let tile = row * binning.columns + column;
            if (emit_pairs) {
                if (position + written < binning.capacity) {
                    pairs[position + written] = vec2<u32>(tile, tiles.quad_index);
                    atomicAdd(&tile_counts[tile], 1u);
                }
            }
            written += 1u;
        }
    }
    if (!emit_pairs) {
        item_tiles[item] = written;
    }
}

@compute @workgroup_size(64)
fn count(@builtin(global_invocation_id) id: vec3<u32>, @builtin(num_workgroups) groups: vec3<u32>) {
    let item = flat_index(id, groups);
    if (item < item_count()) {
        visit(item, false);
    }
}

@compute @workgroup_size(64)
fn emit(@builtin(global_invocation_id) id: vec3<u32>, @builtin(num_workgroups) groups: vec3<u32>) {
    let item = flat_index(id, groups);
    if (item < item_count()) {
        visit(item, true);
    }
}

@compute @workgroup_size(64)
fn unpack(@builtin(global_invocation_id) id: vec3<u32>, @builtin(num_workgroups) groups: vec3<u32>) {
    let k = flat_index(id, groups);
    if (k < min(counts[binning.pair_count_index], binning.capacity)) {
        tile_quads[k] = pairs[k].y;
    }
}
