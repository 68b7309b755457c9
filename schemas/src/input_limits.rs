//! Documented limits on what flarefit reads: sizes a real lens, scene or fit never reaches,
//! so that a hostile or broken input is refused at validation with a clear error instead of
//! exhausting memory or time later. ARCHITECTURE.md ("Adversarial inputs") lists them.

/// Largest lens, scene or fit config file read, bytes (1 MiB; the library's largest lens
/// file, canon-zoom, is 6.6 KB).
pub const MAX_TEXT_FILE_BYTES: u64 = 1 << 20;

/// Most interfaces of a lens (the library's largest, canon-zoom, has 34; a 128-interface
/// lens has 8,128 interface pairs).
pub const MAX_INTERFACES: usize = 128;

/// Most zoom positions of a lens.
pub const MAX_ZOOM_POSITIONS: usize = 64;

/// Most characters of a lens name or a zoom position name (both become parts of file names).
pub const MAX_NAME_CHARS: usize = 100;

/// Largest |radius of curvature|, mm (10 km: flatter than any real surface; 0 is flat).
pub const MAX_ABS_RADIUS_MM: f64 = 1e7;

/// Largest axial thickness (vertex to vertex, or last vertex to sensor), mm.
pub const MAX_THICKNESS_MM: f64 = 1e4;

/// Smallest and largest clear semi-aperture of an interface, mm.
pub const SEMI_APERTURE_RANGE_MM: [f64; 2] = [1e-3, 1e3];

/// Smallest and largest sensor width or height, mm.
pub const SENSOR_SIZE_RANGE_MM: [f64; 2] = [0.1, 1e3];

/// Largest refractive index n_d of a medium (the densest optical glasses are near 2.1).
pub const MAX_REFRACTIVE_INDEX: f64 = 5.0;

/// Largest Abbe number v_d (fluorite is about 95).
pub const MAX_ABBE_NUMBER: f64 = 500.0;

/// Smallest and largest design wavelength of a coating film, nm.
pub const COATING_WAVELENGTH_RANGE_NM: [f64; 2] = [100.0, 5000.0];

/// Smallest and largest refractive index of a coating film.
pub const COATING_INDEX_RANGE: [f64; 2] = [1.0, MAX_REFRACTIVE_INDEX];

/// Most ghosts one fit traces and fits (canon-zoom with all pairs has 528).
pub const MAX_GHOSTS_PER_FIT: usize = 2000;

/// Most training samples of one ghost's selection blocks: selection zones × wavelengths ×
/// grid² (2²⁴ ≈ 16.8 M samples, about 2 GB at 120 B each; the reference defaults need
/// 13 × 3 × 80² ≈ 250 k).
pub const MAX_SELECTION_SAMPLES_PER_GHOST: usize = 1 << 24;

/// Most training samples of one ghost's full dataset (`flarefit dataset`, held in memory
/// one ghost at a time): zones × wavelengths × grid² (2²⁵ ≈ 33.6 M samples, about 4 GB at
/// 120 B each; the reference defaults need 241 × 3 × 80² ≈ 4.6 M).
pub const MAX_DATASET_SAMPLES_PER_GHOST: usize = 1 << 25;

/// Most frames of a `flarefit render --sheet` contact sheet.
pub const MAX_SHEET_FRAMES: usize = 256;
