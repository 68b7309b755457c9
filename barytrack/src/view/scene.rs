//! Builds the recording frame by frame while the run is tracked.

use std::collections::HashMap;
use std::path::Path;

use nalgebra::{Matrix3, Rotation3, UnitQuaternion};
use rerun::{
    Boxes3D, Color, Ellipsoids3D, FillMode, LineStrips3D, Pinhole, Points3D, RecordingStream,
    RecordingStreamBuilder, Transform3D, ViewCoordinates,
};

use crate::error::{BarytrackError, Result};
use crate::geometry::Vec3;
use crate::io::atomic_file::temporary_path;
use crate::io::organism::{Organism, SensoryCell};
use crate::io::RunPaths;
use crate::locate::{Method, TrackerSettings};
use crate::pipeline::{for_each_estimate, LocateSummary};

/// Radius of a food sphere and of its detection halo (length unit).
pub const FOOD_RADIUS: f32 = 0.12;
pub const HALO_RADIUS: f32 = 0.35;
/// Most points kept for the static path line.
const MAX_PATH_POINTS: usize = 100_000;

/// What was written.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ViewSummary {
    pub frames_logged: u64,
}

fn f32x3(v: &Vec3) -> [f32; 3] {
    [v.x as f32, v.y as f32, v.z as f32]
}

fn quaternion(q: &UnitQuaternion<f64>) -> rerun::Quaternion {
    rerun::Quaternion::from_xyzw([q.i as f32, q.j as f32, q.k as f32, q.w as f32])
}

/// A distinct, stable colour for a food item (golden-ratio hue steps).
pub fn food_color(item: u64, alpha: u8) -> Color {
    let hue = (item as f64 * 0.618_033_988_749_895).fract() * 6.0;
    let x = 1.0 - (hue % 2.0 - 1.0).abs();
    let (r, g, b) = match hue as u32 {
        0 => (1.0, x, 0.0),
        1 => (x, 1.0, 0.0),
        2 => (0.0, 1.0, x),
        3 => (0.0, x, 1.0),
        4 => (x, 0.0, 1.0),
        _ => (1.0, 0.0, x),
    };
    let c = |v: f64| (60.0 + 195.0 * v) as u8;
    Color::from_unmultiplied_rgba(c(r), c(g), c(b), alpha)
}

/// Rotation from a camera frame (x right, y down, z forward) to the body
/// frame for a cell looking along `direction`, with body +z as "up" where possible.
pub fn camera_to_body(direction: &Vec3) -> UnitQuaternion<f64> {
    let forward = direction.normalize();
    let hint = if forward.z.abs() < 0.95 {
        Vec3::z()
    } else {
        Vec3::y()
    };
    let up = (hint - forward * hint.dot(&forward)).normalize();
    let down = -up;
    let right = down.cross(&forward);
    UnitQuaternion::from_rotation_matrix(&Rotation3::from_matrix_unchecked(Matrix3::from_columns(
        &[right, down, forward],
    )))
}

fn recording_error(error: impl std::fmt::Display) -> BarytrackError {
    BarytrackError::Runtime(format!("rerun recording: {error}"))
}

fn log_static_scene(rec: &RecordingStream, organism: &Organism) -> Result<()> {
    rec.log_static("world", &ViewCoordinates::RIGHT_HAND_Z_UP())
        .map_err(recording_error)?;
    rec.log_static(
        "world/organism/body",
        &Ellipsoids3D::from_centers_and_radii([[0.0f32, 0.0, 0.0]], [organism.body_radius as f32])
            .with_colors([Color::from_unmultiplied_rgba(255, 255, 255, 255)])
            .with_fill_mode(FillMode::Solid),
    )
    .map_err(recording_error)?;
    rec.log_static(
        "world/organism/cells",
        &Points3D::new(organism.sensors.iter().map(|s| f32x3(&s.position)))
            .with_radii([0.03f32])
            .with_colors([Color::from_unmultiplied_rgba(255, 200, 0, 255)]),
    )
    .map_err(recording_error)?;
    for sensor in &organism.sensors {
        log_sensor_camera(rec, sensor)?;
    }
    Ok(())
}

fn log_sensor_camera(rec: &RecordingStream, sensor: &SensoryCell) -> Result<()> {
    let path = format!("world/organism/sensor_{}", sensor.id);
    rec.log_static(
        path.as_str(),
        &Transform3D::from_translation_rotation(
            f32x3(&sensor.position),
            quaternion(&camera_to_body(&sensor.direction)),
        ),
    )
    .map_err(recording_error)?;
    let fov = (2.0 * sensor.half_angle).clamp(0.2, 2.8) as f32;
    let width = 640.0f32;
    let height = 480.0f32;
    let focal = 0.5 * height / (0.5 * fov).tan();
    rec.log_static(
        path.as_str(),
        &Pinhole::from_focal_length_and_resolution([focal, focal], [width, height])
            .with_image_plane_distance(0.2f32),
    )
    .map_err(recording_error)
}

