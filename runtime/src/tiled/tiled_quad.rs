//! One primitive of the tiled rasterizer: a quad of a ray grid (level 0: the quad between
//! 2 × 2 neighbouring rays; level k: 2ᵏ × 2ᵏ grid cells merged into one), in pixels, with
//! the attributes at its corners and its flux-conserving colour.

use crate::quad_setup::QuadKind;
use crate::ray_grid::RaySample;
use crate::render_settings::RenderSettings;

/// Bit of [`TiledQuad::flags`]: the quad's triangles have opposite orientations.
pub const FOLDED_FLAG: u32 = 1;

/// A quad ready to bin and shade. Corners v0..v3 are the rays (row, column),
/// (row, column + s), (row + s, column + s), (row + s, column) of its grid, s = 2^level.
#[derive(Debug, Clone, Copy, PartialEq, bytemuck::Pod, bytemuck::Zeroable)]
#[repr(C)]
pub struct TiledQuad {
    /// Corner positions, pixels (x right, y down, pixel centres at half-integers).
    pub corners_px: [[f32; 2]; 4],
    /// Per corner: τ, ρ, x_a, y_a.
    pub attributes: [[f32; 4]; 4],
    /// Linear RGB: the slot's flux per cell × cells × the quad's gain (1 / sensor area);
    /// the fourth component is 0.
    pub colour: [f32; 4],
    /// Index of the grid (slot) in the frame's ray grids.
    pub slot: u32,
    /// Merge level (0: not merged).
    pub level: u32,
    /// Grid row and column of corner v0.
    pub origin: [u32; 2],
    /// [`FOLDED_FLAG`] or 0.
    pub flags: u32,
    /// Padding to a multiple of 16 bytes.
    pub padding: [u32; 3],
}

impl TiledQuad {
    /// The quad of corner rays `rays` (v0..v3) of grid `slot`, at `level` with corner v0 at
    /// grid (`row`, `column`), colour `flux_rgb × gain`, of `kind`.
    #[allow(clippy::too_many_arguments)]
    pub fn new(
        rays: [&RaySample<f32>; 4],
        settings: &RenderSettings,
        slot: u32,
        level: u32,
        origin: [u32; 2],
        flux_rgb: [f32; 3],
        gain: f32,
        kind: QuadKind,
    ) -> TiledQuad {
        let colour = flux_rgb.map(|c| c * gain);
        TiledQuad {
            corners_px: rays.map(|ray| {
                settings
                    .mapping
                    .to_pixel(ray.sensor_mm[0], ray.sensor_mm[1])
            }),
            attributes: rays.map(|ray| [ray.tau, ray.rho, ray.stop[0], ray.stop[1]]),
            colour: [colour[0], colour[1], colour[2], 0.0],
            slot,
            level,
            origin,
            flags: if kind == QuadKind::Folded {
                FOLDED_FLAG
            } else {
                0
            },
            padding: [0; 3],
        }
    }

    /// Whether the quad's triangles have opposite orientations.
    pub fn is_folded(&self) -> bool {
        self.flags & FOLDED_FLAG != 0
    }

    /// The pixel rectangle `[x0, x1) × [y0, y1)` whose centres the quad's bounding box
    /// holds, clamped to a `width` × `height` image (the baseline's triangle bounds).
    pub fn pixel_bounds(&self, width: u32, height: u32) -> [u32; 4] {
        let xs = self.corners_px.map(|c| c[0] as f64);
        let ys = self.corners_px.map(|c| c[1] as f64);
        let (x0, x1) = pixel_span(&xs, width);
        let (y0, y1) = pixel_span(&ys, height);
        [x0, x1, y0, y1]
    }
}

/// The pixels `[first, end)` whose centres lie in `[min(values), max(values)]`, clamped to
/// `[0, size)` (written as the baseline rasterizer writes it).
pub fn pixel_span(values: &[f64], size: u32) -> (u32, u32) {
    let low = (values.iter().cloned().fold(f64::INFINITY, f64::min) - 0.5)
        .ceil()
        .clamp(0.0, size as f64) as u32;
    let high = ((values.iter().cloned().fold(f64::NEG_INFINITY, f64::max) - 0.5).floor() + 1.0)
        .clamp(0.0, size as f64) as u32;
    (low, high)
}
