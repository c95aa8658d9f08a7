#!/usr/bin/env bash
# README command (2): set up, build, and run the test suite (all but the studies labelled
# "long"; `ctest -L long` in build/ runs those), then the portable kit's check.
#   bash scripts/test.sh [--no-kit] [ctest options...]
# The kit's check (about a minute and a half here): scripts/make-kit.sh --fast builds the kit, which
# is unpacked into an empty folder and run from there with a clean environment
# (env -i PATH=/usr/bin:/bin HOME=...) on llvmpipe: the launcher, then the kit's own gpu-check.sh
# --quick (the kit's closure, EGL, bench backends, the lounge main job and the agreement of the
# OpenGL and the CPU backend, at tiny sizes). --no-kit leaves it out.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
kit_check=1
if [ "${1:-}" = --no-kit ]; then
  kit_check=0
  shift
fi
bash "$here/scripts/setup.sh"
cd "$here/build"
ctest --output-on-failure --timeout 1200 --label-exclude long "$@"

if ((kit_check)); then
  kit_tmp="$(mktemp -d "${TMPDIR:-/tmp}/globalcube-kit-test.XXXXXX")"
  trap 'rm -rf "$kit_tmp"' EXIT
  echo "kit: making it (xz -1; scripts/make-kit.sh without --fast makes the published, smaller one)"
  bash "$here/scripts/make-kit.sh" --fast --build "$here/build" -o "$kit_tmp/globalcube-kit.tar.xz"
  mkdir "$kit_tmp/run" "$kit_tmp/home"
  cd "$kit_tmp/run"
  tar -xf "$kit_tmp/globalcube-kit.tar.xz"
  clean_env=(env -i PATH=/usr/bin:/bin HOME="$kit_tmp/home")
  "${clean_env[@]}" ./globalcube-kit/bin/globalcube --help >/dev/null ||
    { echo "kit: FAIL: globalcube --help from the unpacked kit"; exit 1; }
  "${clean_env[@]}" ./globalcube-kit/bin/globalcube-kit-info
  "${clean_env[@]}" bash ./globalcube-kit/gpu-check.sh --quick --budget 300 "$kit_tmp/run/check" >/dev/null ||
    { sed -n '/^== gpu-check/,$p' "$kit_tmp/run/check/gpu-check.log"; echo "kit: FAIL: gpu-check.sh --quick"
      echo "kit: the log: $kit_tmp/run/check/gpu-check.log (kept)"; trap - EXIT; exit 1; }
  sed -n '/^== gpu-check/,$p' "$kit_tmp/run/check/gpu-check.log"
  echo "kit: passed"
fi
