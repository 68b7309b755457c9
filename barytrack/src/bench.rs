//! `barytrack bench`: frames per second of `locate` for each method on a
//! large simulated run, and peak memory. Each method runs as its own child
//! process (`barytrack locate ... --stats`, which prints the figures on
//! stdout), so each peak memory figure
//! (VmHWM from /proc/self/status) is that method's alone. Timings are printed,
//! never asserted.

use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Instant;

use crate::error::{BarytrackError, Result};
use crate::locate::Method;
use crate::simulate::{write_simulated_run, SimulationConfig};

/// Peak resident memory of this process in KiB (VmHWM), where the OS reports it.
pub fn peak_memory_kib() -> Option<u64> {
    let status = std::fs::read_to_string("/proc/self/status").ok()?;
    status
        .lines()
        .find(|l| l.starts_with("VmHWM:"))
        .and_then(|l| l.split_whitespace().nth(1))
        .and_then(|v| v.parse().ok())
}

/// The line `locate --stats` prints on stderr.
pub fn stats_line(frames: u64, seconds: f64) -> String {
    format!(
        "barytrack-stats frames={frames} seconds={seconds:.3} frames_per_second={:.0} peak_memory_kib={}",
        frames as f64 / seconds.max(1e-9),
        peak_memory_kib().map(|k| k.to_string()).unwrap_or_else(|| "unknown".into())
    )
}

/// One method's measured figures.
#[derive(Debug, Clone)]
pub struct BenchRow {
    pub method: Method,
    pub frames: u64,
    pub seconds: f64,
    pub peak_memory_kib: String,
}

fn parse_stats(text: &str) -> Option<(u64, f64, String)> {
    let line = text
        .lines()
        .rev()
        .find(|l| l.starts_with("barytrack-stats"))?;
    let value = |key: &str| {
        line.split_whitespace()
            .find_map(|kv| kv.strip_prefix(&format!("{key}=")).map(str::to_string))
    };
    Some((
        value("frames")?.parse().ok()?,
        value("seconds")?.parse().ok()?,
        value("peak_memory_kib")?,
    ))
}

/// Simulates `frames` frames into `directory` (unless a run of that length is
/// already there), then times `locate` for each method with `executable`.
pub fn run_bench(
    executable: &Path,
    frames: u64,
    directory: &Path,
    methods: &[Method],
) -> Result<String> {
    let mut report = String::new();
    let stamp = directory.join("truth").join("simulation.toml");
    let wanted = SimulationConfig {
        frames,
        ..SimulationConfig::default()
    };
    let existing = std::fs::read_to_string(&stamp).ok();
    if existing.as_deref() != Some(wanted.to_toml().as_str()) {
        let start = Instant::now();
        let summary = write_simulated_run(&wanted, directory)?;
        report.push_str(&format!(
            "simulated {} frames ({} food rows, {} detections) in {:.1} s\n",
            summary.frames,
            summary.observations,
            summary.detections,
            start.elapsed().as_secs_f64()
        ));
    } else {
        report.push_str(&format!(
            "reusing the {frames}-frame run in {}\n",
            directory.display()
        ));
    }
    report.push_str(&format!(
        "{:<8}{:>10}{:>10}{:>14}{:>18}\n",
        "method", "frames", "seconds", "frames/s", "peak memory MiB"
    ));
    for &method in methods {
        let track: PathBuf = directory.join(format!("bench_track_{method}.csv"));
        let output = Command::new(executable)
            .arg("locate")
            .arg(directory)
            .args(["--method", method.name(), "--stats", "--out"])
            .arg(&track)
            .output()
            .map_err(|e| BarytrackError::io(executable, e))?;
        let stderr = String::from_utf8_lossy(&output.stderr);
        let stdout = String::from_utf8_lossy(&output.stdout);
        if !output.status.success() {
            return Err(BarytrackError::Runtime(format!(
                "locate --method {method} failed: {}",
                stderr.trim()
            )));
        }
        let (frames, seconds, memory) = parse_stats(&stdout).ok_or_else(|| {
            BarytrackError::Runtime(format!(
                "locate --method {method} printed no stats: {}",
                stdout.trim()
            ))
        })?;
        let mib = memory
            .parse::<f64>()
            .map(|k| format!("{:.1}", k / 1024.0))
            .unwrap_or(memory);
        report.push_str(&format!(
            "{:<8}{:>10}{:>10.2}{:>14.0}{:>18}\n",
            method.name(),
            frames,
            seconds,
            frames as f64 / seconds.max(1e-9),
            mib
        ));
        let _ = std::fs::remove_file(&track);
        let _ = std::fs::remove_file(crate::io::track::foods_path_for(&track));
    }
    Ok(report)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn stats_lines_round_trip() {
        let line = stats_line(1000, 0.5);
        let (frames, seconds, memory) = parse_stats(&format!("noise\n{line}\n")).unwrap();
        assert_eq!(frames, 1000);
        assert!((seconds - 0.5).abs() < 1e-9);
        assert!(memory == "unknown" || memory.parse::<u64>().unwrap() > 0);
        assert!(line.contains("frames_per_second=2000"));
    }
}
