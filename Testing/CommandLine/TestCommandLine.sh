#!/usr/bin/env bash
# Usage: TestCommandLine.sh GLOBALCUBE WORKDIR DATADIR
set -u
globalcube="$1"
work="$2"
data="$3"
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

# expect_error "what" "expected text" command...: exit 1, one stderr line containing the text,
# and no out.vti / summary.json left behind.
expect_error() {
  local what="$1" expected="$2"
  shift 2
  rm -f out.vti summary.json
  "$@" >stdout.txt 2>stderr.txt
  local status=$?
  [ "$status" -eq 1 ] || fail "$what: exit status $status, expected 1"
  [ "$(wc -l <stderr.txt)" -eq 1 ] || fail "$what: stderr has $(wc -l <stderr.txt) lines: $(cat stderr.txt)"
  grep -qF "globalcube: error: " stderr.txt || fail "$what: no error line: $(cat stderr.txt)"
  grep -qF -- "$expected" stderr.txt || fail "$what: '$expected' not in: $(cat stderr.txt)"
  [ ! -e out.vti ] && [ ! -e out.vti.partial ] || fail "$what: left an output file"
  [ ! -e summary.json ] || fail "$what: left a summary"
}

# A real run: scene, solve, summary.
"$globalcube" scene haze-block --size 6 -o scene.vti || fail "scene"
"$globalcube" solve scene.vti -o result.vti --framebuffer 4 --backend cpu --json result.json 2>/dev/null || fail "solve"
[ -s result.vti ] || fail "solve wrote no result"
for key in '"Iterations"' '"Residual"' '"ErrorEstimate"' '"Backend": "CPU"' '"TotalEscapedPower"' '"Convergence"' '"Effects": "gray (1 channel); scattering in'; do
  grep -qF "$key" result.json || fail "summary lacks $key"
done
# Backend Auto: OpenGL on a GPU, else the CPU backend with the reason.
"$globalcube" solve scene.vti -o auto.vti --framebuffer 4 --json auto.json 2>/dev/null || fail "solve (Auto)"
grep -qF '"Backend": "OpenGL"' auto.json || grep -qF '"BackendChoice": "Auto: ' auto.json ||
  fail "Auto ran the CPU backend without saying why"
# The OpenGL backend on the headless software renderer: same answer, its device in the summary.
"$globalcube" solve scene.vti -o gl.vti --framebuffer 4 --backend opengl --device software --json gl.json 2>/dev/null || fail "solve --backend opengl"
grep -qF '"Backend": "OpenGL"' gl.json || fail "the OpenGL run's summary does not say OpenGL"
grep -qF 'llvmpipe' gl.json || fail "the OpenGL run's summary does not name the renderer"
# A picture on the headless window.
"$globalcube" picture result.vti IncidentRadiation -o slice.png --size 128 2>/dev/null || fail "picture"
[ "$(head -c 4 slice.png | tail -c 3)" = "PNG" ] || fail "picture wrote no PNG"
"$globalcube" montecarlo scene.vti -o mc.vti --histories 2000 --seed 3 2>/dev/null || fail "montecarlo"
[ -s mc.vti ] || fail "montecarlo wrote no result"

# The scenes shipped in Data/ are what `globalcube scene` generates.
for name in lounge entrance; do
  "$globalcube" scene "$name" -o "shipped-$name.vti" || fail "scene $name"
  cmp -s "shipped-$name.vti" "$data/$name.vti" || fail "Data/$name.vti differs from 'globalcube scene $name'"
done

# The hierarchy: ports 1 and 2 written beside the result.
"$globalcube" scene lounge --size 12 -o lounge.vti || fail "scene lounge"
"$globalcube" solve lounge.vti -o lh.vti --framebuffer 4 --backend cpu --levels 2 --radiosity-threshold 0.1 \
  --level-framebuffer 4,4,2 --hierarchy lh.vtm --table lh.csv --json lh.json 2>/dev/null || fail "solve --levels"
grep -qF '"HierarchyLevels": 2' lh.json || fail "the summary does not give the hierarchy levels"
[ -s lh.vtm ] && grep -qF 'name="Level 2"' lh.vtm || fail "the hierarchy has no block Level 2"
head -1 lh.csv | grep -qF 'Level,Step,Elements,Rays' || fail "the convergence CSV has no header"
[ "$(cut -d, -f1 lh.csv | sort -u | tr '\n' ' ')" = "0 1 2 Level " ] || fail "the table lacks levels: $(cut -d, -f1 lh.csv | sort -u)"

