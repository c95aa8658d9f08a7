#!/usr/bin/env bash
# The GPU check of the portable kit (scripts/make-kit.sh), in under 8 minutes: unpack the kit,
# report the machine, its EGL devices and vendors, then with the kit's globalcube
#   1. bench backends: one sweep of haze-block on the OpenGL backend on the EGL device and on the
#      CPU backend on all the machine's cores, against the raw ray-march limit of the same context
#   2. the lounge main job (scripts/main-job.sh --gpu: two hierarchy levels, R = 8, the Table-1
#      table and both pictures) on the OpenGL backend, and the same solve on the CPU backend
#   3. the agreement of the OpenGL and the CPU backend: the same 12 Jacobi sweeps of four scenes
#      on each, G and the radiosity compared voxel by voxel (scripts/kit/compare-vti.py: the largest
#      relative difference over the voxels above 1e-3 of the brightest within 1e-4)
# and write CSV tables and the log to OUT. Where EGL has no GPU device the check says so and runs
# the OpenGL parts on llvmpipe (the machine's Mesa, or the kit's Mesa add-on), at smaller sizes.
#   bash scripts/gpu-check.sh [--kit KIT] [--device gpu|software] [--quick] [--budget S] OUT
#     --kit KIT      the kit: an archive (globalcube-kit.tar.xz, with globalcube-kit-mesa.tar.xz
#                    beside it unpacked too where it is there) or an unpacked globalcube-kit/
#                    folder; default: the kit this script is in, else build/globalcube-kit.tar.xz
#     --device D     the OpenGL device (default: gpu where EGL lists one, else software)
#     --quick        tiny sizes (the CI's run of the kit: a minute on llvmpipe)
#     --budget S     seconds for the whole check (default 470); a step still running at the end
#                    is stopped and fails, the steps after it are skipped and fail
# Exit status 0 when every step passed. OUT gets gpu-check.log, steps.csv (step, seconds, status,
# detail), bench-backends.csv/.png, main-job.csv, agreement.csv, egl-report.txt, the results of
# each part (main-job/, agreement/) and each step's stderr (logs/).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
die() { echo "gpu-check: error: $*" >&2; exit 1; }

kit_source=""
device=""
quick=0
budget=470
out=""
while (($#)); do
  case "$1" in
    --kit) [ $# -ge 2 ] || die "--kit needs a file or folder"; kit_source="$2"; shift 2 ;;
    --device)
      [ $# -ge 2 ] || die "--device needs gpu or software"
      case "$2" in gpu | software) device="$2" ;; *) die "--device must be gpu or software, not '$2'" ;; esac
      shift 2 ;;
    --quick) quick=1; shift ;;
    --budget)
      [[ "${2:-}" =~ ^[0-9]+$ ]] || die "--budget needs a number of seconds"
      budget="$2"; shift 2 ;;
    -h | --help) sed -n '2,/^set -euo/p' "${BASH_SOURCE[0]}" | sed '$d; s/^# \{0,1\}//'; exit 0 ;;
    -*) die "unknown option '$1' (see --help)" ;;
    *) [ -z "$out" ] || die "one output folder, not '$out' and '$1'"; out="$1"; shift ;;
  esac
done
[ -n "$out" ] || die "no output folder (usage: gpu-check.sh [--kit KIT] [--device D] [--quick] OUT)"
command -v python3 >/dev/null ||
  die "python3 is needed (the run summaries and the comparison, share/globalcube/compare-vti.py)"
if [ -z "$kit_source" ]; then
  if [ -x "$here/bin/globalcube" ] && [ -e "$here/KIT-INFO" ]; then
    kit_source="$here"
  else
    kit_source="$here/../build/globalcube-kit.tar.xz"
  fi
fi
[ -e "$kit_source" ] || die "no kit at '$kit_source' (make it with: bash scripts/make-kit.sh)"
kit_source="$(readlink -f "$kit_source")"
mkdir -p "$out"
out="$(cd "$out" && pwd)"
rm -rf "$out/kit" "$out/main-job" "$out/agreement" "$out/logs"
rm -f "$out"/{gpu-check.log,steps.csv,bench-backends.csv,bench-backends.png,main-job.csv,agreement.csv,egl-report.txt}
mkdir -p "$out/logs"
log="$out/gpu-check.log"
exec > >(tee -a "$log") 2>&1
start=$(date +%s.%N)
deadline=$(awk -v s="$start" -v b="$budget" 'BEGIN { printf "%d", s + b }')
echo "step,seconds,status,detail" >"$out/steps.csv"
failures=0

