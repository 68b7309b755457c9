//! Frame production, the library behind `flarefit render`, the bench commands and the
//! image checks of `flarefit validate`: where a frame's ray grids come from, how a frame is
//! rendered on the CPU or the GPU, how it becomes a picture, and how frames are timed.
//!
//! A frame flows one way: a [`RayGridSource`] (a fitted table through the runtime's
//! evaluator, or the exact tracer of `flarefit_lenses`, peers behind one trait) makes the
//! ray grids of a prepared light; the runtime's rasterizer draws them ([`render_on_cpu`]),
//! or the runtime's GPU renderer evaluates and draws a fitted table
//! ([`GpuFrameRenderer`]); [`tone_mapping`] and [`image_encoding`] turn the linear image into
//! PNG or EXR bytes. [`frame_timing`] is the one timing service of every benchmark, and
//! [`timing_table`] the tables they time.
//!
//! Units: sensor positions in mm on the sensor plane, angles in degrees at the API, images
//! in linear irradiance per pixel (the runtime's units).

pub mod contact_sheet;
pub mod cpu_frame;
pub mod fitted_table_source;
pub mod frame_timing;
pub mod gpu_frame;
pub mod image_encoding;
pub mod ray_grid_source;
pub mod rendered_frame;
pub mod renderer_config;
pub mod source_selection;
pub mod timing_table;
pub mod tone_mapping;
pub mod traced_ray_grid;
pub mod traced_source;

pub use cpu_frame::render_on_cpu;
pub use fitted_table_source::FittedTableSource;
pub use gpu_frame::GpuFrameRenderer;
pub use ray_grid_source::RayGridSource;
pub use rendered_frame::RenderedFrame;
pub use renderer_config::RendererConfigBuilder;
pub use source_selection::source_from_arguments;
pub use traced_ray_grid::traced_ray_grid;
pub use traced_source::TracedSource;
