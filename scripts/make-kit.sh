#!/usr/bin/env bash
# The portable kit: the globalcube command (and globalcube-bench, the studies), the library, the
# ParaView plugin and the Python package, with the shared libraries they load, in one compressed
# archive that runs from any folder on another x86-64 Linux with glibc (README "Portable archive").
#   bash scripts/make-kit.sh [--build DIR] [-o KIT.tar.xz] [--mesa-addon] [--fast]
#     --build DIR    the configured and built tree (default: build/)
#     -o FILE        the archive (default: BUILD/globalcube-kit.tar.xz)
#     --mesa-addon   also FILE's sibling globalcube-kit-mesa.tar.xz: Mesa's EGL vendor library and
#                    llvmpipe, unpacked over the kit where a machine has no OpenGL driver
#     --fast         xz -1 instead of xz -9: a larger archive in a fraction of the time (CI)
#
# What goes in (one folder, globalcube-kit/):
#   bin/        launchers (one script under four names) that set the library path and the EGL
#               vendor search, then run libexec/<name>
#   libexec/    globalcube, globalcube-bench, globalcube-egl-report (scripts/kit/egl-report.c)
#   lib/        the project's libraries and the ldd closure of every ELF file of the kit, less
#               glibc and any vendor's driver; with glvnd's loaders (libEGL, libOpenGL, libGL,
#               libGLX, libGLdispatch), which dispatch to the driver the machine has
#   lib/compat/ libstdc++ and libgcc_s, used only where the machine's are older or missing
#   lib/paraview-5.11/plugins/GlobalCubePlugin/, lib/python3.11/dist-packages/globalcube/
#   share/globalcube/compare-vti.py, gpu-check.sh, README.txt, KIT-INFO
# The add-on holds globalcube-kit/mesa/: libEGL_mesa.so.0, dri/swrast_dri.so (llvmpipe), the
# libraries only they need (libLLVM-15 and what it loads) and the glvnd vendor file
# egl_vendor.d/50_mesa.json. It is an archive of its own because with it the kit is over 60 MiB
# (libLLVM-15 and what it loads; sizes: docs/benchmarks.md).
# The kit may be at most 60 MiB; a larger one is an error (the script prints its size).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="$here/build"
output=""
with_mesa=0
compression=(xz -9 -T0)
limit_mib=60

die() { echo "make-kit: error: $*" >&2; exit 1; }

while (($#)); do
  case "$1" in
    --build) [ $# -ge 2 ] || die "--build needs a folder"; build="$2"; shift 2 ;;
    -o | --output) [ $# -ge 2 ] || die "$1 needs a file name"; output="$2"; shift 2 ;;
    --mesa-addon) with_mesa=1; shift ;;
    --fast) compression=(xz -1 -T0); shift ;;
    -h | --help) sed -n '2,/^set -euo/p' "${BASH_SOURCE[0]}" | sed '$d; s/^# \{0,1\}//'; exit 0 ;;
    *) die "unknown option '$1' (see --help)" ;;
  esac