now() { date +%s.%N; }
elapsed() { awk -v a="$1" -v b="$(now)" 'BEGIN { printf "%.1f", b - a }'; }
# record STEP SECONDS STATUS DETAIL: a row of steps.csv and a line of the log.
record() {
  local detail="${4//,/;}"
  echo "$1,$2,$3,$detail" >>"$out/steps.csv"
  printf '== %-28s %7s s  %-6s %s\n' "$1" "$2" "$3" "$4"
  if [ "$3" != pass ]; then failures=$((failures + 1)); fi
}
# step NAME DETAIL COMMAND...: run COMMAND within what is left of the budget, its stdout to the
# log and its stderr (progress bars) to logs/NAME.stderr, and record it.
step() {
  local name="$1" detail="$2" begin left status
  shift 2
  left=$((deadline - $(date +%s)))
  if ((left <= 0)); then
    record "$name" 0 skipped "the budget of $budget s is spent"
    return 1
  fi
  echo "-- $name: $*"
  begin=$(now)
  status=0
  timeout --kill-after=5 "$left" "$@" 2>"$out/logs/$name.stderr" || status=$?
  if ((status == 0)); then
    record "$name" "$(elapsed "$begin")" pass "$detail"
    return 0
  fi
  tr '\r' '\n' <"$out/logs/$name.stderr" | grep -v '^\s*$' | tail -n 5 | sed 's/^/   | /'
  if ((status == 124 || status == 137)); then
    record "$name" "$(elapsed "$begin")" fail "stopped at the end of the budget of $budget s"
  else
    record "$name" "$(elapsed "$begin")" fail "exit status $status; logs/$name.stderr"
  fi
  return 1
}
# json FILE KEY: one value of a run summary.
json() { python3 -c 'import json, sys; print(json.load(open(sys.argv[1]))[sys.argv[2]])' "$1" "$2"; }
# table CSV: the file in aligned columns, for the log.
table() {
  awk -F, '{ for (i = 1; i <= NF; ++i) { cell[NR, i] = $i; if (length($i) > width[i]) width[i] = length($i) }
             if (NF > columns) columns = NF; rows = NR }
           END { for (r = 1; r <= rows; ++r) { line = ""
                   for (i = 1; i <= columns; ++i) line = line sprintf("%-" width[i] + 2 "s", cell[r, i])
                   sub(/ +$/, "", line); print "   " line } }' "$1"
}

# The kit.
begin=$(now)
if [ -d "$kit_source" ]; then
  kit="$kit_source"
  record unpack 0 pass "the unpacked kit $kit"
else
  mkdir -p "$out/kit"
  tar -xf "$kit_source" -C "$out/kit" || die "cannot unpack $kit_source"
  addon="${kit_source%.tar.xz}-mesa.tar.xz"
  detail="$kit_source ($(du -h "$kit_source" | cut -f1))"
  if [ -e "$addon" ]; then
    tar -xf "$addon" -C "$out/kit" || die "cannot unpack $addon"
    detail="$detail with the Mesa add-on $addon"
  fi
  kit="$out/kit/globalcube-kit"
  record unpack "$(elapsed "$begin")" pass "$detail into $out/kit"
fi
[ -x "$kit/bin/globalcube" ] || die "$kit is not a globalcube kit (no bin/globalcube)"
globalcube="$kit/bin/globalcube"

echo "== the machine"
echo "host: $(uname -srm); $(. /etc/os-release 2>/dev/null && echo "${PRETTY_NAME:-unknown}")"
echo "cores: $(nproc); memory: $(awk '/MemTotal/ {printf "%.1f GiB", $2 / 1048576}' /proc/meminfo)"
if command -v nvidia-smi >/dev/null; then
  nvidia-smi --query-gpu=name,driver_version,memory.total --format=csv,noheader 2>&1 | sed 's/^/gpu: /' || true
elif [ -e /proc/driver/nvidia/version ]; then
  sed -n 1p /proc/driver/nvidia/version | sed 's/^/nvidia driver: /'
else
  echo "gpu: no NVIDIA driver (no nvidia-smi, no /proc/driver/nvidia)"
fi
for dir in /etc/glvnd/egl_vendor.d /usr/share/glvnd/egl_vendor.d; do
  for file in "$dir"/*.json; do
    [ -e "$file" ] || continue
    echo "glvnd EGL vendor file: $file -> $(grep -o '"library_path"[^,}]*' "$file" | sed 's/.*: *//')"
  done
