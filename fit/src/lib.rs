//! flarefit: training data generation, the greedy sparse polynomial fitter, and the commands
//! of the `flarefit` binary.

pub mod batch;
pub mod cli;
pub mod commands;
pub mod export;
pub mod fitting;
pub mod lens_argument;
pub mod output_guard;
pub mod rendering;
pub mod solver;
pub mod tracer_benchmark;
pub mod training;
pub mod validation;
