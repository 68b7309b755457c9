//! A linear HDR image: RGBA f32 pixels, row 0 at the top; each channel holds sensor
//! irradiance (the light's intensity units per mm² of sensor).

/// A linear RGBA image.
#[derive(Debug, Clone, PartialEq)]
pub struct HdrImage {
    /// Width, pixels.
    pub width: u32,
    /// Height, pixels.
    pub height: u32,
    /// Row-major pixels, row 0 at the top.
    pub pixels: Vec<[f32; 4]>,
}

impl HdrImage {
    /// A black image.
    pub fn black(width: u32, height: u32) -> HdrImage {
        HdrImage {
            width,
            height,
            pixels: vec![[0.0; 4]; width as usize * height as usize],
        }
    }

    /// Σ over pixels of each colour channel times the pixel area `pixel_area_mm2`: the
    /// flux the image holds, per channel.
    pub fn total_flux(&self, pixel_area_mm2: f64) -> [f64; 3] {
        let mut sum = [0.0f64; 3];
        for pixel in &self.pixels {
            for c in 0..3 {
                sum[c] += pixel[c] as f64;
            }
        }
        sum.map(|s| s * pixel_area_mm2)
    }

    /// Σ |a − b| over the colour channels of every pixel, over Σ |b|: the relative L1
    /// difference to `reference` (same size).
    pub fn relative_l1_difference(&self, reference: &HdrImage) -> f64 {
        let (mut difference, mut norm) = (0.0f64, 0.0f64);
        for (a, b) in self.pixels.iter().zip(&reference.pixels) {
            for c in 0..3 {
                difference += (a[c] as f64 - b[c] as f64).abs();
                norm += (b[c] as f64).abs();
            }
        }
        if norm == 0.0 {
            difference
        } else {
            difference / norm
        }
    }

    /// Share of lit pixels (non-zero in either image) whose largest channel difference to
    /// `reference` exceeds `relative_tolerance` × the larger of the two pixels' largest
    /// channel magnitudes.
    pub fn mismatched_pixel_fraction(&self, reference: &HdrImage, relative_tolerance: f32) -> f64 {
        let (mut lit, mut mismatched) = (0usize, 0usize);
        for (a, b) in self.pixels.iter().zip(&reference.pixels) {
            let magnitude = (0..3)
                .map(|c| a[c].abs().max(b[c].abs()))
                .fold(0.0f32, f32::max);
            if magnitude == 0.0 {
                continue;
            }
            lit += 1;
            let difference = (0..3).map(|c| (a[c] - b[c]).abs()).fold(0.0f32, f32::max);
            if difference > relative_tolerance * magnitude {
                mismatched += 1;
            }
        }
        if lit == 0 {
            0.0
        } else {
            mismatched as f64 / lit as f64
        }
    }

    /// The pixel at (`column`, `row`).
    pub fn pixel(&self, column: u32, row: u32) -> [f32; 4] {
        self.pixels[row as usize * self.width as usize + column as usize]
    }
}