done
echo "python3: $(python3 --version 2>&1)"
"$kit/bin/globalcube-kit-info" | sed 's/^/kit: /'

# EGL: the devices and vendors, and the device the OpenGL parts run on.
begin=$(now)
egl_status=0
"$kit/bin/globalcube-egl-report" >"$out/egl-report.txt" 2>&1 || egl_status=$?
grep -v 'extensions:' "$out/egl-report.txt" | sed 's/^/egl: /' || true
chosen="$(sed -n 's/^chosen: //p' "$out/egl-report.txt")"
if [ -z "$device" ]; then
  case "$chosen" in gpu*) device=gpu ;; *) device=software ;; esac
fi
case "$chosen" in
  gpu*) egl_detail="EGL device ${chosen#gpu }: $(sed -n "s/^device ${chosen#gpu } gl renderer: //p" "$out/egl-report.txt") ($(sed -n "s/^device ${chosen#gpu } egl vendor: //p" "$out/egl-report.txt"))" ;;
  software) egl_detail="no GPU device: only Mesa's software renderer ($(sed -n 's/^surfaceless gl renderer: //p' "$out/egl-report.txt"))" ;;
  *) egl_detail="no EGL display could be initialised (no driver's vendor file, and no Mesa)" ;;
esac
if ((egl_status == 0)); then
  record egl "$(elapsed "$begin")" pass "$egl_detail"
else
  record egl "$(elapsed "$begin")" fail "$egl_detail"
fi
if [ "$chosen" = none ] || [ -z "$chosen" ]; then
  echo "== EGL has no usable display: the OpenGL parts fail below, the CPU parts run (sized for llvmpipe)"
fi
if [ "$device" = software ]; then
  if [ "$chosen" = software ]; then
    echo "== running on llvmpipe (Mesa's software renderer): no GPU device; the OpenGL parts are sized for it"
  fi
  # The OpenGL backend on llvmpipe runs on the calling thread (README: Mesa 22.3's rasterizer
  # threads corrupt its heap about once in 8000 solves).
  export LP_NUM_THREADS=0
  gl_run="llvmpipe"
else
  gl_run="GPU"
fi
if [ "$chosen" = none ] || [ -z "$chosen" ]; then gl_run="software device, which EGL lacks"; fi

# The libraries the kit's programs load (LD_DEBUG=libs, every object's initialiser): a CPU solve
# takes nothing from the machine but glibc (and the C++ runtime where the launcher chose the
# machine's, newer one); an OpenGL solve adds the EGL vendor library and what it loads.
closure="$out/closure"
mkdir -p "$closure"
mapfile -t kit_env < <("$kit/bin/globalcube-kit-info" --env)
glibc_names='^(ld-linux-x86-64\.so\.2|libc\.so\.6|libm\.so\.6|libmvec\.so\.1|libpthread\.so\.0|libdl\.so\.2|librt\.so\.1|libresolv\.so\.2|libutil\.so\.1|libanl\.so\.1|libnsl\.so\.1|libnss_[a-z]*\.so\.2)$'
# machine_libraries NAME SOLVE-OPTIONS...: the machine's libraries a small solve loaded, a line each.
machine_libraries() {
  local name="$1"
  shift
  env "${kit_env[@]}" LD_DEBUG=libs "$kit/libexec/globalcube" solve "$closure/scene.vti" \
    -o "$closure/$name.vti" --framebuffer 4 "$@" >/dev/null 2>"$closure/$name.ld-debug" || return 1
  sed -n 's/.*calling init: //p' "$closure/$name.ld-debug" | grep -vF "$kit/" | sort -u || true
}
begin=$(now)
if "$globalcube" scene haze-block --size 6 -o "$closure/scene.vti" 2>"$out/logs/closure.stderr" &&
  cpu_outside="$(machine_libraries cpu --backend cpu)"; then
  foreign="$(printf '%s\n' "$cpu_outside" | awk -F/ 'NF { print $NF }' | grep -Ev "$glibc_names" |
    grep -Ev '^(libstdc\+\+\.so\.6|libgcc_s\.so\.1)$' || true)"
  cxx="$(printf '%s\n' "$cpu_outside" | grep -E '/(libstdc\+\+\.so\.6|libgcc_s\.so\.1)$' | paste -sd' ' || true)"
  if [ -z "$foreign" ]; then
    cxx_note=""
    if [ -n "$cxx" ]; then cxx_note=" and the C++ runtime, at least as new as the kit's ($cxx)"; fi
    record closure-cpu "$(elapsed "$begin")" pass "a CPU solve loads from the machine only glibc$cxx_note"
  else
    record closure-cpu "$(elapsed "$begin")" fail "a CPU solve loads from the machine: $(echo "$foreign" | paste -sd' ')"
  fi