done
build="$(cd "$build" 2>/dev/null && pwd)" || die "no build folder '$build' (run scripts/setup.sh)"
output="${output:-$build/globalcube-kit.tar.xz}"
case "$output" in /*) ;; *) output="$PWD/$output" ;; esac
case "$output" in *.tar.xz) ;; *) die "the archive's name must end in .tar.xz, not '$output'" ;; esac
addon="${output%.tar.xz}-mesa.tar.xz"
[ "$(uname -m)" = x86_64 ] || die "the kit is made for x86-64 Linux; this machine is $(uname -m)"
# The C compiler of the build (for the EGL report), else cc.
c_compiler="$(sed -n 's/^CMAKE_C_COMPILER:[A-Z]*=//p' "$build/CMakeCache.txt" 2>/dev/null || true)"
c_compiler="${c_compiler:-cc}"
for tool in cmake ldd readelf tar xz "$c_compiler"; do
  command -v "$tool" >/dev/null || die "'$tool' is not installed"
done
for program in globalcube globalcube-bench; do
  [ -x "$build/bin/$program" ] || die "$build/bin/$program is not built (run scripts/setup.sh)"
done
multiarch=/usr/lib/x86_64-linux-gnu

start=$(date +%s)
work="$(mktemp -d "${TMPDIR:-/tmp}/globalcube-kit.XXXXXX")"
trap 'rm -rf "$work"' EXIT
kit="$work/globalcube-kit"
mkdir -p "$kit"/{bin,libexec,lib/compat,share/globalcube}

# The installed tree (cmake --install copies what the build made, with the install RPATHs).
cmake --install "$build" --prefix "$work/install" >/dev/null ||
  die "cmake --install $build failed"
install="$work/install"
cp -a "$install/bin/globalcube" "$kit/libexec/"
cp -a "$build/bin/globalcube-bench" "$kit/libexec/" # a tool of the docs, built but not installed
cp -a "$install"/lib/libvtkGlobalCube*.so* "$kit/lib/"
[ -d "$install/lib/paraview-5.11" ] || die "the install has no ParaView plugin"
cp -a "$install/lib/paraview-5.11" "$kit/lib/"
python_dir="$(cd "$install/lib" && ls -d python3.* 2>/dev/null | head -n 1)"
[ -n "$python_dir" ] || die "the install has no Python package"
cp -a "$install/lib/$python_dir" "$kit/lib/"
"$c_compiler" -O2 -Wall -o "$kit/libexec/globalcube-egl-report" "$here/scripts/kit/egl-report.c" -lEGL ||
  die "cannot compile scripts/kit/egl-report.c (libegl-dev installed?)"
cp "$here/scripts/kit/compare-vti.py" "$kit/share/globalcube/"
cp "$here/scripts/gpu-check.sh" "$kit/gpu-check.sh"

# Left out of every closure: glibc (the machine's own C library must match its loader), and the
# vendors' drivers, which glvnd loads from the machine by its vendor files. The loaders of glvnd
# (libEGL.so.1, libOpenGL.so.0, libGL.so.1, libGLX.so.0, libGLdispatch.so.0) go in.
excluded() {
  case "$1" in
    ld-linux-x86-64.so.* | libc.so.* | libm.so.* | libmvec.so.* | libpthread.so.* | libdl.so.* | \
      librt.so.* | libresolv.so.* | libutil.so.* | libanl.so.* | libnsl.so.* | libBrokenLocale.so.* | \
      libthread_db.so.* | libc_malloc_debug.so.* | libnss_*.so.* | linux-vdso.so.*) return 0 ;;
    libEGL_nvidia.so.* | libGLX_nvidia.so.* | libGLESv*_nvidia.so.* | libnvidia-*.so.* | libcuda.so.* | \
      libEGL_mesa.so.* | libGLX_mesa.so.*) return 0 ;;
  esac
  return 1
}

# copy_closure DEST FILE...: copy into DEST every library the files load (ldd, resolved as on
# this machine with the kit's lib/ first) that neither lib/, lib/compat/ nor DEST holds yet.
copy_closure() {
  local dest="$1" file line name path
  shift
  for file in "$@"; do
    while IFS= read -r line; do
      case "$line" in
        *"=> not found"*) die "$(basename "$file") needs ${line%% =>*}, which is not on this machine" ;;
        *" => "/*) ;;
        *) continue ;;
      esac
      name="$(echo "$line" | awk '{print $1}')"
      path="$(echo "$line" | awk '{print $3}')"
      excluded "$name" && continue
      [ -e "$kit/lib/$name" ] || [ -e "$kit/lib/compat/$name" ] || [ -e "$dest/$name" ] && continue
      case "$name" in
        libstdc++.so.6) cp -L "$path" "$kit/lib/compat/$name"; cxx_runtime="$(readlink -f "$path")" ;;
        libstdc++.so.* | libgcc_s.so.*) cp -L "$path" "$kit/lib/compat/$name" ;;
        *) cp -L "$path" "$dest/$name" ;;
      esac
    done < <(LD_LIBRARY_PATH="$kit/lib${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}" ldd "$file")
  done
}

elf_files() {
  find "$@" -type f -print0 | while IFS= read -r -d '' file; do
    if [ "$(head -c 4 "$file" | od -An -tx1 | tr -d ' \n')" = 7f454c46 ]; then echo "$file"; fi
  done
}

cxx_runtime=""
mapfile -t own < <(elf_files "$kit/libexec" "$kit/lib")
copy_closure "$kit/lib" "${own[@]}"
for loader in libEGL.so.1 libOpenGL.so.0 libGLdispatch.so.0; do
  [ -e "$kit/lib/$loader" ] || die "the closure lacks glvnd's $loader (is libglvnd's libegl1 installed?)"
done
# The C++ runtime's version (its file name, libstdc++.so.6.0.N), which the launcher compares with
# the machine's.
[ -n "$cxx_runtime" ] || die "the closure has no libstdc++.so.6"
cxx_version="$(basename "$cxx_runtime")"
cxx_version="${cxx_version#libstdc++.so.}"
[[ "$cxx_version" =~ ^6\.0\.[0-9]+$ ]] || die "cannot tell libstdc++'s version from $cxx_runtime"

# The add-on: Mesa's EGL vendor library and llvmpipe, for a machine with no OpenGL driver for EGL.
if ((with_mesa)); then
  mesa_egl="$multiarch/libEGL_mesa.so.0"
  swrast="$multiarch/dri/swrast_dri.so"
  [ -e "$mesa_egl" ] || die "no $mesa_egl (install libegl-mesa0)"
  [ -e "$swrast" ] || die "no $swrast (install libgl1-mesa-dri)"
  mkdir -p "$kit/mesa/dri" "$kit/mesa/egl_vendor.d"
  cp -L "$mesa_egl" "$kit/mesa/libEGL_mesa.so.0"
  cp -L "$swrast" "$kit/mesa/dri/swrast_dri.so"
  # The same megadriver answers to kms_swrast, which Mesa tries first on a render node.
  ln -s swrast_dri.so "$kit/mesa/dri/kms_swrast_dri.so"
  copy_closure "$kit/mesa" "$kit/mesa/libEGL_mesa.so.0" "$kit/mesa/dri/swrast_dri.so"
  # A bare file name: glvnd dlopens it through the library path, where the launcher puts mesa/
  # exactly when this vendor file is in the search; the file needs no rewriting where the kit moves.
  cat >"$kit/mesa/egl_vendor.d/50_mesa.json" <<'JSON'
{
    "file_format_version" : "1.0.0",
    "ICD" : {
        "library_path" : "libEGL_mesa.so.0"
    }
}
JSON
  echo "Mesa $(dpkg-query -W -f='${Version}' libgl1-mesa-dri 2>/dev/null || echo unknown) (llvmpipe)" \
    >"$kit/mesa/MESA-INFO"
fi

# The newest glibc symbol version any file of the kit asks for: the machine needs at least that.
glibc_needed="$(find "$kit" -type f \( -name '*.so*' -o -path '*/libexec/*' \) -print0 |
  xargs -0 readelf -V 2>/dev/null | grep -o 'GLIBC_[0-9][0-9.]*' | sed 's/GLIBC_//' |
  sort -t. -k1,1n -k2,2n -k3,3n -u | tail -n 1)"
[ -n "$glibc_needed" ] || die "cannot read the glibc versions the kit needs (readelf -V)"

version="$(sed -n 's/^project(GlobalCube VERSION \([0-9.]*\).*/\1/p' "$here/CMakeLists.txt")"
commit="$(git -C "$here" describe --always --dirty 2>/dev/null || echo unknown)"
cat >"$kit/KIT-INFO" <<EOF
globalcube kit $version ($commit), made $(date -u +%Y-%m-%dT%H:%MZ) on $(. /etc/os-release && echo "$PRETTY_NAME")
glibc_needed=$glibc_needed
libstdcxx_version=$cxx_version
vtk=ParaView 5.11's VTK 9.2 ($(dpkg-query -W -f='${Version}' paraview 2>/dev/null || echo unknown))
python_package=$python_dir
EOF

