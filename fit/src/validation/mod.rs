//! `flarefit validate`: how wrong a table's polynomials are against the exact tracer, where,
//! and what they cost to evaluate; and the stress suite of stiff and extreme cases.

pub mod evaluation_timing;
pub mod finite_checks;
pub mod ghost_subset_fit;
pub mod held_out_error;
pub mod held_out_sampling;
pub mod held_out_summary;
pub mod held_out_validation;
pub mod image_comparison;
pub mod output_error_statistics;
pub mod pareto_front;
pub mod sag_crossing;
pub mod stress_cases;
pub mod stress_fixtures;
pub mod svg_chart;
pub mod term_zone_sweep;
pub mod validation_plots;
pub mod validation_report;
pub mod validity_agreement;

pub use held_out_error::{
    measure_held_out_error, GhostHeldOutError, HeldOutOptions, OutputErrorStatistics,
};
