//! The table on the GPU: coefficients, domains, and each ghost's term structure, uploaded
//! once.

use wgpu::util::DeviceExt;

use crate::flare_table::FlareTable;
use crate::runtime_error::RuntimeError;
use flarefit_schemas::coefficient_table::OUTPUT_COUNT;

/// Most distinct monomials per ghost the GPU kernel holds (`MAX_MONOMIALS` in
/// `grid_evaluation.wgsl`, the length of its per-ray monomial array): enough for every
/// output at the fitter's reference term budgets (12 terms for six outputs, 20 for each of
/// `x_s`, `y_s` and `rho_sq_rest`: 132), even with no monomial shared between outputs.
pub const MAX_GPU_MONOMIALS: usize = 144;

/// Words per ghost in the ghost word buffer (`GHOST_STRIDE` in the shaders).
pub(crate) const GHOST_WORDS: usize = 6 + OUTPUT_COUNT + 3;

/// The uploaded table.
pub(crate) struct GpuTable {
    pub ghost_words: wgpu::Buffer,
    pub coefficients: wgpu::Buffer,
    pub domains: wgpu::Buffer,
    pub monomials: wgpu::Buffer,
    pub term_monomials: wgpu::Buffer,
}

impl GpuTable {
    /// Flattens and uploads `table`.
    pub fn upload(device: &wgpu::Device, table: &FlareTable) -> Result<GpuTable, RuntimeError> {
        if table.ghosts().is_empty() {
            return Err(RuntimeError::setting(
                "table.ghosts",
                0,
                "the GPU renderer needs at least one ghost",
            ));
        }
        let zones = table.header().zone_count();
        let mut words = Vec::with_capacity(table.ghosts().len() * GHOST_WORDS);
        let (mut coefficients, mut domains, mut monomials, mut term_monomials) =
            (Vec::new(), Vec::new(), Vec::new(), Vec::new());
        for (ghost, structure) in table.ghosts().iter().zip(table.structures()) {
            if structure.monomials.len() > MAX_GPU_MONOMIALS {
                return Err(RuntimeError::GpuCapacity {
                    what: format!("{} monomials", ghost.label()),
                    value: structure.monomials.len() as u64,
                    limit: MAX_GPU_MONOMIALS as u64,
                });
            }
            let mut entry = [0u32; GHOST_WORDS];
            entry[0] = coefficients.len() as u32;
            entry[1] = structure.total_terms() as u32;
            entry[3] = monomials.len() as u32;
            entry[4] = structure.monomials.len() as u32;
            entry[5] = term_monomials.len() as u32;
            for (slot, start) in entry[6..6 + OUTPUT_COUNT + 1]
                .iter_mut()
                .zip(structure.output_term_starts)
            {
                *slot = start as u32;
            }
            entry[6 + OUTPUT_COUNT + 1] = u32::from_le_bytes(structure.max_exponents);
            entry[6 + OUTPUT_COUNT + 2] = domains.len() as u32;
            words.extend_from_slice(&entry);
            coefficients.extend_from_slice(&ghost.coefficients);
            domains.extend(
                ghost
                    .domains
                    .iter()
                    .map(|d| [d.x_min_mm, d.x_max_mm, d.y_min_mm, d.y_max_mm]),
            );
            monomials.extend(structure.monomials.iter().map(|m| u32::from_le_bytes(*m)));
            term_monomials.extend(structure.term_monomials.iter().map(|&t| t as u32));
        }
        debug_assert_eq!(domains.len(), zones * table.ghosts().len());
        let storage = |label: &str, contents: &[u8]| {
            device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
                label: Some(label),
                contents,
                usage: wgpu::BufferUsages::STORAGE,
            })
        };
        Ok(GpuTable {
            ghost_words: storage("flarefit ghost words", bytemuck::cast_slice(&words)),
            coefficients: storage("flarefit coefficients", bytemuck::cast_slice(&coefficients)),
            domains: storage("flarefit domains", bytemuck::cast_slice(&domains)),
            monomials: storage("flarefit monomials", bytemuck::cast_slice(&monomials)),
            term_monomials: storage(
                "flarefit term monomials",
                bytemuck::cast_slice(&term_monomials),
            ),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The shaders' ghost stride, output count and monomial capacity are the Rust ones.
    #[test]
    fn the_shaders_ghost_layout_constants_match() {
        let layouts = include_str!("../../shaders/shared_layouts.wgsl");
        assert!(
            layouts.contains(&format!("const GHOST_STRIDE: u32 = {GHOST_WORDS}u;")),
            "GHOST_STRIDE is not {GHOST_WORDS}"
        );
        assert!(
            layouts.contains(&format!("const OUTPUT_COUNT: u32 = {OUTPUT_COUNT}u;")),
            "OUTPUT_COUNT is not {OUTPUT_COUNT}"
        );
        let evaluation = include_str!("../../shaders/grid_evaluation.wgsl");
        assert!(
            evaluation.contains(&format!("const MAX_MONOMIALS: u32 = {MAX_GPU_MONOMIALS}u;")),
            "MAX_MONOMIALS is not {MAX_GPU_MONOMIALS}"
        );
        assert!(
            evaluation.contains(&format!("var values: array<f32, {MAX_GPU_MONOMIALS}>;")),
            "the monomial array does not hold {MAX_GPU_MONOMIALS}"
        );
    }
}
