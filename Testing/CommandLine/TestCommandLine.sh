#!/usr/bin/env bash
# The globalcube command: outputs, and one clear error line with no output file for bad input.
# Usage: TestCommandLine.sh GLOBALCUBE WORKDIR DATADIR
set -u
globalcube="$1"
work="$2"
data="$3"
source "$(dirname "${BASH_SOURCE[0]}")/Expectations.sh"
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1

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
is_png slice.png || fail "picture wrote no PNG"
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
head -1 lh.csv | grep -qF '"Level","Step","Elements","Rays"' || fail "the convergence CSV has no header"
[ "$(cut -d, -f1 lh.csv | LC_ALL=C sort -u | tr '\n' ' ')" = '"Level" 0 1 2 ' ] || fail "the table lacks levels: $(cut -d, -f1 lh.csv | sort -u)"

# A preset: its settings in the summary; a hand-set option beside it is refused.
"$globalcube" solve scene.vti -o draft.vti --accuracy draft --backend cpu --json draft.json 2>/dev/null || fail "solve --accuracy draft"
grep -qF '"Accuracy": "draft"' draft.json && grep -qF '"FrameBufferSize": 4' draft.json || fail "the draft preset is not in the summary"
expect_error "preset and a hand-set option" "--framebuffer is set by --accuracy draft" "$globalcube" solve scene.vti -o out.vti --accuracy draft --framebuffer 8 --json summary.json
expect_error "preset and a hand-set gather" "--gather-levels is set by --accuracy balanced" "$globalcube" solve scene.vti -o out.vti --accuracy balanced --gather-levels 4 --json summary.json
expect_error "unknown preset" "--accuracy: must be custom, draft, balanced, precise or reference, not 'fast'" "$globalcube" solve scene.vti -o out.vti --accuracy fast

# Bad input.
expect_error "too many levels" "HierarchyLevels 9 is more than the 4 levels" "$globalcube" solve lounge.vti -o out.vti --levels 9 --json summary.json
expect_error "negative threshold" "--radiosity-threshold: must be >= 0, not '-1'" "$globalcube" solve lounge.vti -o out.vti --levels 1 --radiosity-threshold -1
expect_error "bad level framebuffer" "--level-framebuffer: needs a whole number, not 'x'" "$globalcube" solve lounge.vti -o out.vti --levels 1 --level-framebuffer 8,x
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
expect_error "bad number" "--tolerance: needs a number, not 'abc'" "$globalcube" solve scene.vti -o out.vti --tolerance abc
expect_error "bad backend" "--backend: must be auto, opengl or cpu, not 'gpu'" "$globalcube" solve scene.vti -o out.vti --backend gpu
expect_error "bad device" "--device: must be auto, software or gpu, not 'cuda'" "$globalcube" solve scene.vti -o out.vti --device cuda
expect_error "framebuffer 0" "--framebuffer: must be between 1 and 1024, not '0'" "$globalcube" solve scene.vti -o out.vti --framebuffer 0
expect_error "picture of a missing array" "'result.vti': no array 'Nope'" "$globalcube" picture result.vti Nope -o out.vti
expect_error "unknown scene" "unknown scene 'nope'" "$globalcube" scene nope -o out.vti
expect_error "a parameter of another scene" "scene 'lounge' has no parameter 'beta'" "$globalcube" scene lounge --beta 2 -o out.vti
expect_error "no output" "-o is required" "$globalcube" solve scene.vti --json summary.json
expect_error "no histories" "--histories is required" "$globalcube" montecarlo scene.vti -o out.vti
expect_error "the studies are globalcube-bench" "unknown command 'bench'" "$globalcube" bench albedo
"$globalcube" solve --help >help.txt || fail "solve --help"
grep -qF -- "--framebuffer INT:between 1 and 1024=16" help.txt || fail "solve --help does not describe --framebuffer: $(cat help.txt)"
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

finish command-line