else
  record closure-cpu "$(elapsed "$begin")" fail "the small CPU solve failed; logs/closure.stderr, closure/cpu.ld-debug"
fi
begin=$(now)
if gl_outside="$(machine_libraries opengl --backend opengl --device "$device")"; then
  drivers="$(printf '%s\n' "$gl_outside" | awk -F/ 'NF { print $NF }' | grep -Ev "$glibc_names" |
    grep -Ev '^(libstdc\+\+\.so\.6|libgcc_s\.so\.1)$' | paste -sd' ' || true)"
  record closure-opengl "$(elapsed "$begin")" pass "an OpenGL solve on the $device device loads from the machine: ${drivers:-nothing but glibc}"
else
  record closure-opengl "$(elapsed "$begin")" fail "the small OpenGL solve failed on the $device device; closure/opengl.ld-debug"
fi

# The sizes: the documented ones on a GPU (docs/benchmarks.md, the main job); on llvmpipe what
# finishes within the budget on two cores; --quick: a smoke test of every part.
if ((quick)); then
  bench_sizes=8 bench_r=4 lounge=16 lounge_r=4 agree_size=10 agree_small=6 picture=128
elif [ "$device" = gpu ]; then
  bench_sizes=32,64 bench_r=16 lounge=64 lounge_r=8 agree_size=24 agree_small=16 picture=512
else
  bench_sizes=16,24 bench_r=16 lounge=24 lounge_r=8 agree_size=12 agree_small=8 picture=256
fi

# 1. bench backends.
if step bench-backends "haze-block at $bench_sizes, R = $bench_r, one sweep per backend, OpenGL on the $gl_run" \
  "$globalcube" bench backends --device "$device" --sizes "$bench_sizes" --framebuffer "$bench_r" \
  --steps 1 --csv "$out/bench-backends.csv" --plot "$out/bench-backends.png"; then
  table "$out/bench-backends.csv"
fi

# 2. The lounge main job on the OpenGL backend (scripts/main-job.sh --gpu), and on the CPU.
job="$out/main-job"
mkdir -p "$job"
echo "backend,device,size,seconds,iterations,energy_balance_error,detail" >"$out/main-job.csv"
main_job_row() {
  echo "$1,$(json "$2" Device | tr ',' ';'),$lounge,$(json "$2" Seconds),$(json "$2" Iterations),$(json "$2" EnergyBalanceError),$3" >>"$out/main-job.csv"
}
if step lounge-scene "the lounge at $lounge^3 (RGB)" "$globalcube" scene lounge --size "$lounge" -o "$job/lounge.vti"; then
  if step main-job-opengl "OpenGL backend on the $gl_run: --levels 2 --framebuffer $lounge_r --radiosity-threshold 0.1" \
    "$globalcube" solve "$job/lounge.vti" -o "$job/lounge-radiosity.vti" --backend opengl --device "$device" \
    --levels 2 --framebuffer "$lounge_r" --radiosity-threshold 0.1 \
    --hierarchy "$job/lounge-hierarchy.vtm" --table "$job/lounge-table1.csv" \
    --table-plot "$job/lounge-table1.png" --json "$job/lounge-summary.json"; then
    main_job_row opengl "$job/lounge-summary.json" "the main job"
    echo "   device: $(json "$job/lounge-summary.json" Device); $(json "$job/lounge-summary.json" Seconds) s"
    if [ "$device" = gpu ] && json "$job/lounge-summary.json" Device | grep -q llvmpipe; then
      record main-job-device 0 fail "the OpenGL backend ran on llvmpipe, not on the GPU"
    fi
    step main-job-volume "the radiosity volume-rendered, $picture px, on the $gl_run" \
      "$globalcube" picture "$job/lounge-radiosity.vti" Radiosity --view volume --device "$device" \
      --size "$picture" -o "$job/lounge-radiosity-volume.png" || true
    step main-job-slice "the slice z = $((lounge * 24 / 64)) with the hierarchy, $picture px, on the $gl_run" \
      "$globalcube" picture "$job/lounge-radiosity.vti" Radiosity --slice "$((lounge * 24 / 64))" \
      --hierarchy "$job/lounge-hierarchy.vtm" --device "$device" --size "$picture" \
      -o "$job/lounge-hierarchy-slice.png" || true
  fi
  if step main-job-cpu "the same solve on the CPU backend, $(nproc) cores" \
    "$globalcube" solve "$job/lounge.vti" -o "$job/lounge-radiosity-cpu.vti" --backend cpu \
    --levels 2 --framebuffer "$lounge_r" --radiosity-threshold 0.1 --json "$job/lounge-summary-cpu.json"; then
    if [ -e "$job/lounge-summary.json" ]; then
      # The hierarchy's refinement follows thresholds, which round-off can tip: informative only.
      difference="$(python3 "$kit/share/globalcube/compare-vti.py" "$job/lounge-radiosity-cpu.vti" \
        "$job/lounge-radiosity.vti" --arrays IncidentRadiation --tolerance 1 2>&1 |
        sed -n 's/.*max relative difference \([^ ]*\).*/\1/p')" || true
      main_job_row cpu "$job/lounge-summary-cpu.json" "max relative difference of G from the OpenGL run ${difference:-unknown}"
      echo "   CPU $(json "$job/lounge-summary-cpu.json" Seconds) s, OpenGL $(json "$job/lounge-summary.json" Seconds) s;" \
        "max relative difference of G ${difference:-unknown} (the hierarchy: informative, not a criterion)"
    else
      main_job_row cpu "$job/lounge-summary-cpu.json" ""
    fi
  fi
