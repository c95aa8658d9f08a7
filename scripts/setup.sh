#!/usr/bin/env bash
# Set up a bare Debian 12 machine for globalcube and build it (idempotent).
#   bash scripts/setup.sh [BUILD_DIR]
# Installs exactly the Debian packages the build and the tests need (as root, or through sudo),
# then configures and builds in BUILD_DIR (default: build/).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${1:-$here/build}"

packages=(
  cmake ninja-build g++ ccache            # toolchain (ccache only speeds up rebuilds)
  paraview-dev python3-paraview           # ParaView 5.11 SDK with its VTK 9.2 and Python modules
  qtbase5-dev libopenmpi-dev              # asked for by ParaView's CMake package (Qt5, VTK::mpi)
  libdouble-conversion-dev liblz4-dev     # asked for by ParaView's CMake package (the plugin)
  python3-numpy python3-mpi4py            # the Python examples (mpi4py: the distributed one)
  libegl-dev libgl1-mesa-dri libglew-dev  # headless OpenGL (EGL + llvmpipe) for the rendering path
  libgtest-dev                            # GoogleTest
  xvfb xauth                              # an X server for the ParaView render-view test only
  clang-14 libclang-rt-14-dev             # clang and libFuzzer for Fuzz.ImageInput (Testing/Fuzz)
)
missing=()
for package in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed" ||
    missing+=("$package")
done
if ((${#missing[@]})); then
  sudo_cmd=()
  if [ "$(id -u)" -ne 0 ]; then sudo_cmd=(sudo); fi
  echo "setup: installing ${missing[*]}"
  "${sudo_cmd[@]}" apt-get update -q
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}"
fi

cmake -S "$here" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DVTK_DIR=/usr/lib/x86_64-linux-gnu/cmake/paraview-5.11/vtk >/dev/null
cmake --build "$build" -j "$(nproc)"
