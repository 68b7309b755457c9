//! Stage 5, shading: every pixel visits only its fine tile's quads, in ascending order:
//! it tests containment exactly as the baseline does ([`crate::tiled::quad_coverage`]),
//! interpolates τ, ρ and the stop position inside the quad
//! ([`QuadInterpolation`]), weights the quad's flux-conserving colour by
//! `max(τ, 0) × ρ fade × iris`, sums every ghost and wavelength, and writes the pixel once.

use rayon::prelude::*;

use crate::hdr_image::HdrImage;
use crate::iris::MaskParameters;
use crate::tiled::mean_value_coordinates::mean_value_coordinates;
use crate::tiled::quad_coverage::{CoverageTriangle, TRIANGLES};
use crate::tiled::tile_bins::TileBins;
use crate::tiled::tile_grid::TileGrid;
use crate::tiled::tiled_quad::TiledQuad;
use crate::tiled::tiled_settings::QuadInterpolation;

/// Work of the shading stage.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct ShadingCounts {
    /// Pixels written (each once): the pixels of fine tiles with at least one quad.
    pub pixel_writes: u64,
    /// Quad–pixel containment tests: Σ over fine tiles of quads × pixels.
    pub quad_pixel_tests: u64,
    /// (pixel, quad) pairs that added light.
    pub covered: u64,
}

/// The weight of `quad` at pixel centre `p` inside `triangle`, with barycentric weights
/// `weights` of the triangle's corners.
fn pixel_weight(
    quad: &TiledQuad,
    triangle: &CoverageTriangle,
    weights: [f64; 3],
    p: [f64; 2],
    interpolation: QuadInterpolation,
    masks: &MaskParameters,
) -> f32 {
    let mean_value = match interpolation {
        QuadInterpolation::MeanValue if !quad.is_folded() => {
            mean_value_coordinates(&quad.corners_px.map(|c| c.map(|v| v as f64)), p)
        }
        _ => None,
    };
    let attribute = |i: usize| match mean_value {
        Some(w) => (0..4)
            .map(|k| w[k] * quad.attributes[k][i] as f64)
            .sum::<f64>() as f32,
        None => {
            let [a, b, c] = triangle.corner;
            (weights[0] * quad.attributes[a][i] as f64
                + weights[1] * quad.attributes[b][i] as f64
                + weights[2] * quad.attributes[c][i] as f64) as f32
        }
    };
    attribute(0).max(0.0)
        * masks.rho_weight(attribute(1))
        * masks.iris_weight(attribute(2), attribute(3))
}

/// Shades one fine tile: returns its pixels (row-major over the tile) and counts.
fn shade_tile(
    image: &HdrImage,
    quads: &[TiledQuad],
    list: &[u32],
    pixels: [u32; 4],
    interpolation: QuadInterpolation,
    masks: &MaskParameters,
) -> (Vec<[f32; 4]>, ShadingCounts) {
    let [x0, x1, y0, y1] = pixels;
    let area = ((x1 - x0) * (y1 - y0)) as u64;
    let mut counts = ShadingCounts {
        pixel_writes: area,
        quad_pixel_tests: area * list.len() as u64,
        covered: 0,
    };
    let triangles: Vec<[Option<CoverageTriangle>; 2]> = list
        .iter()
        .map(|&q| TRIANGLES.map(|t| CoverageTriangle::new(&quads[q as usize].corners_px, t)))
        .collect();
    let bounds: Vec<[f64; 4]> = list
        .iter()
        .map(|&q| {
            let c = quads[q as usize].corners_px.map(|v| v.map(|x| x as f64));
            [
                c.iter().map(|v| v[0]).fold(f64::INFINITY, f64::min),
                c.iter().map(|v| v[0]).fold(f64::NEG_INFINITY, f64::max),
                c.iter().map(|v| v[1]).fold(f64::INFINITY, f64::min),
                c.iter().map(|v| v[1]).fold(f64::NEG_INFINITY, f64::max),
            ]
        })
        .collect();
    let mut out = Vec::with_capacity(area as usize);
    for row in y0..y1 {
        for column in x0..x1 {
            let mut pixel = image.pixel(column, row);
            let p = [column as f64 + 0.5, row as f64 + 0.5];
            for ((&q, pair), bound) in list.iter().zip(&triangles).zip(&bounds) {
                if p[0] < bound[0] || p[0] > bound[1] || p[1] < bound[2] || p[1] > bound[3] {
                    continue;
                }
                let quad = &quads[q as usize];
                let disjoint = matches!(pair, [Some(a), Some(b)] if a.positive == b.positive);
                for triangle in pair.iter().flatten() {
                    let Some(weights) = triangle.weights(p) else {
                        continue;
                    };
                    let weight = pixel_weight(quad, triangle, weights, p, interpolation, masks);
                    if weight != 0.0 {
                        counts.covered += 1;
                        for ch in 0..3 {
                            pixel[ch] += quad.colour[ch] * weight;
                        }
                    }
                    if disjoint {
                        break;
                    }
                }
            }
            out.push(pixel);
        }
    }
    (out, counts)
}

/// Stage 5: adds the quads of `fine_bins` to `image` (in parallel over fine tiles).
pub fn shade(
    image: &mut HdrImage,
    quads: &[TiledQuad],
    fine_bins: &TileBins,
    fine: &TileGrid,
    interpolation: QuadInterpolation,
    masks: &MaskParameters,
) -> ShadingCounts {
    let shaded: Vec<(usize, Vec<[f32; 4]>, ShadingCounts)> = (0..fine.count())
        .into_par_iter()
        .filter(|&tile| !fine_bins.tile(tile).is_empty())
        .map(|tile| {
            let (column, row) = (tile as u32 % fine.columns, tile as u32 / fine.columns);
            let pixels = fine.pixels(column, row);
            let (values, counts) = shade_tile(
                image,
                quads,
                fine_bins.tile(tile),
                pixels,
                interpolation,
                masks,
            );
            (tile, values, counts)
        })
        .collect();
    let mut total = ShadingCounts::default();
    for (tile, values, counts) in shaded {
        let (column, row) = (tile as u32 % fine.columns, tile as u32 / fine.columns);
        let [x0, x1, y0, y1] = fine.pixels(column, row);
        let mut index = 0;
        for y in y0..y1 {
            for x in x0..x1 {
                image.pixels[y as usize * image.width as usize + x as usize] = values[index];
                index += 1;
            }
        }
        total.pixel_writes += counts.pixel_writes;
        total.quad_pixel_tests += counts.quad_pixel_tests;
        total.covered += counts.covered;
    }
    total
}
