#!/usr/bin/env bash
# Fit a lens library as a Slurm job array: each array task is one shard of
# `flarefit batch`, and every shard writes into the same output directory (a file system
# all nodes see: NFS, Lustre, CephFS, GPFS). Submit from the folder that should hold the
# tables (or set OUT_DIR):
#
#   sbatch datasets/cluster/slurm-array.sh
#
# flarefit reads the shard from SLURM_ARRAY_TASK_ID, SLURM_ARRAY_TASK_MIN and
# SLURM_ARRAY_TASK_COUNT, so --array may be 0-7 or 1-8. The items (each zoom position of
# each lens, big lenses cut into ghost ranges by --ghost-chunk) are split between the
# shards by estimated cost (ghosts × zones), the same way in every task. The last shard to
# finish a lens's ghost ranges merges them into its table.
#
# Afterwards (or while it runs):
#   flarefit batch status "$OUT_DIR" --shards 8     # done / missing / failed, per shard
# Rerun only some shards (same arguments; the task id is then the shard index):
#   sbatch --array=3,5 --export=ALL,SHARDS=8 datasets/cluster/slurm-array.sh
# A rerun skips every finished table and part, so resubmitting the whole array is safe too.
#
#SBATCH --job-name=flarefit-library
#SBATCH --array=0-7
#SBATCH --cpus-per-task=16
#SBATCH --mem=8G
#SBATCH --time=24:00:00
#SBATCH --output=flarefit-%A_%a.out

set -euo pipefail

FLAREFIT="${FLAREFIT:-flarefit}"
OUT_DIR="${OUT_DIR:-$PWD/library-tables}"
PRESET="${PRESET:-reference}"
GHOST_CHUNK="${GHOST_CHUNK:-40}"
# Every library lens; zooms without @position mean every position.
LENSES="${LENSES:-heliar-tronnier double-gauss-angenieux itoh-zoom nikon-zoom canon-zoom brendel-tessar kreitzer-tele wideangle-usp4310222 fisheye-nikon10-5 nikon-28-75 pbrt-dgauss50 pbrt-wide22 pbrt-fisheye10 pbrt-tele250}"

shards=()
if [ -n "${SHARDS:-}" ]; then
  shards=(--shards "$SHARDS")
fi

# shellcheck disable=SC2086 # LENSES is a list of words
srun "$FLAREFIT" batch $LENSES \
  --out-dir "$OUT_DIR" \
  --preset "$PRESET" \
  --ghost-chunk "$GHOST_CHUNK" \
  ${shards[@]+"${shards[@]}"}
