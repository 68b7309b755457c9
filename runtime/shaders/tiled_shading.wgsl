// Tiled stage 5 (shading): one workgroup per fine tile, which loads the tile's quads into
// workgroup memory 64 at a time; each pixel visits its tile's quads
// in ascending order, tests containment with the baseline's rule (triangles (v0, v1, v2)
// and (v0, v2, v3), shared edges owned by one direction), interpolates τ, ρ and the stop
// position per triangle or with mean value coordinates (folded quads per triangle), sums
// colour × max(τ, 0) × ρ weight × iris weight over every ghost and wavelength, and writes
// the pixel once. Mirrors runtime/src/tiled/shading.rs (which computes in f64).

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

struct Shading {
    width: u32,
    height: u32,
    fine_tile_px: u32,
    fine_columns: u32,
    // 0: per triangle; 1: mean value coordinates.
    interpolation: u32,
    blades: u32,
    rotation_rad: f32,
    roundness: f32,
    opening: f32,
    iris_softness: f32,
    rho_fade_width: f32,
    padding: f32,
}

@group(0) @binding(0) var<uniform> shading: Shading;
@group(0) @binding(1) var<storage, read> quads: array<TiledQuad>;
@group(0) @binding(2) var<storage, read> tile_offsets: array<u32>;
@group(0) @binding(3) var<storage, read> tile_quads: array<u32>;
@group(0) @binding(4) var<storage, read_write> image: array<vec4<f32>>;

fn smooth_step(t: f32) -> f32 {
    let c = clamp(t, 0.0, 1.0);
    return c * c * (3.0 - 2.0 * c);
}

fn edge_radius(angle: f32) -> f32 {
    if (shading.blades < 3u) {
        return shading.opening;
    }
    let sector = 6.2831853 / f32(shading.blades);
    let relative = angle - shading.rotation_rad;
    let within = relative - floor(relative / sector) * sector - 0.5 * sector;
    let polygon = cos(0.5 * sector) / cos(within);
    return shading.opening * (polygon + shading.roundness * (1.0 - polygon));
}

fn edge_function(a: vec2<f32>, b: vec2<f32>, p: vec2<f32>) -> f32 {
    return (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x);
}

fn owns_edge(a: vec2<f32>, b: vec2<f32>) -> bool {
    let d = b - a;
    return d.y > 0.0 || (d.y == 0.0 && d.x > 0.0);
}

// Mean value coordinates of p in the quad, or all zero when they are undefined.
fn mean_value(quad: TiledQuad, p: vec2<f32>) -> vec4<f32> {
    var s: array<vec2<f32>, 4>;
    var r: array<f32, 4>;
    var scale = 0.0;
    for (var i = 0u; i < 4u; i++) {
        s[i] = quad.corners[i] - p;
        r[i] = length(s[i]);
        scale = max(scale, r[i]);
    }
    let tiny = 1e-6 * scale;
    var w = vec4<f32>(0.0);
    for (var i = 0u; i < 4u; i++) {
        if (r[i] <= tiny) {
            w[i] = 1.0;
            return w;
        }
    }
    var t: array<f32, 4>;
    for (var i = 0u; i < 4u; i++) {
        let j = (i + 1u) % 4u;
        let cross = s[i].x * s[j].y - s[i].y * s[j].x;
        let dot_ij = dot(s[i], s[j]);
        if (abs(cross) <= tiny * scale && dot_ij < 0.0) {
            let f = r[i] / (r[i] + r[j]);
            w[i] = 1.0 - f;
            w[j] = f;
            return w;
        }
        t[i] = (r[i] * r[j] - dot_ij) / cross;
    }
    var sum = 0.0;
    for (var i = 0u; i < 4u; i++) {
        w[i] = (t[(i + 3u) % 4u] + t[i]) / r[i];
        sum += w[i];
    }
    if (sum == 0.0) {
        return vec4<f32>(0.0);
    }
    return w / sum;
}

