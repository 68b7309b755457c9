// Layouts shared by every GPU stage; shader_sources.rs prepends this file to each stage.
// They mirror runtime/src/gpu/gpu_layout.rs (a test checks the sizes).

struct Frame {
    light_count: u32,
    ghost_count: u32,
    wavelength_count: u32,
    grid_size: u32,
    zone_count: u32,
    unused: u32,
    slot_count: u32,
    min_quad_area_mm2: f32,
    // This batch of grids: slots slot_base .. slot_base + batch_slot_count; the ray and
    // gain buffers hold [light][slot − slot_base].
    slot_base: u32,
    batch_slot_count: u32,
    padding: vec2<u32>,
}

struct LightParameters {
    zones: vec4<u32>,
    weights: vec4<f32>,
    fallback_weights: vec4<f32>,
    domain_zones: vec2<u32>,
    domain_weights: vec2<f32>,
    rotation: vec2<f32>,
    entrance_irradiance: f32,
    padding: f32,
    colour: vec4<f32>,
}

struct Ray {
    sensor_mm: vec2<f32>,
    stop: vec2<f32>,
    tau: f32,
    rho: f32,
}

// Per ghost, 18 words: 0 coefficient offset, 1 total terms, 2 unused,
// 3 monomial offset, 4 monomial count, 5 term offset, 6..15 output term starts (9 outputs
// and the end), 16 packed max exponents, 17 domain offset.
const GHOST_STRIDE: u32 = 18u;
// Outputs per ray: x_a, y_a, x_s, y_s, tau, rho_sq_1, rho_sq_2, rho_sq_3, rho_sq_rest.
const OUTPUT_COUNT: u32 = 9u;
