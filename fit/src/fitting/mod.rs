//! The fitting pipeline: for each ghost, choose one monomial set per output on a few
//! selection zones (greedy sparse search), then fit coefficients in every zone and
//! wavelength, stream the ghost into the table, and move on. The problem (ghosts, zones,
//! rays) lives here; the solver in [`crate::solver`] knows nothing of lenses.

pub mod block_source;
pub mod deterministic_subsample;
pub mod fit_phases;
pub mod flagged_zone_counts;
pub mod ghost_fit;
pub mod held_out_term_check;
pub mod lens_fit;
pub mod output_systems;
pub mod rim_crossing_reweighting;
pub mod zone_fit;
pub mod zone_refinement;

pub use fit_phases::FitPhases;
pub use ghost_fit::{fit_ghost, GhostFitReport, LargerSetChecks};
pub use lens_fit::{
    fit_lens, fit_lens_ghost_range, fit_lens_with_tracer, fitted_ghosts, FitProgress, LensFitReport,
};
