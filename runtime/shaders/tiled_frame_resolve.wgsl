// The last pass of the GPU-resident tiled frame (tiled_frame.rs): the f32 image the
// shading pass wrote, one pixel per fragment, drawn additively into the engine's HDR
// target by one triangle covering the viewport. The accumulation happened in f32
// whatever the target's format; only this one addition rounds to it.

struct Resolve {
    width: u32,
    height: u32,
    padding0: u32,
    padding1: u32,
}

@group(0) @binding(0) var<uniform> resolve: Resolve;
@group(0) @binding(1) var<storage, read> image: array<vec4<f32>>;

@vertex
fn vertex_main(@builtin(vertex_index) vertex: u32) -> @builtin(position) vec4<f32> {
    let x = f32((vertex << 1u) & 2u);
    let y = f32(vertex & 2u);
    return vec4<f32>(2.0 * x - 1.0, 1.0 - 2.0 * y, 0.0, 1.0);
}

@fragment
fn fragment_main(@builtin(position) position: vec4<f32>) -> @location(0) vec4<f32> {
    let pixel = vec2<u32>(position.xy);
    let x = min(pixel.x, resolve.width - 1u);
    let y = min(pixel.y, resolve.height - 1u);
    return image[y * resolve.width + x];
}
