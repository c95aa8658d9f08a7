#!/usr/bin/env bash
# globalcube-bench: every study run tiny (its CSV table and PNG plot), and one clear error line
# with no table left behind for bad options.
# Usage: TestBenchCommand.sh GLOBALCUBE_BENCH WORKDIR
set -u
bench="$1"
work="$2"
source "$(dirname "${BASH_SOURCE[0]}")/Expectations.sh"
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1

# study NAME LINES HEADER [options...]: run the study; its table NAME.csv has LINES lines, the
# first HEADER (the names unquoted), and a plot; NAME.plain is the table without the quotes.
study() {
  local name="$1" lines="$2" header="$3"
  shift 3
  "$bench" "$name" "$@" --csv "$name.csv" --plot "$name.png" >"$name.txt" 2>&1 || fail "bench $name: $(tail -3 "$name.txt")"
  tr -d '"' <"$name.csv" >"$name.plain"
  [ "$(wc -l <"$name.csv")" -eq "$lines" ] || fail "bench $name: $(wc -l <"$name.csv") lines, expected $lines"
  head -1 "$name.plain" | grep -q "^$header" || fail "bench $name: the header is $(head -1 "$name.csv")"
  is_png "$name.png" || fail "bench $name wrote no plot"
}

study flat 3 'size,voxels,rays_per_step,seconds_per_step' --sizes 4,6 --framebuffer 2 --steps 1
study backends 3 'size,backend,rays_per_step' --sizes 4 --framebuffer 2 --steps 1 --device software
grep -qF ',opengl,' backends.plain && grep -qF 'llvmpipe' backends.plain || fail "bench backends: no OpenGL row on llvmpipe"
awk -F, 'NR > 1 && !($6 > 0) { bad = 1 } END { exit bad }' backends.plain || fail "bench backends: no raw ray-march limit"
study table1 5 'level,step,elements,rays,seconds,max_update' --scene lounge --size 8 --framebuffer 4 --levels 1 --final-gathers 1
[ "$(cut -d, -f1 table1.plain | LC_ALL=C sort -u | tr '\n' ' ')" = "0 1 level " ] || fail "bench table1: the table lacks levels: $(cut -d, -f1 table1.plain | sort -u)"
study framebuffer 4 'framebuffer,seconds,error_radiosity,error_incident_radiation' --size 6 --sizes 2,4 --reference 8
awk -F, '$1 == 2 { r2 = $4 } $1 == 4 { r4 = $4 } END { exit !(r2 > r4 && r4 > 0) }' framebuffer.plain || fail "bench framebuffer: G's error does not fall with R"
study threshold 4 'threshold,seconds,speedup,voxel_leaves' --size 8 --framebuffer 4 --levels 1 --thresholds 0.3,0.1
grep -q '^flat,' threshold.plain || fail "bench threshold: no flat row"
# The albedo study: the four methods.
study albedo 5 'albedo,method,sweeps' --size 4 --albedos 0.5
# The accuracy study: a row per setting (the reference, R 2 and 4, one tolerance, one
# acceleration, one hierarchy, the OpenGL backend, R 2 and 4 with the direct light on and off, one
# multi-level gather, the four presets, the Monte Carlo comparison), a Pareto front.
study accuracy 18 'scene,size,channels,setting,group,backend,framebuffer,tolerance,acceleration,levels,direct_light,gather_levels,gather_footprint,radiosity_threshold,final_gathers,steps,converged,seconds,cpu_seconds,peak_mib,rms_error_g,max_error_g,rms_error_radiosity,max_error_radiosity,pareto,same_as,standard_error_g$' \
  --scenes haze-block:6 --reference 8 --framebuffers 2,4 --tolerances 1e-3 --methods jacobi --levels-list 1 \
  --thresholds 0.3 --final-gathers 1 --gather-footprints 2 --device software --monte-carlo haze-block:2000
[ "$(grep -c ',preset,' accuracy.plain)" -eq 4 ] || fail "bench accuracy: not four presets"
awk -F, '$25 == 1 { front++ } $4 == "R 2" { r2 = $21 } $4 == "R 4" { r4 = $21 } $5 == "monte-carlo" { mc = $27 }
  $4 == "R 4 direct light on" { on = $11 } $4 == "R 4 direct light off" { off = $11 + 1 }
  $5 == "gather" { levels = $12; footprint = $13; gathered = $21 }
  END { exit !(front >= 1 && r2 > r4 && r4 > 0 && mc > 0 && on == 1 && off == 1 && levels == 16 &&
    footprint == 2 && gathered > 0) }' accuracy.plain ||
  fail "bench accuracy: no Pareto front, G's error does not fall with R, no Monte Carlo error, the direct light not as asked, or no multi-level gather"