# The albedo study, tiny: the four methods, CSV and plot.
"$globalcube" bench albedo --size 4 --albedos 0.5 --csv albedo.csv --plot albedo.png >/dev/null 2>&1 || fail "bench albedo"
[ "$(wc -l <albedo.csv)" -eq 5 ] && head -1 albedo.csv | grep -qF 'albedo,method,sweeps' || fail "bench albedo wrote no table"
[ "$(head -c 4 albedo.png | tail -c 3)" = "PNG" ] || fail "bench albedo wrote no plot"

# The accuracy study, tiny: a row per setting (the reference, R 2 and 4, one tolerance, one
# acceleration, one hierarchy, the OpenGL backend, the four presets), a Pareto front, the plot.
"$globalcube" bench accuracy --scenes haze-block:6 --reference 8 --framebuffers 2,4 --tolerances 1e-3 \
  --methods jacobi --levels-list 1 --thresholds 0.3 --final-gathers 1 --device software \
  --csv accuracy.csv --plot accuracy.png >/dev/null 2>&1 || fail "bench accuracy"
head -1 accuracy.csv | grep -qxF 'scene,size,channels,setting,group,backend,framebuffer,tolerance,acceleration,levels,radiosity_threshold,final_gathers,steps,converged,seconds,cpu_seconds,peak_mib,rms_error_g,max_error_g,rms_error_radiosity,max_error_radiosity,pareto,same_as' ||
  fail "bench accuracy wrote no table header"
[ "$(wc -l <accuracy.csv)" -eq 12 ] && [ "$(grep -c ',preset,' accuracy.csv)" -eq 4 ] || fail "bench accuracy: $(wc -l <accuracy.csv) lines"
awk -F, '$22 == 1 { front++ } $4 == "R 2" { r2 = $18 } $4 == "R 4" { r4 = $18 }
  END { exit !(front >= 1 && r2 > r4 && r4 > 0) }' accuracy.csv || fail "bench accuracy: no Pareto front, or G's error does not fall with R"
[ "$(head -c 4 accuracy.png | tail -c 3)" = "PNG" ] || fail "bench accuracy wrote no plot"

# A preset: its settings in the summary; a hand-set option beside it is refused.
"$globalcube" solve scene.vti -o draft.vti --accuracy draft --backend cpu --json draft.json 2>/dev/null || fail "solve --accuracy draft"
grep -qF '"Accuracy": "draft"' draft.json && grep -qF '"FrameBufferSize": 4' draft.json || fail "the draft preset is not in the summary"
expect_error "preset and a hand-set option" "--framebuffer is set by --accuracy draft" "$globalcube" solve scene.vti -o out.vti --accuracy draft --framebuffer 8 --json summary.json
expect_error "unknown preset" "--accuracy must be custom, draft, balanced, precise or reference" "$globalcube" solve scene.vti -o out.vti --accuracy fast

# The effects study, tiny: a row per shortcut, CSV and plot.
"$globalcube" bench effects --size 4 --framebuffer 2 --csv effects.csv --plot effects.png >/dev/null 2>&1 || fail "bench effects"
[ "$(wc -l <effects.csv)" -eq 6 ] && head -1 effects.csv | grep -qF 'shortcut,scene,seconds,full_model_seconds' || fail "bench effects wrote no table"

# Bad input.
expect_error "albedo 1 in the study" "--albedos must be below 1" "$globalcube" bench albedo --size 4 --albedos 1
expect_error "unknown method" "--methods takes auto, jacobi, krylov or diffusion, not 'sor'" "$globalcube" bench albedo --size 4 --methods jacobi,sor
expect_error "unknown group" "--groups takes framebuffer," "$globalcube" bench accuracy --scenes haze-block:6 --groups speed
expect_error "bad scene list" "--scenes needs a comma-separated list of NAME:N[:M]" "$globalcube" bench accuracy --scenes haze-block:x
expect_error "too many levels" "HierarchyLevels 9 is more than the 4 levels" "$globalcube" solve lounge.vti -o out.vti --levels 9 --json summary.json
expect_error "negative threshold" "--radiosity-threshold must be a finite number >= 0" "$globalcube" solve lounge.vti -o out.vti --levels 1 --radiosity-threshold -1
expect_error "bad level framebuffer" "--level-framebuffer needs sizes" "$globalcube" solve lounge.vti -o out.vti --levels 1 --level-framebuffer 8,x
expect_error "missing file" "cannot open 'missing.vti'" "$globalcube" solve missing.vti -o out.vti --json summary.json
echo "not a vti" >text.vti
expect_error "non-VTI file" "is not a VTK XML image data" "$globalcube" solve text.vti -o out.vti --json summary.json
head -c 700 scene.vti >truncated.vti
expect_error "truncated file" "cannot read 'truncated.vti'" "$globalcube" solve truncated.vti -o out.vti --json summary.json
# Files VTK 9.2's reader crashes on or exhausts memory with (found by Fuzz.ImageInput) are refused.
corpus="$data/../Testing/Fuzz/corpus"
expect_error "piece outside the whole extent" "a Piece's Extent (0 4 0 3 0 3) is not inside the WholeExtent" "$globalcube" solve "$corpus/segv-piece-outside-whole-extent.vti" -o out.vti
expect_error "short ascii cell array" "the ascii array 'A' of a Piece's CellData holds" "$globalcube" solve "$corpus/segv-short-ascii-celldata.vti" -o out.vti
expect_error "two cell arrays of one name" "a Piece's CellData holds two arrays named 'A'" "$globalcube" solve "$corpus/segv-duplicate-celldata-array-name.vti" -o out.vti
# Crashes no check recognises end in the child process that reads (Apps/ChildProcess.h).
for crash in segv-truncated-base64-celldata segv-offset-without-appended-data segv-short-base64-vector-celldata; do
  expect_error "reader crash: $crash" "cannot read '$corpus/$crash.vti': VTK's XML reader crashed on it (killed by signal 11" "$globalcube" solve "$corpus/$crash.vti" -o out.vti --json summary.json
  expect_error "reader crash (picture): $crash" "VTK's XML reader crashed on it" "$globalcube" picture "$corpus/$crash.vti" Source -o out.vti
