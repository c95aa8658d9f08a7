#!/usr/bin/env bash
# README command (1): set up, build, and run the main job -- the paper's lounge scene (64^3, RGB)
# solved by the hierarchical global cube, written to an output folder with its pictures (the
# radiosity volume-rendered, a slice with the hierarchy over it), the run summary, the Table-1
# convergence table and its plot. On the headless software renderer by default; --gpu runs the
# OpenGL backend on the GPU (EGL device platform).
#   bash scripts/main-job.sh [--gpu] [OUTPUT_DIR] [extra solve options...]
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
# On the CPU the multi-level gather takes this 64^3 scene's hierarchical solve in less time
# (docs/accuracy.md, "The multi-level gather"); on the OpenGL backend its walk is slower per step.
device=(--backend auto --gather-levels 6)
picture_device=(--device software)
if [ "${1:-}" = "--gpu" ]; then
  device=(--backend opengl --device gpu)
  picture_device=(--device gpu)
  shift
fi
out="${1:-$here/output}"
shift || true
bash "$here/scripts/setup.sh"
globalcube="$here/build/bin/globalcube"
mkdir -p "$out"
start=$(date +%s)
"$globalcube" scene lounge -o "$out/lounge.vti"
"$globalcube" solve "$out/lounge.vti" -o "$out/lounge-radiosity.vti" "${device[@]}" \
  --levels 2 --framebuffer 8 --radiosity-threshold 0.1 \
  --hierarchy "$out/lounge-hierarchy.vtm" --table "$out/lounge-table1.csv" \
  --table-plot "$out/lounge-table1.png" --json "$out/lounge-summary.json" "$@"
# The pictures are rendered on the headless EGL window (no X server).
"$globalcube" picture "$out/lounge-radiosity.vti" Radiosity --view volume "${picture_device[@]}" \
  -o "$out/lounge-radiosity-volume.png"
"$globalcube" picture "$out/lounge-radiosity.vti" Radiosity --slice 24 "${picture_device[@]}" \
  --hierarchy "$out/lounge-hierarchy.vtm" -o "$out/lounge-hierarchy-slice.png"
echo "main job: the lounge in $(( $(date +%s) - start )) s; results in $out"
ls -l "$out"
