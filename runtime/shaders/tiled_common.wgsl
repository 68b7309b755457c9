// What the GPU stages 1, 3 and 4 of the tiled rasterizer share (shader_sources.rs prepends
// this file to them): the quad record, mirroring runtime/src/tiled/tiled_quad.rs (144 bytes),
// flat invocation indices over 2D dispatches, and the exact quad–tile overlap test of
// runtime/src/tiled/tile_overlap.rs and tile_grid.rs in the same f32 operations.

struct TiledQuad {
    corners: array<vec2<f32>, 4>,
    attributes: array<vec4<f32>, 4>,
    colour: vec4<f32>,
    slot: u32,
    level: u32,
    origin: vec2<u32>,
    flags: u32,
    padding0: u32,
    padding1: u32,
    padding2: u32,
}

// Margin around a tile's pixel centres, pixels (OVERLAP_MARGIN_PX).
const OVERLAP_MARGIN_PX: f32 = 1e-3;

// Invocations per workgroup of every 1D-indexed entry point.
const WORKGROUP_SIZE: u32 = 64u;

// The flat index of an invocation of a (x, y) dispatch of WORKGROUP_SIZE-wide groups.
fn flat_index(id: vec3<u32>, groups: vec3<u32>) -> u32 {
    return id.y * groups.x * WORKGROUP_SIZE + id.x;
}

fn is_finite_f32(v: f32) -> bool {
    return abs(v) <= 3.4028234e38;
}

// The pixels [first, end) whose centres lie in [low, high], clamped to [0, size).
fn pixel_span(low: f32, high: f32, size: u32) -> vec2<u32> {
    let first = clamp(ceil(low - 0.5), 0.0, f32(size));
    let end = clamp(floor(high - 0.5) + 1.0, 0.0, f32(size));
    return vec2<u32>(u32(first), u32(end));
}

// The quad's pixel rectangle [x0, x1, y0, y1] clamped to a width × height image.
fn quad_pixel_bounds(quad: TiledQuad, width: u32, height: u32) -> vec4<u32> {
    var low = quad.corners[0];
    var high = quad.corners[0];
    for (var i = 1u; i < 4u; i++) {
        low = min(low, quad.corners[i]);
        high = max(high, quad.corners[i]);
    }
    let xs = pixel_span(low.x, high.x, width);
    let ys = pixel_span(low.y, high.y, height);
    return vec4<u32>(xs.x, xs.y, ys.x, ys.y);
}

// The tile columns [c0, c1) and rows [r0, r1) that pixels `bounds` touch.
fn tiles_of_pixels(bounds: vec4<u32>, tile_px: u32) -> vec4<u32> {
    if (bounds.x >= bounds.y || bounds.z >= bounds.w) {
        return vec4<u32>(0u);
    }
    return vec4<u32>(bounds.x / tile_px, (bounds.y - 1u) / tile_px + 1u, bounds.z / tile_px, (bounds.w - 1u) / tile_px + 1u);
}

// The centre box [x0, x1, y0, y1] of tile (column, row), grown by the margin.
fn centre_box(column: u32, row: u32, tile_px: u32, width: u32, height: u32) -> vec4<f32> {
    let px0 = column * tile_px;
    let py0 = row * tile_px;
    let px1 = min(px0 + tile_px, width);
    let py1 = min(py0 + tile_px, height);
    return vec4<f32>(
        f32(px0) + 0.5 - OVERLAP_MARGIN_PX,
        f32(px1) - 0.5 + OVERLAP_MARGIN_PX,
        f32(py0) + 0.5 - OVERLAP_MARGIN_PX,
        f32(py1) - 0.5 + OVERLAP_MARGIN_PX,
    );
}

// Whether triangle (a, b, c) meets box `rect` (separating axes).
fn triangle_meets_box(a: vec2<f32>, b: vec2<f32>, c: vec2<f32>, rect: vec4<f32>) -> bool {
    let low = min(min(a, b), c);
    let high = max(max(a, b), c);
    if (!(high.x >= rect.x && low.x <= rect.y && high.y >= rect.z && low.y <= rect.w)) {
        return false;
    }
    let twice_area = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
    if (twice_area == 0.0 || !is_finite_f32(twice_area)) {
        return true;
    }
    let side = sign(twice_area);
    let box_corners = array<vec2<f32>, 4>(
        vec2<f32>(rect.x, rect.z),
        vec2<f32>(rect.y, rect.z),
        vec2<f32>(rect.y, rect.w),
        vec2<f32>(rect.x, rect.w),
    );
    let froms = array<vec2<f32>, 3>(a, b, c);
    let tos = array<vec2<f32>, 3>(b, c, a);
    for (var edge = 0u; edge < 3u; edge++) {
        let start = froms[edge];
        let d = tos[edge] - start;
        var beyond = true;
        for (var k = 0u; k < 4u; k++) {
            let corner = box_corners[k];
            let e = side * (d.x * (corner.y - start.y) - d.y * (corner.x - start.x));
            if (e >= 0.0) {
                beyond = false;
                break;
            }
        }
        if (beyond) {
            return false;
        }
    }
    return true;
}

// Whether the quad overlaps box `rect`: one of its triangles (v0, v1, v2), (v0, v2, v3) does.
fn quad_meets_box(quad: TiledQuad, rect: vec4<f32>) -> bool {
    return triangle_meets_box(quad.corners[0], quad.corners[1], quad.corners[2], rect)
        || triangle_meets_box(quad.corners[0], quad.corners[2], quad.corners[3], rect);
}
