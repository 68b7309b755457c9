//! A coefficient table ready for evaluation: loaded through the schemas crate's validated
//! loader, with each ghost's term structure flattened once.

use std::path::Path;

use flarefit_schemas::coefficient_table::{
    CoefficientTable, GhostTable, TableHeader, IN_MEMORY_TABLE_NAME, OUTPUT_COUNT,
};

use crate::runtime_error::RuntimeError;

/// The term structure of one ghost, shared by all its zones and wavelengths.
#[derive(Debug, Clone, PartialEq)]
pub struct GhostStructure {
    /// Reflecting interfaces `[a, b]`.
    pub interfaces: [u16; 2],
    /// Distinct monomials: exponents of `(x_p, y_p, r_p, 1 − r_p)`.
    pub monomials: Vec<[u8; 4]>,
    /// Largest exponent of each input over the monomials: the powers computed per ray.
    pub max_exponents: [u8; 4],
    /// Monomial index of every term, outputs concatenated in storage order.
    pub term_monomials: Vec<u16>,
    /// Output `o` owns terms `output_term_starts[o]..output_term_starts[o + 1]`.
    pub output_term_starts: [usize; OUTPUT_COUNT + 1],
}

impl GhostStructure {
    /// The structure of a validated ghost.
    pub fn of(ghost: &GhostTable) -> GhostStructure {
        let mut max_exponents = [0u8; 4];
        for monomial in &ghost.monomials {
            for (slot, exponent) in max_exponents.iter_mut().zip(monomial) {
                *slot = (*slot).max(*exponent);
            }
        }
        let mut output_term_starts = [0usize; OUTPUT_COUNT + 1];
        for (output, terms) in ghost.output_terms.iter().enumerate() {
            output_term_starts[output + 1] = output_term_starts[output] + terms.len();
        }
        GhostStructure {
            interfaces: ghost.interfaces,
            monomials: ghost.monomials.clone(),
            max_exponents,
            term_monomials: ghost.output_terms.iter().flatten().copied().collect(),
            output_term_starts,
        }
    }

    /// Terms of all outputs together.
    pub fn total_terms(&self) -> usize {
        self.output_term_starts[OUTPUT_COUNT]
    }
}

/// A validated coefficient table and the structure of each of its ghosts.
#[derive(Debug, Clone, PartialEq)]
pub struct FlareTable {
    table: CoefficientTable,
    structures: Vec<GhostStructure>,
}

impl FlareTable {
    /// Loads and validates the table file at `path`.
    pub fn load(path: impl AsRef<Path>) -> Result<FlareTable, RuntimeError> {
        Ok(FlareTable::prepare(CoefficientTable::load(path)?))
    }

    /// Checks and validates table file bytes; errors name `name_for_errors`.
    pub fn from_bytes(bytes: &[u8], name_for_errors: &str) -> Result<FlareTable, RuntimeError> {
        Ok(FlareTable::prepare(CoefficientTable::from_bytes(
            bytes,
            name_for_errors,
        )?))
    }

    /// Validates a table built in memory.
    pub fn new(table: CoefficientTable) -> Result<FlareTable, RuntimeError> {
        table.validate(IN_MEMORY_TABLE_NAME)?;
        Ok(FlareTable::prepare(table))
    }

    fn prepare(table: CoefficientTable) -> FlareTable {
        let structures = table.ghosts.iter().map(GhostStructure::of).collect();
        FlareTable { table, structures }
    }

    /// The table.
    pub fn table(&self) -> &CoefficientTable {
        &self.table
    }

    /// Its header.
    pub fn header(&self) -> &TableHeader {
        &self.table.header
    }

    /// Its ghosts.
    pub fn ghosts(&self) -> &[GhostTable] {
        &self.table.ghosts
    }

    /// The structure of ghost `index`, in table order.
    pub fn structures(&self) -> &[GhostStructure] {
        &self.structures
    }

    /// Number of wavelengths.
    pub fn wavelength_count(&self) -> usize {
        self.table.header.wavelength_count()
    }
}
