//! The CPU mirror of the GPU per-ghost rasterizer: the same quads, gains, masks and colours,
//! sampled at pixel centres, for tests and offline renders.
//!
//! Each quad (see [`crate::quad_setup`]) is two triangles; a pixel whose centre lies in a
//! triangle (shared edges belong to exactly one triangle) gets
//! `flux_rgb(slot) × gain × max(τ, 0) × ρ weight × iris weight`, with τ, ρ and the stop
//! position interpolated linearly in screen space, and `flux_rgb(slot)` =
//! intensity × cos θ × entrance cell area × the wavelength's RGB weight × the light's colour.

use crate::hdr_image::HdrImage;
use crate::iris::MaskParameters;
use crate::prepared_light::PreparedLight;
use crate::quad_setup::{quad_gain, QuadKind};
use crate::ray_grid::{RayGrid, RayGridSlot, RaySample};
use crate::render_settings::RenderSettings;
use crate::runtime_error::RuntimeError;
use crate::spectral_weights::SpectralWeights;

/// Counts of what happened to the quads of a frame.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct RasterStats {
    /// Every quad considered.
    pub quads: u64,
    /// Quads drawn (regular, degenerate or folded).
    pub drawn: u64,
    /// Quads whose area was raised to the floor.
    pub degenerate: u64,
    /// Quads whose triangles had opposite orientations.
    pub folded: u64,
    /// Quads not drawn (fully clipped, dark, or not finite).
    pub culled: u64,
}

impl RasterStats {
    /// Counts one quad of `kind`.
    pub fn count(&mut self, kind: QuadKind) {
        self.quads += 1;
        match kind {
            QuadKind::Culled => self.culled += 1,
            QuadKind::Degenerate => self.degenerate += 1,
            QuadKind::Folded => self.folded += 1,
            QuadKind::Regular => {}
        }
        if kind != QuadKind::Culled {
            self.drawn += 1;
        }
    }
}

/// Linear RGB flux factor of grid `slot`: intensity × cos θ × entrance cell area × RGB
/// weight of its wavelength × the light's colour.
pub fn slot_flux_rgb(
    slot: &RayGridSlot,
    grid_size: usize,
    lights: &[PreparedLight],
    spectral: &SpectralWeights,
) -> [f32; 3] {
    let light = &lights[slot.light];
    let flux = light.entrance_irradiance() * slot.entrance_cell_area_mm2(grid_size);
    let rgb = spectral.rgb[slot.wavelength];
    std::array::from_fn(|c| (flux * rgb[c] as f64 * light.light.colour[c] as f64) as f32)
}

/// Adds the ghosts of `grid` to `image` (of `settings`' size).
pub fn rasterize_ray_grids(
    grid: &RayGrid<f32>,
    lights: &[PreparedLight],
    spectral: &SpectralWeights,
    settings: &RenderSettings,
    image: &mut HdrImage,
) -> Result<RasterStats, RuntimeError> {
    settings.validate()?;
    if image.width != settings.width || image.height != settings.height {
        return Err(RuntimeError::setting(
            "image",
            format!("{}x{}", image.width, image.height),
            format!(
                "must match the settings' {}x{}",
                settings.width, settings.height
            ),
        ));
    }
    let masks = settings.masks();
    let min_area = settings.min_quad_area_mm2();
    let n = grid.grid_size;
    let mut stats = RasterStats::default();
    for (slot_index, slot) in grid.slots.iter().enumerate() {
        let flux_rgb = slot_flux_rgb(slot, n, lights, spectral);
        let rays = grid.grid(slot_index);
        for row in 0..n - 1 {
            for column in 0..n - 1 {
                let corner = |r: usize, c: usize| &rays[r * n + c];
                let quad = [
                    corner(row, column),
                    corner(row, column + 1),
                    corner(row + 1, column + 1),
                    corner(row + 1, column),
                ];
                let gain = quad_gain(
                    quad.map(|ray| ray.sensor_mm),
                    quad.map(|ray| ray.rho),
                    quad.map(|ray| ray.tau),
                    min_area,
                );
                stats.count(gain.kind);
                if gain.kind == QuadKind::Culled {
                    continue;
                }
                let colour = flux_rgb.map(|c| c * gain.gain);
                let vertices = quad.map(|ray| Vertex::of(ray, settings));
                for triangle in [[0, 1, 2], [0, 2, 3]] {
                    draw_triangle(image, triangle.map(|k| vertices[k]), colour, &masks);
                }
            }
        }
    }
    Ok(stats)
}