// The light quad `quad` adds at pixel centre p through triangle (i0, i1, i2).
fn triangle_light(quad: TiledQuad, i0: u32, i1: u32, i2: u32, p: vec2<f32>) -> vec3<f32> {
    var a = i0;
    var b = i1;
    let c = i2;
    var area = edge_function(quad.corners[a], quad.corners[b], quad.corners[c]);
    if (area == 0.0) {
        return vec3<f32>(0.0);
    }
    if (area < 0.0) {
        let swap = a;
        a = b;
        b = swap;
        area = -area;
    }
    let pa = quad.corners[a];
    let pb = quad.corners[b];
    let pc = quad.corners[c];
    let e0 = edge_function(pb, pc, p);
    let e1 = edge_function(pc, pa, p);
    let e2 = edge_function(pa, pb, p);
    if (e0 < 0.0 || (e0 == 0.0 && !owns_edge(pb, pc))) { return vec3<f32>(0.0); }
    if (e1 < 0.0 || (e1 == 0.0 && !owns_edge(pc, pa))) { return vec3<f32>(0.0); }
    if (e2 < 0.0 || (e2 == 0.0 && !owns_edge(pa, pb))) { return vec3<f32>(0.0); }
    var attributes = (e0 * quad.attributes[a] + e1 * quad.attributes[b] + e2 * quad.attributes[c]) / area;
    if (shading.interpolation == 1u && (quad.flags & 1u) == 0u) {
        let w = mean_value(quad, p);
        if (w.x + w.y + w.z + w.w > 0.0) {
            attributes = w.x * quad.attributes[0] + w.y * quad.attributes[1] + w.z * quad.attributes[2] + w.w * quad.attributes[3];
        }
    }
    let tau = max(attributes.x, 0.0);
    let rho_weight = smooth_step((1.0 - attributes.y) / shading.rho_fade_width);
    let stop = attributes.zw;
    let iris_weight = smooth_step((edge_radius(atan2(stop.y, stop.x)) - length(stop)) / shading.iris_softness);
    return quad.colour.rgb * (tau * rho_weight * iris_weight);
}

// The tile's quads, loaded once per chunk of 64 for the whole workgroup.
var<workgroup> cache: array<TiledQuad, 64>;

// One workgroup per 8 × 8 fine tile (the pass requires fine_tile_px = 8), one pixel per
// invocation.
@compute @workgroup_size(8, 8)
fn main(
    @builtin(workgroup_id) tile: vec3<u32>,
    @builtin(local_invocation_id) local: vec3<u32>,
    @builtin(local_invocation_index) lane: u32,
) {
    let tile_index = tile.y * shading.fine_columns + tile.x;
    let first = tile_offsets[tile_index];
    let end = tile_offsets[tile_index + 1u];
    if (first == end) {
        return;
    }
    let pixel = tile.xy * shading.fine_tile_px + local.xy;
    let inside = pixel.x < shading.width && pixel.y < shading.height;
    let index = pixel.y * shading.width + pixel.x;
    let p = vec2<f32>(pixel) + vec2<f32>(0.5);
    var sum = vec4<f32>(0.0);
    if (inside) {
        sum = image[index];
    }
    for (var base = first; base < end; base += 64u) {
        let k = base + lane;
        if (k < end) {
            cache[lane] = quads[tile_quads[k]];
        }
        workgroupBarrier();
        let count = min(64u, end - base);
        if (inside) {
            for (var j = 0u; j < count; j++) {
                let quad = cache[j];
                sum = sum + vec4<f32>(triangle_light(quad, 0u, 1u, 2u, p), 0.0);
                sum = sum + vec4<f32>(triangle_light(quad, 0u, 2u, 3u, p), 0.0);
            }
        }
        workgroupBarrier();
    }
    if (inside) {
        image[index] = sum;
    }
}
