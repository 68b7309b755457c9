//! The uniform and storage structs shared with the shaders, laid out as WGSL lays them.

use bytemuck::{Pod, Zeroable};

/// `Frame` of every shader (48 bytes); one per batch of grids.
#[repr(C)]
#[derive(Debug, Clone, Copy, Pod, Zeroable)]
pub(crate) struct FrameUniform {
    pub light_count: u32,
    pub ghost_count: u32,
    pub wavelength_count: u32,
    pub grid_size: u32,
    pub zone_count: u32,
    /// Not read (it held the blended coefficients' stride per light).
    pub unused: u32,
    pub slot_count: u32,
    pub min_quad_area_mm2: f32,
    pub slot_base: u32,
    pub batch_slot_count: u32,
    pub padding: [u32; 2],
}

/// `LightParameters` (96 bytes).
#[repr(C)]
#[derive(Debug, Clone, Copy, Pod, Zeroable)]
pub(crate) struct LightParameters {
    pub zones: [u32; 4],
    pub weights: [f32; 4],
    pub fallback_weights: [f32; 4],
    pub domain_zones: [u32; 2],
    pub domain_weights: [f32; 2],
    pub rotation: [f32; 2],
    pub entrance_irradiance: f32,
    pub padding: f32,
    pub colour: [f32; 4],
}

/// `Raster` of `ghost_raster.wgsl` (48 bytes).
#[repr(C)]
#[derive(Debug, Clone, Copy, Pod, Zeroable)]
pub(crate) struct RasterUniform {
    pub size_px: [f32; 2],
    pub centre_px: [f32; 2],
    pub mm_per_pixel: f32,
    pub blades: u32,
    pub rotation_rad: f32,
    pub roundness: f32,
    pub opening: f32,
    pub iris_softness: f32,
    pub rho_fade_width: f32,
    pub padding: f32,
}

/// Bytes of one `Ray` (sensor vec2, stop vec2, tau, rho).
pub(crate) const RAY_BYTES: u64 = 24;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sizes_match_the_wgsl_layouts() {
        assert_eq!(std::mem::size_of::<FrameUniform>(), 48);
        assert_eq!(std::mem::size_of::<LightParameters>(), 96);
        assert_eq!(std::mem::size_of::<RasterUniform>(), 48);
    }
}