fi

# 3. The agreement of the two backends: a fixed number of Jacobi sweeps (where a tolerance
# decides, round-off can stop one backend a sweep before the other).
agree="$out/agreement"
mkdir -p "$agree"
echo "case,array,values,compared,max_relative_difference,tolerance,agree" >"$out/agreement.csv"
# name|scene|size|R|scene options
cases=(
  "haze-block|haze-block|$agree_size|8|"
  "wall|wall|$agree_size|8|"
  "lounge-rgb|lounge|$agree_size|8|"
  "haze-block-g0.6|haze-block|$agree_small|16|--g 0.6"
)
for entry in "${cases[@]}"; do
  IFS='|' read -r name scene size r options <<<"$entry"
  label="$name $size^3 R=$r"
  base="$agree/$name-$size-r$r"
  # shellcheck disable=SC2086 # the scene's options are words
  step "agree-$name-scene" "$label: the scene" "$globalcube" scene "$scene" --size "$size" $options -o "$base.vti" || continue
  sweeps=(--framebuffer "$r" --acceleration jacobi --max-iterations 12 --tolerance 1e-12)
  step "agree-$name-cpu" "$label: CPU backend" \
    "$globalcube" solve "$base.vti" -o "$base-cpu.vti" --backend cpu "${sweeps[@]}" --json "$base-cpu.json" || continue
  step "agree-$name-opengl" "$label: OpenGL backend on the $gl_run" \
    "$globalcube" solve "$base.vti" -o "$base-opengl.vti" --backend opengl --device "$device" "${sweeps[@]}" \
    --json "$base-opengl.json" || continue
  begin=$(now)
  comparison="$(python3 "$kit/share/globalcube/compare-vti.py" "$base-cpu.vti" "$base-opengl.vti" \
    --label "$label" --csv "$out/agreement.csv" 2>&1)" && agreed=1 || agreed=0
  printf '%s\n' "$comparison" | sed 's/^/   /'
  worst="$(echo "$comparison" | sed -n 's/.*max relative difference \([^ ]*\).*/\1/p' | sort -g | tail -n 1)"
  if ((agreed)); then
    record "agree-$name" "$(elapsed "$begin")" pass "$label: max relative difference $worst (CPU $(json "$base-cpu.json" Seconds) s; OpenGL $(json "$base-opengl.json" Seconds) s)"
  else
    record "agree-$name" "$(elapsed "$begin")" fail "$label: ${worst:-no comparison}; the backends disagree beyond 1e-4"
  fi
done

total="$(elapsed "$start")"
echo "== gpu-check: $failures failed step(s) of $(($(wc -l <"$out/steps.csv") - 1)); $total s in all" \
  "(OpenGL on the $gl_run, device $device); tables and log in $out"
table "$out/steps.csv"
((failures == 0))
