// Stage 4: draw every quad of every ray grid as two triangles, additively, into an HDR
// target. Mirrors `ghost_raster.rs` and `iris.rs`: a fragment gets
// flux_rgb × gain × max(τ, 0) × ρ weight × iris weight, with τ, ρ and the stop position
// interpolated linearly in screen space. One instance per quad of the batch, six vertices.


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

@group(0) @binding(0) var<uniform> frame: Frame;
@group(0) @binding(1) var<uniform> raster: Raster;
@group(0) @binding(2) var<storage, read> lights: array<LightParameters>;
@group(0) @binding(3) var<storage, read> rays: array<Ray>;
@group(0) @binding(4) var<storage, read> gains: array<f32>;
@group(0) @binding(5) var<storage, read> blended_domains: array<vec4<f32>>;
@group(0) @binding(6) var<storage, read> spectral_rgb: array<vec4<f32>>;

struct Varyings {
    @builtin(position) position: vec4<f32>,
    @location(0) @interpolate(linear) attributes: vec4<f32>,
    @location(1) @interpolate(flat) colour: vec3<f32>,
}

// Corner (of v0..v3) of each of the six vertices: triangles (v0, v1, v2), (v0, v2, v3).
const CORNERS = array<u32, 6>(0u, 1u, 2u, 0u, 2u, 3u);

@vertex
fn vertex_main(@builtin(vertex_index) vertex: u32, @builtin(instance_index) instance: u32) -> Varyings {
    let n = frame.grid_size;
    let cells = n - 1u;
    let grid = instance / (cells * cells);
    let quad = instance % (cells * cells);
    let light_index = grid / frame.batch_slot_count;
    let slot = frame.slot_base + grid % frame.batch_slot_count;
    var out: Varyings;
    let gain = gains[instance];
    if (gain == 0.0) {
        out.position = vec4<f32>(2.0, 2.0, 0.0, 1.0);
        out.attributes = vec4<f32>(0.0);
        out.colour = vec3<f32>(0.0);
        return out;
    }
    let corner = CORNERS[vertex];
    let row = quad / cells + select(0u, 1u, corner >= 2u);
    let column = quad % cells + select(0u, 1u, corner == 1u || corner == 2u);
    let ray = rays[grid * n * n + row * n + column];
    let pixel = vec2<f32>(
        raster.centre_px.x + ray.sensor_mm.x / raster.mm_per_pixel,
        raster.centre_px.y - ray.sensor_mm.y / raster.mm_per_pixel,
    );
    out.position = vec4<f32>(2.0 * pixel.x / raster.size_px.x - 1.0, 1.0 - 2.0 * pixel.y / raster.size_px.y, 0.0, 1.0);
    out.attributes = vec4<f32>(ray.tau, ray.rho, ray.stop.x, ray.stop.y);
    let ghost = slot / frame.wavelength_count;
    let wavelength = slot % frame.wavelength_count;
    let domain = blended_domains[light_index * frame.ghost_count + ghost];
    let cell_area = (domain.y - domain.x) * (domain.w - domain.z) / f32(cells * cells);
    let light = lights[light_index];
    out.colour = light.entrance_irradiance * cell_area * spectral_rgb[wavelength].rgb * light.colour.rgb * gain;
    return out;
}

fn smooth_step(t: f32) -> f32 {
    let c = clamp(t, 0.0, 1.0);
    return c * c * (3.0 - 2.0 * c);
}

fn edge_radius(angle: f32) -> f32 {
    if (raster.blades < 3u) {
        return raster.opening;
    }
    let sector = 6.2831853 / f32(raster.blades);
    let relative = angle - raster.rotation_rad;
    let within = relative - floor(relative / sector) * sector - 0.5 * sector;
    let polygon = cos(0.5 * sector) / cos(within);
    return raster.opening * (polygon + raster.roundness * (1.0 - polygon));
}

@fragment
fn fragment_main(in: Varyings) -> @location(0) vec4<f32> {
    let tau = max(in.attributes.x, 0.0);
    let rho_weight = smooth_step((1.0 - in.attributes.y) / raster.rho_fade_width);
    let stop = in.attributes.zw;
    let iris_weight = smooth_step((edge_radius(atan2(stop.y, stop.x)) - length(stop)) / raster.iris_softness);
    return vec4<f32>(in.colour * (tau * rho_weight * iris_weight), 0.0);
}
