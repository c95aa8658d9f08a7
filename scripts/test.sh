#!/usr/bin/env bash
# README command (2): set up, build, and run the test suite (all but the studies labelled
# "long"; `ctest -L long` in build/ runs those).
#   bash scripts/test.sh [ctest options...]
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bash "$here/scripts/setup.sh"
cd "$here/build"
ctest --output-on-failure --timeout 1200 --label-exclude long "$@"