# The effects study: a row per shortcut.
study effects 6 'shortcut,scene,seconds,full_model_seconds' --size 4 --framebuffer 2
# The Monte Carlo study: per scene the truth, a row per preset and the walk to the target; the
# preset's error has a matching walk, and the walk to the target comes within --match of it.
study montecarlo 7 'scene,size,method,framebuffer,hierarchy_levels,histories,seconds,cpu_seconds,rms_error_g,truth_error,walk_histories,walk_seconds,walk_rms_error_g,walk_seconds_at_error,speedup$' \
  --scenes haze-block,scattering-cube:albedo=0.9 --sizes 6 --presets draft --truth-histories 2000 --target 0.05 --match 0.2
[ "$(grep -c ',truth,' montecarlo.plain)" -eq 2 ] || fail "bench montecarlo: not a truth row per scene"
awk -F, '$3 == "draft" && ($9 > 0 && $11 > 0 && $13 / $9 > 0.8 && $13 / $9 < 1.2) { draft++ }
  $3 == "monte-carlo" && ($9 == 0.05 && $13 > 0.04 && $13 < 0.06) { walk++ }
  END { exit !(draft == 2 && walk == 2) }' montecarlo.plain ||
  fail "bench montecarlo: a preset without a matching walk, or no walk to the target"
# The MPI study: a row per configuration; divided, the rank receives the other's faces in every
# sweep and the run is as converged as on one rank.
study mpi 3 'scene,size,levels,ranks,threads,seconds,setup_seconds,sweeps,seconds_per_sweep,exchange_seconds_per_sweep,exchange_share_of_sweep,bytes_received_per_sweep,load_imbalance,peak_memory_mib_per_rank,converged,speedup$' \
  --runs haze-block:6:0 --configurations 1x1,2x1 --framebuffer 2
awk -F, '$4 == 1 && $12 == 0 && $13 == 1 && $15 == 1 { one++ }
  $4 == 2 && $12 > 0 && $13 >= 1 && $15 == 1 && $14 > 0 { two++ }
  END { exit !(one == 1 && two == 1) }' mpi.plain ||
  fail "bench mpi: no exchange on 2 ranks, an exchange on 1, or a run that did not converge"
# The scale study: both gathers at 8^3 with G compared (the coarse cells change it a little),
# beyond --sample-above the multi-level rays of a sample of receivers (steps per ray, no sweep
# time).
study scale 4 'scene,size,gather,seconds_per_step,rays_per_step,steps_per_ray,receivers,' \
  --scenes haze-block --sizes 8,12 --framebuffer 2 --compare-up-to 8 --sample-above 8 --sampled-receivers 16
awk -F, '$2 == 8 && $3 == "single" && $4 > 0 { single++ }
  $2 == 8 && $3 == "multi" && $6 > 0 && $11 > 0 && $11 < 0.2 { multi++ }
  $2 == 12 && $3 == "multi" && $4 == "nan" && $6 > 0 && $7 == 16 { sampled++ }
  END { exit !(single == 1 && multi == 1 && sampled == 1) }' scale.plain ||
  fail "bench scale: no single- and multi-level rows at 8^3 with G compared, or no sampled row at 12^3"

# Bad options.
expect_error "albedo 1 in the study" "--albedos: must be in [0, 1), not '1'" "$bench" albedo --size 4 --albedos 1 --csv out.csv
expect_error "unknown method" "--methods: must be auto, jacobi, krylov or diffusion, not 'sor'" "$bench" albedo --size 4 --methods jacobi,sor
expect_error "unknown group" "--groups: must be framebuffer, tolerance, acceleration, hierarchy, backend, directlight, gather or preset, not 'speed'" "$bench" accuracy --scenes haze-block:6 --groups speed
expect_error "bad scene list" "--scenes: must be NAME:N[:M] with whole numbers >= 1, not 'haze-block:x'" "$bench" accuracy --scenes haze-block:x
expect_error "unknown scene" "unknown scene 'nope'" "$bench" accuracy --scenes nope:4 --csv out.csv
expect_error "bad scene parameter" "--scenes: 'wall:haze' must be NAME[:PARAMETER=VALUE...], not 'haze'" "$bench" montecarlo --scenes wall:haze --csv out.csv
expect_error "unknown scene parameter" "--scenes: " "$bench" montecarlo --scenes wall:beta=2 --csv out.csv
expect_error "bad size" "--sizes: must be between 1 and 1024, not '0'" "$bench" flat --sizes 4,0 --csv out.csv
expect_error "bad run" "--runs: 'lounge:8' must be SCENE:SIZE:LEVELS" "$bench" mpi --runs lounge:8 --csv out.csv
expect_error "bad configuration" "--configurations: '2' must be RANKSxTHREADS" "$bench" mpi --configurations 2 --csv out.csv
expect_error "unknown option" "unknown option '--scenes'" "$bench" effects --scenes lounge:4
expect_error "unknown study" "unknown command 'nope'" "$bench" nope

finish bench
