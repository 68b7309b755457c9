//! The headless Bevy app on lavapipe (or any adapter): a file that is not a table is a
//! load error from Bevy's asset server naming the file, not a panic and not a silent
//! frame without a flare. Skips with a message when wgpu finds no adapter, unless
//! FLAREFIT_REQUIRE_GPU=1.

use flarefit_bevy::{render_headless_frames, FlareLight, HeadlessFlareScene};
use flarefit_runtime::gpu::request_headless_gpu;

fn adapter_or_skip() -> bool {
    let required = std::env::var("FLAREFIT_REQUIRE_GPU").is_ok_and(|v| v == "1");
    match pollster::block_on(request_headless_gpu()).unwrap() {
        Some(_) => true,
        None if !required => {
            eprintln!("skipping: no wgpu adapter");
            false
        }
        None => panic!("FLAREFIT_REQUIRE_GPU=1 but wgpu found no adapter"),
    }
}

/// A white light of intensity 1 at incidence θ and azimuth φ (degrees) for a camera at the
/// origin looking along −z: the entity sits 1000 units toward the light.
fn light_at(
    incidence_deg: f64,
    azimuth_deg: f64,
) -> (FlareLight, bevy_transform::components::Transform) {
    let (theta, phi) = (incidence_deg.to_radians(), azimuth_deg.to_radians());
    // The beam travels along (−sin φ sin θ, cos φ sin θ, cos θ); the light is opposite.
    let toward = [
        phi.sin() * theta.sin(),
        -phi.cos() * theta.sin(),
        -theta.cos(),
    ];
    let position = toward.map(|c| (1000.0 * c) as f32);
    (
        FlareLight::white(1.0),
        bevy_transform::components::Transform::from_xyz(position[0], position[1], position[2]),
    )
}

#[test]
fn a_table_that_is_not_a_table_is_a_load_error_naming_the_file() {
    if !adapter_or_skip() {
        return;
    }
    let folder = tempfile::tempdir().unwrap();
    flarefit_schemas::atomic_write::write_atomically(
        folder.path().join("broken.fft"),
        b"not a table",
    )
    .unwrap();
    let scene = HeadlessFlareScene {
        asset_folder: folder.path().to_path_buf(),
        table: "broken.fft".into(),
        width: 32,
        height: 32,
        camera: bevy_transform::components::Transform::IDENTITY,
        grid_size: 8,
        max_lights: 1,
        frames: vec![vec![light_at(3.0, 0.0)]],
    };
    let error = render_headless_frames(&scene).unwrap_err().to_string();
    assert!(error.contains("broken.fft"), "{error}");
}