/// A triangle corner: pixel position and the interpolated attributes (τ, ρ, x_a, y_a).
#[derive(Debug, Clone, Copy)]
struct Vertex {
    pixel: [f64; 2],
    attributes: [f32; 4],
}

impl Vertex {
    fn of(ray: &RaySample<f32>, settings: &RenderSettings) -> Vertex {
        let pixel = settings
            .mapping
            .to_pixel(ray.sensor_mm[0], ray.sensor_mm[1]);
        Vertex {
            pixel: pixel.map(|p| p as f64),
            attributes: [ray.tau, ray.rho, ray.stop[0], ray.stop[1]],
        }
    }
}

/// Twice the signed area of (a, b, p): > 0 when p is left of a → b in a y-up frame.
fn edge_function(a: [f64; 2], b: [f64; 2], p: [f64; 2]) -> f64 {
    (b[0] - a[0]) * (p[1] - a[1]) - (b[1] - a[1]) * (p[0] - a[0])
}

/// Whether a pixel centre exactly on directed edge a → b belongs to the triangle: one of
/// the two directions of every edge owns it, so a shared edge is drawn once.
fn owns_edge(a: [f64; 2], b: [f64; 2]) -> bool {
    let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
    dy > 0.0 || (dy == 0.0 && dx > 0.0)
}

/// Adds one triangle: every pixel centre inside gets `colour` × the masked, interpolated
/// weight.
fn draw_triangle(
    image: &mut HdrImage,
    vertices: [Vertex; 3],
    colour: [f32; 3],
    masks: &MaskParameters,
) {
    let [mut a, mut b, c] = vertices;
    let mut area = edge_function(a.pixel, b.pixel, c.pixel);
    if area == 0.0 || !area.is_finite() {
        return;
    }
    if area < 0.0 {
        std::mem::swap(&mut a, &mut b);
        area = -area;
    }
    let xs = [a.pixel[0], b.pixel[0], c.pixel[0]];
    let ys = [a.pixel[1], b.pixel[1], c.pixel[1]];
    let low = |v: [f64; 3], size: u32| {
        (v.iter().cloned().fold(f64::INFINITY, f64::min) - 0.5)
            .ceil()
            .clamp(0.0, size as f64) as u32
    };
    let high = |v: [f64; 3], size: u32| {
        ((v.iter().cloned().fold(f64::NEG_INFINITY, f64::max) - 0.5).floor() + 1.0)
            .clamp(0.0, size as f64) as u32
    };
    let (x0, x1) = (low(xs, image.width), high(xs, image.width));
    let (y0, y1) = (low(ys, image.height), high(ys, image.height));
    let edges = [(b, c, a), (c, a, b), (a, b, c)];
    for row in y0..y1 {
        for column in x0..x1 {
            let p = [column as f64 + 0.5, row as f64 + 0.5];
            let mut weights = [0.0f64; 3];
            let mut inside = true;
            for (k, (from, to, _)) in edges.iter().enumerate() {
                let e = edge_function(from.pixel, to.pixel, p);
                if e < 0.0 || (e == 0.0 && !owns_edge(from.pixel, to.pixel)) {
                    inside = false;
                    break;
                }
                weights[k] = e / area;
            }
            if !inside {
                continue;
            }
            let attribute = |i: usize| {
                (weights[0] * a.attributes[i] as f64
                    + weights[1] * b.attributes[i] as f64
                    + weights[2] * c.attributes[i] as f64) as f32
            };
            let weight = attribute(0).max(0.0)
                * masks.rho_weight(attribute(1))
                * masks.iris_weight(attribute(2), attribute(3));
            if weight == 0.0 {
                continue;
            }
            let pixel = &mut image.pixels[row as usize * image.width as usize + column as usize];
            for ch in 0..3 {
                pixel[ch] += colour[ch] * weight;
            }
        }
    }
}
