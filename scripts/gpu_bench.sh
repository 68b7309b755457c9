#!/bin/sh
# Builds flarefit and prints ms per frame of the per-ghost and the GPU-resident tiled frame
# for canon-zoom@long at 1920x1080 with 64² and 128² grids, on the adapter wgpu finds: GPU
# timestamps where the adapter has them, else wall time over the frames after warm-up.
# On a software adapter the figures are labelled software rendering (ratios only).
# Usage: scripts/gpu_bench.sh [TABLE.fft] [--frames N]   (a missing table is fitted with
# the small timing config first, about a minute on 16 cores).
set -eu
cd "$(dirname "$0")/.."
cargo build --release -p flarefit
exec target/release/flarefit bench gpu-frame --lens canon-zoom@long --grids 64,128 "$@"