done
expect_error "reader loop" "cannot read '$corpus/hang-component-count-beyond-int.vti': VTK's XML reader did not finish it in 6 s of CPU time" "$globalcube" solve "$corpus/hang-component-count-beyond-int.vti" -o out.vti --json summary.json
expect_error "compression header" "a compressed array's header announces more blocks than the whole file holds" "$globalcube" solve "$corpus/oom-compression-header-block-count.vti" -o out.vti
expect_error "Source beyond single precision" "must be finite, >= 0 and at most 1e30" "$globalcube" solve "$corpus/inf-source-3.4e38-isothermal-cube-cells.vti" -o out.vti
expect_error "unknown option" "unknown option '--frame'" "$globalcube" solve scene.vti -o out.vti --frame 4
expect_error "bad number" "needs a number" "$globalcube" solve scene.vti -o out.vti --tolerance abc
expect_error "bad backend" "--backend must be" "$globalcube" solve scene.vti -o out.vti --backend gpu
expect_error "bad device" "--device must be auto, software or gpu" "$globalcube" solve scene.vti -o out.vti --device cuda
expect_error "framebuffer 0" "--framebuffer must be between 1 and 1024" "$globalcube" solve scene.vti -o out.vti --framebuffer 0
expect_error "picture of a missing array" "'result.vti': no array 'Nope'" "$globalcube" picture result.vti Nope -o out.vti
expect_error "unknown scene" "unknown scene 'nope'" "$globalcube" scene nope -o out.vti
expect_error "memory limit" "needs an estimated" "$globalcube" solve scene.vti -o out.vti --memory-limit 0.0001 --json summary.json
/usr/bin/python3 - <<'PY' || fail "could not write the bad-data files"
from vtkmodules.vtkIOXML import vtkXMLImageDataReader, vtkXMLImageDataWriter
r = vtkXMLImageDataReader(); r.SetFileName("scene.vti"); r.Update()
image = r.GetOutput()
for name, array, value in [("negative", "Source", -1.0), ("nan", "Source", float("nan")),
                           ("opacity", "Opacity", 2.0)]:
    copy = image.NewInstance(); copy.DeepCopy(image)
    copy.GetPointData().GetArray(array).SetValue(9, value)
    w = vtkXMLImageDataWriter(); w.SetInputData(copy); w.SetFileName(name + ".vti"); w.Write()
copy = image.NewInstance(); copy.DeepCopy(image); copy.GetPointData().RemoveArray("Opacity")
w = vtkXMLImageDataWriter(); w.SetInputData(copy); w.SetFileName("noopacity.vti"); w.Write()
PY
expect_error "negative source" "Source array 'Source' component 0 has value -1 at voxel 9 (i, j, k) = (3, 1, 0)" "$globalcube" solve negative.vti -o out.vti --json summary.json
expect_error "NaN source" "has value nan at voxel 9" "$globalcube" solve nan.vti -o out.vti --json summary.json
expect_error "opacity above 1" "Opacity array 'Opacity' component 0 has value 2" "$globalcube" solve opacity.vti -o out.vti
expect_error "missing array" "no Opacity array selected (point arrays: 'Source', 'Albedo'" "$globalcube" solve noopacity.vti -o out.vti

if [ "$failures" -ne 0 ]; then
  echo "$failures failure(s)"
  exit 1
fi
echo "all command-line checks passed"
