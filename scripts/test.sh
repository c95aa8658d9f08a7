#!/usr/bin/env bash
# README command (2): set up, build, and run the whole test suite.
#   bash scripts/test.sh [ctest options...]
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bash "$here/scripts/setup.sh"
cd "$here/build"
ctest --output-on-failure --timeout 1200 "$@"
