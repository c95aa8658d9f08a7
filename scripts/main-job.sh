#!/usr/bin/env bash
# README command (1): set up, build, and run the main job -- generate the haze-block scene, solve it
# with the global cube, and write the result, its run summary, its convergence log and a picture.
#   bash scripts/main-job.sh [OUTPUT_DIR] [extra solve options...]
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
out="${1:-$here/output}"
shift || true
bash "$here/scripts/setup.sh"
globalcube="$here/build/bin/globalcube"
mkdir -p "$out"
"$globalcube" scene haze-block --size 32 -o "$out/haze-block.vti"
"$globalcube" solve "$out/haze-block.vti" -o "$out/haze-block-radiosity.vti" --framebuffer 16 \
  --json "$out/haze-block-summary.json" "$@"
# The picture is rendered on the headless EGL window (no X server).
"$globalcube" picture "$out/haze-block-radiosity.vti" IncidentRadiation \
  -o "$out/haze-block-incident-radiation.png"
echo "main job: results in $out"
ls -l "$out"