# The launcher, under each program's name (it runs libexec/ the name of its own file).
write_launcher() {
  cat >"$kit/bin/$1" <<'LAUNCHER'
#!/usr/bin/env bash
# The kit's launcher: runs libexec/<the name of this file> with the kit's libraries first on the
# library path and an EGL vendor search that takes the machine's driver (GLOBALCUBE_KIT_MESA):
#   auto    (default) the machine's glvnd vendor files; the kit's Mesa (llvmpipe, the add-on
#           unpacked into mesa/) after them where none of them is Mesa's
#   kit     the kit's Mesa alone (llvmpipe; the machine's vendors are not searched)
#   system  the machine's vendor files alone
# The kit's mesa/ goes on the library path only where its vendor file is searched: the machine's
# own Mesa then loads the libraries it was built with.
# `globalcube bench STUDY ...` runs globalcube-bench STUDY ...; globalcube-kit-info prints the
# kit's description and the choices made here (`--env`: the variables set, NAME=value a line, for
# running libexec/ directly). GLOBALCUBE_KIT_VERBOSE=1 prints the choices to stderr.
set -euo pipefail
self="$(readlink -f "${BASH_SOURCE[0]}")"
kit="$(cd "$(dirname "$self")/.." && pwd)"
program="$(basename "$self")"
info() { sed -n "s/^$1=//p" "$kit/KIT-INFO"; }
die() { echo "$program: error: $*" >&2; exit 1; }

glibc="$(getconf GNU_LIBC_VERSION 2>/dev/null | awk '{print $2}' || true)"
needed="$(info glibc_needed)"
if [ -n "$glibc" ] && [ "$(printf '%s\n%s\n' "$needed" "$glibc" | sort -V | head -n 1)" != "$needed" ]; then
  die "the kit needs glibc $needed or newer; this machine has glibc $glibc"
fi

# The C++ runtime: the machine's where it is at least as new as the kit's, else the kit's.
system_cxx=""
for dir in /usr/lib/x86_64-linux-gnu /lib/x86_64-linux-gnu /usr/lib64 /lib64 /usr/lib /lib; do
  if [ -e "$dir/libstdc++.so.6" ]; then system_cxx="$(readlink -f "$dir/libstdc++.so.6")"; break; fi
done
system_cxx_version="${system_cxx##*/libstdc++.so.}"
library_path="$kit/lib"
cxx_choice="the machine's ($system_cxx)"
if [ -z "$system_cxx" ] || ! [[ "$system_cxx_version" =~ ^6\.0\.[0-9]+$ ]] ||
  [ "$(printf '%s\n%s\n' "$(info libstdcxx_version)" "$system_cxx_version" | sort -V | head -n 1)" != "$(info libstdcxx_version)" ]; then
  library_path="$kit/lib:$kit/lib/compat"
  cxx_choice="the kit's (libstdc++.so.$(info libstdcxx_version); the machine has ${system_cxx:-none})"
fi

# The EGL vendors: glvnd reads __EGL_VENDOR_LIBRARY_DIRS where it is set, else these two folders.
system_dirs="${__EGL_VENDOR_LIBRARY_DIRS:-/etc/glvnd/egl_vendor.d:/usr/share/glvnd/egl_vendor.d}"
system_vendors=""
system_mesa=0
IFS=: read -r -a dirs <<<"$system_dirs"
for dir in "${dirs[@]}"; do
  for file in "$dir"/*.json; do
    [ -e "$file" ] || continue
    system_vendors="$system_vendors $file"
    if grep -q 'EGL_mesa' "$file"; then system_mesa=1; fi
  done
done
mode="${GLOBALCUBE_KIT_MESA:-auto}"
use_kit_mesa=0
case "$mode" in
  auto)
    if [ -d "$kit/mesa" ] && [ "$system_mesa" = 0 ]; then
      use_kit_mesa=1
      export __EGL_VENDOR_LIBRARY_DIRS="$system_dirs:$kit/mesa/egl_vendor.d"
    fi ;;
  kit)
    [ -d "$kit/mesa" ] || die "GLOBALCUBE_KIT_MESA=kit, but the Mesa add-on is not unpacked into this kit"
    use_kit_mesa=1
    export __EGL_VENDOR_LIBRARY_DIRS="$kit/mesa/egl_vendor.d"
    unset __EGL_VENDOR_LIBRARY_FILENAMES ;;
  system) ;;
  *) die "GLOBALCUBE_KIT_MESA must be auto, kit or system, not '$mode'" ;;
esac
egl_choice="the machine's vendor files:${system_vendors:- none}; the kit's Mesa not searched"
if [ "$use_kit_mesa" = 1 ]; then
  library_path="$library_path:$kit/mesa"
  export LIBGL_DRIVERS_PATH="$kit/mesa/dri"
  egl_choice="the machine's vendor files:${system_vendors:- none}; then the kit's Mesa (llvmpipe)"
  if [ "$mode" = kit ]; then egl_choice="the kit's Mesa alone (GLOBALCUBE_KIT_MESA=kit)"; fi
fi
export LD_LIBRARY_PATH="$library_path${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}"

report() {
  echo "kit: $kit"
  sed -n 1p "$kit/KIT-INFO"
  echo "glibc: $glibc (the kit needs $needed)"
  echo "libstdc++: $cxx_choice"
  echo "EGL: $egl_choice"
}
if [ "$program" = globalcube-kit-info ] && [ "${1:-}" = --env ]; then
  for name in LD_LIBRARY_PATH __EGL_VENDOR_LIBRARY_DIRS LIBGL_DRIVERS_PATH; do
    if [ -n "${!name+set}" ]; then echo "$name=${!name}"; fi
  done
  exit 0
fi
if [ "$program" = globalcube-kit-info ]; then
  report
  sed -n '2,$p' "$kit/KIT-INFO"
  exit 0
fi
if [ "${GLOBALCUBE_KIT_VERBOSE:-0}" = 1 ]; then report >&2; fi
if [ "$program" = globalcube ] && [ "${1:-}" = bench ]; then
  program=globalcube-bench
  shift
fi
[ -x "$kit/libexec/$program" ] || die "the kit has no program $program"
exec "$kit/libexec/$program" "$@"
LAUNCHER
  chmod 755 "$kit/bin/$1"
}
for name in globalcube globalcube-bench globalcube-egl-report globalcube-kit-info; do
  write_launcher "$name"
done

cat >"$kit/README.txt" <<EOF
globalcube kit $version: the globalcube command with the libraries it loads, for x86-64 Linux
with glibc $glibc_needed or newer. Nothing to install: unpack it anywhere and run

  globalcube-kit/bin/globalcube --help
  globalcube-kit/bin/globalcube scene haze-block --size 32 -o scene.vti
  globalcube-kit/bin/globalcube solve scene.vti -o result.vti --backend opengl --device gpu
  globalcube-kit/bin/globalcube bench backends --device gpu     # = bin/globalcube-bench backends
  globalcube-kit/bin/globalcube-egl-report                      # the EGL devices and vendors
  globalcube-kit/bin/globalcube-kit-info                        # what the launcher chose
  bash globalcube-kit/gpu-check.sh OUT                          # the GPU check, CSV and log in OUT

The GPU is reached through the machine's own driver (glvnd's EGL vendor file, as NVIDIA's driver
installs it); the machine's Mesa, where it has one, gives llvmpipe. On a machine with neither,
unpack the add-on globalcube-kit-mesa.tar.xz (Mesa's EGL and llvmpipe) in the same folder as the
kit; GLOBALCUBE_KIT_MESA=auto|kit|system picks the EGL vendors (bin/globalcube's comment says how).
LP_NUM_THREADS=0 is advised for the OpenGL backend on llvmpipe (README of the project).
The ParaView plugin (lib/paraview-5.11/plugins/GlobalCubePlugin) is for Debian 12's ParaView 5.11;
the Python package (lib/$python_dir/dist-packages/globalcube) is built for CPython 3.11 and needs
the VTK Python modules (vtkmodules) of Debian 12's python3-paraview, which are not in the kit.
EOF

# The archives: the kit (globalcube-kit/ without mesa/) and the add-on (globalcube-kit/mesa/).
mib() { awk -v b="$1" 'BEGIN { printf "%.1f MiB", b / 1048576 }'; }
# pack FILE TAR-ARGUMENTS...: FILE, written under a temporary name first.
pack() {
  local file="$1"
  shift
  rm -f "$file.partial"
  tar -C "$work" --owner=0 --group=0 --numeric-owner --sort=name -cf - "$@" |
    "${compression[@]}" >"$file.partial"
  mv "$file.partial" "$file"
}
mkdir -p "$(dirname "$output")"
pack "$output" --exclude=globalcube-kit/mesa globalcube-kit
bytes=$(stat -c %s "$output")
unpacked=$(du -sb --exclude=mesa "$kit" | awk '{print $1}')
echo "make-kit: $output: $(mib "$bytes") ($bytes bytes; $(mib "$unpacked") unpacked," \
  "$(find "$kit" -path "$kit/mesa" -prune -o -type f -print | wc -l) files; glibc >= $glibc_needed)"
if ((with_mesa)); then
  pack "$addon" globalcube-kit/mesa
  addon_bytes=$(stat -c %s "$addon")
  echo "make-kit: $addon: $(mib "$addon_bytes") ($addon_bytes bytes;" \
    "$(mib "$(du -sb "$kit/mesa" | awk '{print $1}')") unpacked; the kit with it: $(mib $((bytes + addon_bytes))))"
elif [ -e "$addon" ]; then
  rm -f "$addon"
  echo "make-kit: removed $addon, an add-on of an earlier kit"
fi
echo "make-kit: $(( $(date +%s) - start )) s (${compression[*]})"
if ((bytes > limit_mib * 1048576)); then
  die "the kit is $(mib "$bytes"), over the limit of $limit_mib MiB"
fi
