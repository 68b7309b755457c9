//! A contact sheet: frames of a sweep of incidence angles laid out in a near-square grid
//! of equal tiles over one image, row by row.

use flarefit_runtime::HdrImage;

/// Where the frames of a sheet go.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct SheetLayout {
    /// Frames per row.
    pub columns: u32,
    /// Rows.
    pub rows: u32,
    /// Size of one frame, pixels (at least 1 × 1).
    pub tile: [u32; 2],
}

impl SheetLayout {
    /// The layout of `frames` frames (at least 1) over an image of `size` pixels:
    /// ⌈√frames⌉ columns.
    pub fn new(frames: usize, size: [u32; 2]) -> SheetLayout {
        let frames = frames.max(1);
        let columns = (frames as f64).sqrt().ceil() as u32;
        let rows = (frames as u32).div_ceil(columns);
        SheetLayout {
            columns,
            rows,
            tile: [(size[0] / columns).max(1), (size[1] / rows).max(1)],
        }
    }

    /// Top-left pixel of frame `index`.
    pub fn origin(&self, index: usize) -> [u32; 2] {
        let (column, row) = (index as u32 % self.columns, index as u32 / self.columns);
        [column * self.tile[0], row * self.tile[1]]
    }
}

/// `count` incidence angles spread evenly over `[first, last]`, degrees (just `first` for
/// one).
pub fn sweep_angles(range_deg: [f64; 2], count: usize) -> Vec<f64> {
    let [first, last] = range_deg;
    (0..count)
        .map(|i| {
            if count == 1 {
                first
            } else {
                first + (last - first) * i as f64 / (count - 1) as f64
            }
        })
        .collect()
}

/// Copies `tile` into `sheet` with its top-left corner at `origin`, cut at the sheet's
/// edges.
pub fn paste(sheet: &mut HdrImage, tile: &HdrImage, origin: [u32; 2]) {
    let [x, y] = origin;
    for row in 0..tile.height.min(sheet.height.saturating_sub(y)) {
        for column in 0..tile.width.min(sheet.width.saturating_sub(x)) {
            sheet.pixels[((y + row) * sheet.width + x + column) as usize] = tile.pixel(column, row);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn nine_frames_make_a_three_by_three_sheet() {
        let layout = SheetLayout::new(9, [300, 90]);
        assert_eq!(
            (layout.columns, layout.rows, layout.tile),
            (3, 3, [100, 30])
        );
        assert_eq!(layout.origin(5), [200, 30]);
        let five = SheetLayout::new(5, [300, 200]);
        assert_eq!((five.columns, five.rows), (3, 2));
        assert_eq!(sweep_angles([0.0, 40.0], 5), [0.0, 10.0, 20.0, 30.0, 40.0]);
        assert_eq!(sweep_angles([7.0, 40.0], 1), [7.0]);
    }

    #[test]
    fn a_pasted_tile_is_cut_at_the_sheet_edge() {
        let mut sheet = HdrImage::black(4, 3);
        let mut tile = HdrImage::black(3, 3);
        for (i, pixel) in tile.pixels.iter_mut().enumerate() {
            *pixel = [i as f32 + 1.0, 0.0, 0.0, 0.0];
        }
        paste(&mut sheet, &tile, [2, 1]);
        assert_eq!(sheet.pixel(2, 1)[0], 1.0);
        assert_eq!(sheet.pixel(3, 2)[0], 5.0);
        assert_eq!(sheet.pixel(1, 1)[0], 0.0);
        assert_eq!(sheet.pixels.iter().filter(|p| p[0] > 0.0).count(), 4);
    }
}