/// Writes the recording of `run` to `out` (atomically: a temporary file is
/// renamed once the recording is complete), logging every `every`-th frame.
pub fn write_recording(
    run: &Path,
    method: Method,
    settings: TrackerSettings,
    every: u64,
    out: &Path,
) -> Result<ViewSummary> {
    let organism = Organism::read(&RunPaths::in_directory(run).organism)?;
    if let Some(parent) = out.parent().filter(|p| !p.as_os_str().is_empty()) {
        std::fs::create_dir_all(parent).map_err(|e| BarytrackError::io(parent, e))?;
    }
    let temporary = temporary_path(out);
    let rec = RecordingStreamBuilder::new("barytrack")
        .recording_id(format!("barytrack-{}", run.display()))
        .recording_name(format!("barytrack {} ({method})", run.display()))
        .save(&temporary)
        .map_err(recording_error)?;
    let result = (|| -> Result<ViewSummary> {
        log_static_scene(&rec, &organism)?;
        let mut foods: HashMap<u64, Vec3> = HashMap::new();
        let mut low = Vec3::repeat(f64::INFINITY);
        let mut high = Vec3::repeat(f64::NEG_INFINITY);
        let mut path: Vec<[f32; 3]> = Vec::new();
        let mut path_stride = 1u64;
        let mut frames_logged = 0u64;
        let mut seen = 0u64;
        let mut counts = LocateSummary::default();
        for_each_estimate(
            run,
            method,
            settings,
            &mut counts,
            |frame, estimate, located, detections| {
                for food in located {
                    foods.insert(food.item, food.global);
                }
                foods.retain(|item, _| frame.observations.iter().any(|o| o.item == *item));
                let pose = estimate.pose;
                low = low.inf(&pose.position);
                high = high.sup(&pose.position);
                for g in foods.values() {
                    low = low.inf(g);
                    high = high.sup(g);
                }
                if seen % path_stride == 0 {
                    path.push(f32x3(&pose.position));
                    if path.len() >= MAX_PATH_POINTS {
                        path = path.iter().step_by(2).copied().collect();
                        path_stride *= 2;
                    }
                }
                seen += 1;
                if (seen - 1) % every != 0 {
                    return Ok(());
                }
                frames_logged += 1;
                rec.set_time_sequence("frame", frame.frame as i64);
                rec.log(
                    "world/organism",
                    &Transform3D::from_translation_rotation(
                        f32x3(&pose.position),
                        quaternion(&pose.rotation),
                    ),
                )
                .map_err(recording_error)?;
                let mut items: Vec<u64> = foods.keys().copied().collect();
                items.sort_unstable();
                rec.log(
                    "world/foods",
                    &Ellipsoids3D::from_centers_and_radii(
                        items.iter().map(|i| f32x3(&foods[i])),
                        items.iter().map(|_| FOOD_RADIUS),
                    )
                    .with_colors(items.iter().map(|&i| food_color(i, 255)))
                    .with_fill_mode(FillMode::Solid),
                )
                .map_err(recording_error)?;
                let mut detected: Vec<u64> = detections
                    .iter()
                    .map(|d| d.item)
                    .filter(|i| foods.contains_key(i))
                    .collect();
                detected.sort_unstable();
                detected.dedup();
                rec.log(
                    "world/halos",
                    &Ellipsoids3D::from_centers_and_radii(
                        detected.iter().map(|i| f32x3(&foods[i])),
                        detected.iter().map(|_| HALO_RADIUS),
                    )
                    .with_colors(detected.iter().map(|&i| food_color(i, 60)))
                    .with_fill_mode(FillMode::Solid),
                )
                .map_err(recording_error)?;
                let lines: Vec<Vec<[f32; 3]>> = detections
                    .iter()
                    .filter_map(|d| {
                        let food = foods.get(&d.item)?;
                        let cell = organism.sensor(d.sensor)?;
                        Some(vec![
                            f32x3(&pose.body_to_global(&cell.position)),
                            f32x3(food),
                        ])
                    })
                    .collect();
                rec.log(
                    "world/detections",
                    &LineStrips3D::new(lines)
                        .with_radii([0.01f32])
                        .with_colors([Color::from_unmultiplied_rgba(255, 255, 160, 200)]),
                )
                .map_err(recording_error)?;
                Ok(())
            },
        )?;
        if low.x.is_finite() {
            let center = (low + high) / 2.0;
            let half = (high - low) / 2.0;
            rec.log_static(
                "world/bounds",
                &Boxes3D::from_centers_and_half_sizes([f32x3(&center)], [f32x3(&half)])
                    .with_colors([Color::from_unmultiplied_rgba(160, 160, 160, 255)])
                    .with_fill_mode(FillMode::MajorWireframe),
            )
            .map_err(recording_error)?;
        }
        rec.log_static(
            "world/path",
            &LineStrips3D::new([path])
                .with_radii([0.015f32])
                .with_colors([Color::from_unmultiplied_rgba(120, 170, 255, 255)]),
        )
        .map_err(recording_error)?;
        Ok(ViewSummary { frames_logged })
    })();
    let flushed = rec.flush_blocking().map_err(recording_error);
    drop(rec);
    match result.and_then(|summary| flushed.map(|()| summary)) {
        Ok(summary) => {
            std::fs::rename(&temporary, out).map_err(|e| BarytrackError::io(out, e))?;
            Ok(summary)
        }
        Err(error) => {
            let _ = std::fs::remove_file(&temporary);
            Err(error)
        }
    }
}
