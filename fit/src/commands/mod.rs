//! One module per `flarefit` command. Each exposes `run(...)` and prints its own output.

pub mod argument_parsers;
pub mod batch_command;
pub mod bench_all;
pub mod bench_fit;
pub mod bench_gpu_frame;
pub mod bench_raster;
pub mod bench_render;
pub mod bench_trace;
pub mod dataset_command;
pub mod export_command;
pub mod fit_command;
pub mod lens_draw;
pub mod lens_export;
pub mod lens_ghosts;
pub mod lens_import;
pub mod lens_info;
pub mod render_command;
pub mod table_info;
pub mod trace_one_ray;
pub mod validate_command;
