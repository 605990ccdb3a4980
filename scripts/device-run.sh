#!/usr/bin/env bash
# Runs on the GPU machine: the carried CUDA tests and benchmarks; if the carried binaries
# cannot run there, builds the header-only configuration (core, backends, tests, bench)
# with the machine's own nvcc and runs that. Results go to $OUT (or ./device-out).
# `device-run.sh scenes` instead runs the paper's dissolution scenes for their full time on
# the GPU without writers (scripts/figures.sh run; each run's dissolution.csv and log come
# back in scenes.tgz, for `scripts/figures.sh plot`) and the sphere-pour benchmark.
# `device-run.sh profile` runs the sphere pour and the 100k/1M dam break plain and with
# `solvo run --profile` (each plugin's work timed), Nsight Systems' kernel table when nsys is
# there, and the region-growing benchmark.
# `device-run.sh fluid` runs `solvo bench fluid` (wcsph and dfsph, 100k to 10M, and the largest
# dam break that fits the card).
# `device-run.sh physics` runs validation scenes that take too long on 2 CPU cores (the
# hydrostatic tank, the Archimedes check's convergence, scripts/archimedes-study.sh) and
# analyses them there; h5py comes as a wheel in .whl (README's device notes).
# `device-run.sh pour` runs the full sphere pour at both resolutions with each solid volume
# model (dissolution.csv of each into pour.tgz, for scripts/dissolution-curves.py here).
# `device-run.sh ab` runs the sphere pour's variants of the carried build (bench/sphere_pour_ab.sh
# with no base: the neighbour list, fused surface tension and Eq. 2 in the force pass on and
# off, with profiles), the CUDA tests of the plugins they touch, two full pours of each sphere
# with Eq. 2 in its own pass and in the force pass (ens.tgz), and nsys' kernel table.
set -uo pipefail
out=${OUT:-device-out}
# Several modes in one call (`device-run.sh deposit dfsph`): each in turn, into the same $OUT.
if [ $# -gt 1 ]; then
  for m in "$@"; do bash "$0" "$m"; done
  exit 0
fi
mode=${1:-tests}
mkdir -p "$out"
nvidia-smi --query-gpu=name,driver_version,memory.total --format=csv | tee "$out/gpu.txt"
[ -f .device/pack.tar.xz ] && tar -C .device -xJf .device/pack.tar.xz
export LD_LIBRARY_PATH="$PWD/.device/lib${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}"
bin=.device/bin
# Stamps of the benchmark JSONs (bench/scene_rate.py): the card and the packed build's commit.
export SOLVO_MACHINE=${SOLVO_MACHINE:-"the machine of one $(nvidia-smi --query-gpu=name --format=csv,noheader | head -1) (each run names its backend)"}
export SOLVO_COMMIT=${SOLVO_COMMIT:-$(cat .device/commit 2>/dev/null || echo unknown)}
# Nsight Systems, when the machine has it: kernel_table NAME COMMAND... profiles COMMAND and
# leaves its kernel and CUDA API tables in $out/NAME_*.csv (log: $out/nsys_NAME.log).
nsys=$(command -v nsys || ls /usr/local/cuda/bin/nsys /opt/nvidia/nsight-systems/*/bin/nsys 2>/dev/null | head -1)
kernel_table() {
  local name=$1
  shift
  timeout 200 "$nsys" profile -o "$out/$name" --force-overwrite true "$@" >"$out/nsys_$name.log" 2>&1
  timeout 100 "$nsys" stats -r cuda_gpu_kern_sum,cuda_api_sum -f csv -o "$out/$name" \
    "$out/$name.nsys-rep" >>"$out/nsys_$name.log" 2>&1
  rm -f "$out/$name.nsys-rep" "$out/$name.sqlite"
}
# What the carried tests read: the scenes, the bunny (scenes name it at build/cpu/data/meshes:
# tests and the melting benchmark) and a sampling cache.
test_env() {
  export SOLVO_CACHE_DIR="$PWD/device-cache" SOLVO_TEST_SCENES_DIR="$PWD/tests/plugins/scenes"
  export SOLVO_BUNNY="$PWD/.device/meshes/bunny00.off"
  mkdir -p build/cpu/data/meshes && cp .device/meshes/bunny00.off build/cpu/data/meshes/
}
# `device-run.sh cuda`: the carried build's [cuda] test cases only, a restart on CUDA (its
# checkpoints come back), the rigid-body benchmark and the sphere pour's steps/s: the short
# check after a change, on a tight device budget.
if [ "$mode" = cuda ]; then
  test_env
  for t in test_core_backend test_gravity_box test_wcsph test_sph_sampler test_samplers \
      test_dissolution test_rigid_bodies test_solid_boundaries test_plugin_scenes test_bubbles \
      test_melting; do
    echo "== $t [cuda]" | tee -a "$out/tests.txt"
    SOLVO_TEST_BACKEND=cuda timeout 150 "$bin/$t" 2>&1 | tail -4 | tee -a "$out/tests.txt"
  done
  # Restart on CUDA: two uninterrupted runs and one resumed at T; their final checkpoints
  # come back for tests/restart/restart_check.py cuda_compare.
  mkdir -p "$out/restart"
  r=tests/restart/restart.yaml
  for run in full again; do
    timeout 60 "$bin/solvo" run $r --quiet --backend cuda --out "/tmp/restart_$run" --checkpoint-every 0.05
  done
  timeout 60 "$bin/solvo" run $r --quiet --backend cuda --out /tmp/restart_half --checkpoint-every 0.05 \
    --set time.end=0.1
  timeout 60 "$bin/solvo" run --resume /tmp/restart_half --quiet --backend cuda --set time.end=0.2 \
    2>&1 | tail -2 | tee "$out/restart/resume.txt"
  for run in full again half; do
    cp "$(ls /tmp/restart_$run/checkpoints/*.h5 | tail -1)" "$out/restart/$run.h5"
  done
  timeout 90 "$bin/bench_rigid_bodies" --backend cuda --out "$out/bench_rigid_bodies_cuda.json" |
    tee "$out/bench.txt"
  # A million bubbles in 100k fluid particles (#26's goal: 1 ms a step on an H100).
  timeout 90 "$bin/bench_bubbles" --backend cuda --interpolation both \
    --out "$out/bench_bubbles_cuda.json" | tee -a "$out/bench.txt"
  # The melting pass's share of the step, Eq. 6 and conduction (reduced scenes).
  timeout 90 "$bin/bench_melting" --backend cuda --machine gpu \
    --out "$out/bench_melting_cuda.json" | tee -a "$out/bench.txt"
  timeout 120 bash bench/sphere_pour.sh "$bin/solvo" cuda 2000 "$out/sphere_pour_cuda.json" |
    tee -a "$out/bench.txt"
  exit 0
fi
# `device-run.sh erosion`: the [cuda] tests of the neighbour grid (periodic), the fluid,
# dissolution, the solids' Psi, rigid bodies, strata, sediment, melting and bubbles; the
# reduced erosion scenes and Poiseuille on CUDA (their output comes back in runs.tgz, checked
# here by tests/apps/*.py); the periodic channel's and erosion's costs (bench/periodic.sh,
# bench/erosion_cost.sh on the river bed and the reduced coastal arch).
if [ "$mode" = erosion ]; then
  test_env
  for t in test_core_backend test_wcsph test_dfsph test_dissolution test_solid_boundaries \
      test_rigid_bodies test_strata test_sediment test_plugin_scenes test_melting test_bubbles; do
    echo "== $t [cuda]" | tee -a "$out/tests.txt"
    SOLVO_TEST_BACKEND=cuda timeout 150 "$bin/$t" 2>&1 | tail -4 | tee -a "$out/tests.txt"
  done
  mkdir -p "$out/runs"
  for s in poiseuille river_bed_ci river_bed_sediment_ci coastal_arch_ci; do
    timeout 200 "$bin/solvo" run "data/scenes/$s.yaml" --backend cuda --quiet --out "$out/runs/$s" \
      >"$out/runs/$s.log" 2>&1
    echo "== $s: rc $?; $(grep summary "$out/runs/$s.log" | sed 's/.*summary: //')" | tee -a "$out/tests.txt"
  done
  tar -C "$out" -czf "$out/runs.tgz" runs && rm -rf "$out/runs"
  timeout 200 bash bench/periodic.sh "$bin/solvo" cuda 2000 "$out/periodic_cuda.json" | tee "$out/bench.txt"
  SCENE=river BACKEND=cuda STEPS=2000 REPS=2 timeout 240 bash bench/erosion_cost.sh "$bin/solvo" \
    "$out/erosion_cost_river_cuda.json" | tee -a "$out/bench.txt"
  BACKEND=cuda STEPS=2000 REPS=3 timeout 120 bash bench/erosion_cost.sh "$bin/solvo" \
    "$out/erosion_cost_arch_cuda.json" | tee -a "$out/bench.txt"
  exit 0
fi
# `device-run.sh deposit`: the full river_bed_sediment scene on CUDA as shipped and with one
# setting changed at a time (finer or coarser grains, a lower or higher deposit speed, a
# faster flow; the first and last outputs), checked by tests/apps/check_river.py --sediment --lee
# there where h5py is, else here: where the grains deposit around the boulder.
if [ "$mode" = deposit ]; then
  export SOLVO_CACHE_DIR="$PWD/device-cache"
  mkdir -p "$out/deposit"
  v() {
    local name=$1
    shift
    timeout 150 "$bin/solvo" run data/scenes/river_bed_sediment.yaml --backend cuda --quiet \
      --out "$out/deposit/$name" --set time.output_interval=3.0 \
      --set 'writers=[{plugin: hdf5, fields: "id, phase, velocity, activation_energy, deposited"}]' "$@" \
      >"$out/deposit/$name.log" 2>&1
    echo "== $name ($*): rc $?; $(grep summary "$out/deposit/$name.log" | sed 's/.*summary: //')" |
      tee -a "$out/deposit.txt"
    python3 tests/apps/check_river.py "$out/deposit/$name" --sediment --lee 2>&1 | tail -6 | tee -a "$out/deposit.txt"
    tar -C "$out/deposit" -cJf "$out/deposit_$name.tar.xz" "$name" && rm -rf "$out/deposit/$name"
  }
  v shipped
  v finer --set phenomena.2.grain_diameter=3.0e-4
  v coarser --set phenomena.2.grain_diameter=1.0e-3
  v deposit_slower --set phenomena.2.deposit_speed=0.02
  v deposit_faster --set phenomena.2.deposit_speed=0.1
  v faster --set phenomena.0.target_velocity=[0.6,0,0]
  exit 0
fi
# `device-run.sh memory`: wcsph's bytes per particle and steps/s on CUDA at 100k, 1M and 10M,
# with the neighbour list (the default) and without it, 2 000 steps each; with the packed
# build and, where it was packed (DEVICE_BASE_BUILD), the build it is compared with
# (bin/solvo_base.sh), run after each other on the same card; then the largest dam break an
# 80 GB card holds (no list, grid cells of h) for 100 steps.
if [ "$mode" = memory ]; then
  for s in solvo_base.sh solvo; do
    [ -x "$bin/$s" ] || continue
    for n in 100000 1000000 10000000; do
      for list in 96 0; do
        timeout 150 "$bin/$s" bench fluid --backend cuda --sizes $n --solvers wcsph --steps 2000 \
          --set fluid.neighbour_list=$list --out "$out/bench_fluid_${s}_${n}_list$list.json" 2>&1 |
          grep -v '\] info:' | tee -a "$out/memory.txt"
      done
    done
  done
  timeout 150 "$bin/solvo" bench fluid --backend cuda --sizes 1000000 --solvers wcsph --steps 2000 \
    --set fluid.neighbour_list=0 --set fluid.grid_cells_per_radius=1 \
    --out "$out/bench_fluid_lean_1m.json" 2>&1 | grep -v '\] info:' | tee -a "$out/memory.txt"
  bpp=$(python3 -c "import json; print(json.load(open('$out/bench_fluid_lean_1m.json'))['runs'][0]['bytes_per_particle'])" 2>/dev/null)
  if [ -n "$bpp" ]; then
    # 79 GiB over the bytes per particle, less the walls (about 1/8 of the particles there).
    n=$(python3 -c "print(int(0.92 * 79 * 2**30 / $bpp / 1.125))")
    echo "== the largest for an 80 GB card: $n fluid particles ($bpp bytes per particle at 1M)" | tee -a "$out/memory.txt"
    timeout 240 "$bin/solvo" bench fluid --backend cuda --sizes "$n" --solvers wcsph --steps 100 \
      --set fluid.neighbour_list=0 --set fluid.grid_cells_per_radius=1 \
      --out "$out/bench_fluid_largest_cuda.json" 2>&1 | grep -v '\] info:' | tee -a "$out/memory.txt"
  fi
  exit 0
fi
# `device-run.sh pour-ab`: the sphere pour's steps/s with the packed build and the one it is
# compared with (DEVICE_BASE_BUILD: bin/solvo_base.sh), interleaved on the same card, three
# times each, then once each with --profile (bench/sphere_pour.sh; JSONs in pour_ab.tgz).
if [ "$mode" = pour-ab ]; then
  export SOLVO_CACHE_DIR="$PWD/device-cache"
  mkdir -p "$out/pour_ab"
  for r in 1 2 3 profile; do
    for s in solvo_base.sh solvo; do
      [ -x "$bin/$s" ] || continue
      extra=""
      [ "$r" = profile ] && extra=--profile
      EXTRA=$extra timeout 120 bash bench/sphere_pour.sh "$bin/$s" cuda 2000 \
        "$out/pour_ab/${s%.sh}_$r.json" | grep "steps/s" | sed "s/^/$s $r: /" | tee -a "$out/pour_ab.txt"
    done
  done
  tar -C "$out" -czf "$out/pour_ab.tgz" pour_ab && rm -rf "$out/pour_ab"
  exit 0
fi
# cuda_tests DIR SECONDS "BINARY [CATCH FILTER]"...: each carried test binary on CUDA, its
# output in DIR/BINARY_cuda.txt and its last lines in DIR/tests.txt.
cuda_tests() {
  local dir=$1 limit=$2 t
  shift 2
  for t in "$@"; do
    set -- $t
    SOLVO_TEST_BACKEND=cuda timeout "$limit" "$bin/$1" ${2:-} >"$dir/$1_cuda.txt" 2>&1
    echo "== $t [cuda]: $(tail -2 "$dir/$1_cuda.txt" | tr '\n' ' ')" | tee -a "$dir/tests.txt"
  done
}
# `device-run.sh skin`: the [cuda] tests of the neighbour grid and both fluids; the dam break
# (both solvers to 0.3 s at 100k) with the base build and this one, twice, interleaved, when
# DEVICE_BASE_BUILD packed one (the cost of the skin's code where it is off); wcsph's steps/s
# with the grid rebuilt every step and reused with a skin (SKINS, default 0.05 0.1: 100k and
# 1M for 2 000 steps, 10M for 1 000, 100k to 0.3 s); the sphere pour with the base build and
# this one (pour-ab) and with a skin of 0.1.
if [ "$mode" = skin ]; then
  export SOLVO_CACHE_DIR="$PWD/device-cache" SOLVO_TEST_SCENES_DIR="$PWD/tests/plugins/scenes"
  o="$out/skin"
  mkdir -p "$o"
  cuda_tests "$o" 200 "test_core_backend [neighbours]" "test_wcsph" "test_dfsph ~[long]"
  b() {
    local s=$1 t=$2
    shift 2
    timeout "$t" "$bin/$s" bench fluid --backend cuda "$@" 2>&1 | grep -v '\] info:' |
      sed "s/^/$s: /" | tee -a "$o/skin.txt"
  }
  for r in 1 2; do
    for s in solvo_base.sh solvo; do
      [ -x "$bin/$s" ] && b $s 90 --sizes 100000 --end 0.3 --out "$o/ab_${s%.sh}_$r.json"
    done
  done
  for skin in ${SKINS:-0.05 0.1}; do
    b solvo 120 --solvers wcsph --sizes 100000 1000000 --steps 2000 \
      --set fluid.neighbour_skin=$skin --out "$o/skin_$skin.json"
    b solvo 60 --solvers wcsph --sizes 100000 --end 0.3 --set fluid.neighbour_skin=$skin \
      --out "$o/skin_full_$skin.json"
  done
  for skin in 0 0.1; do
    b solvo 150 --solvers wcsph --sizes 10000000 --steps 1000 --set fluid.neighbour_skin=$skin \
      --out "$o/skin_10m_$skin.json"
  done
  EXTRA="--set fluid.neighbour_skin=0.1" timeout 120 bash bench/sphere_pour.sh "$bin/solvo" cuda \
    2000 "$o/sphere_pour_skin_0.1.json" | grep "steps/s" | sed "s/^/skin 0.1: /" | tee -a "$o/skin.txt"
  tar -C "$out" -czf "$out/skin.tgz" skin && rm -rf "$o"
  [ -x "$bin/solvo_base.sh" ] && bash "$0" pour-ab
  exit 0
fi
# `device-run.sh skin-check`: the [cuda] tests of every plugin on the neighbour grid, then
# wcsph with a skin of 0.05 h: the 10M dam break for 1 000 steps, the 1M one to 0.3 s, the 1M
# one profiled (--profile) with and without the skin, and the periodic channel
# (bench/periodic.sh) with it.
# `device-run.sh fluid-ab`: the carried build against bin/solvo_base.sh (DEVICE_BASE_BUILD),
# interleaved on one card: the wcsph dam break at 100k and 1M without and with a skin of
# 0.05 h, 10M with it, each profiled at 1M, then pour-ab; first the CUDA tests of the fluid,
# the grid and the phenomena on it.
if [ "$mode" = fluid-ab ]; then
  test_env
  o="$out/fluid_ab"
  mkdir -p "$o"
  cuda_tests "$o" 150 test_wcsph "test_dfsph ~[long]" test_dissolution test_solid_boundaries \
    test_core_backend test_plugin_scenes test_rigid_bodies
  b() {
    local s=$1 t=$2
    shift 2
    timeout "$t" "$bin/$s" bench fluid --backend cuda --solvers wcsph "$@" 2>&1 |
      grep -v '\] info:' | sed "s/^/$s: /" | tee -a "$o/ab.txt"
  }
  for r in 1 2; do
    for s in solvo_base.sh solvo; do
      for skin in 0 0.05; do
        b $s 120 --sizes 100000 1000000 --steps 2000 --set fluid.neighbour_skin=$skin \
          --out "$o/${s%.sh}_${skin}_$r.json"
      done
    done
  done
  for s in solvo_base.sh solvo; do
    b $s 150 --sizes 10000000 --steps 1000 --set fluid.neighbour_skin=0.05 \
      --out "$o/${s%.sh}_10m.json"
    for skin in 0 0.05; do
      timeout 60 "$bin/$s" run \
        data/scenes/dam_break.yaml --backend cuda --quiet --out /tmp/p --set fluid.spacing=0.00504 \
        --set time.max_steps=2000 --set 'writers=[]' --set boundary.open_top=true \
        --set fluid.neighbour_skin=$skin --profile 2>&1 | grep -E "summary|wcsph|neighbour grid|ms/step" |
        sed "s/^/profile $s 1M skin $skin: /" | tee -a "$o/ab.txt"
    done
  done
  tar -C "$out" -czf "$out/fluid_ab.tgz" fluid_ab && rm -rf "$o"
  bash "$0" pour-ab
  exit 0
fi
if [ "$mode" = skin-check ]; then
  test_env
  o="$out/check"
  mkdir -p "$o"
  cuda_tests "$o" 150 test_core_backend test_wcsph "test_dfsph ~[long]" test_dissolution \
    test_solid_boundaries test_rigid_bodies test_strata test_sediment test_plugin_scenes \
    test_melting test_bubbles
  b() { timeout "$1" "$bin/solvo" bench fluid --backend cuda --solvers wcsph "${@:2}" 2>&1 |
    grep -v '\] info:' | tee -a "$o/skin.txt"; }
  b 120 --sizes 10000000 --steps 1000 --set fluid.neighbour_skin=0.05 --out "$o/skin_10m_0.05.json"
  b 120 --sizes 1000000 --end 0.3 --set fluid.neighbour_skin=0.05 --out "$o/skin_1m_full_0.05.json"
  b 120 --sizes 1000000 --end 0.3 --out "$o/skin_1m_full_0.json"
  for skin in 0 0.05; do
    timeout 60 "$bin/solvo" run data/scenes/dam_break.yaml --backend cuda --quiet --out /tmp/p \
      --set fluid.spacing=0.00504 --set time.max_steps=2000 --set 'writers=[]' \
      --set boundary.open_top=true --set fluid.neighbour_skin=$skin --profile 2>&1 |
      grep -E "summary|neighbour grid|ms/step" | sed "s/^/profile 1M skin $skin: /" | tee -a "$o/skin.txt"
  done
  for skin in 0 0.05; do
    EXTRA="--set fluid.neighbour_skin=$skin" timeout 120 bash bench/periodic.sh "$bin/solvo" cuda \
      2000 "$o/periodic_skin_$skin.json" | tail -5 | sed "s/^/periodic skin $skin: /" | tee -a "$o/skin.txt"
  done
  tar -C "$out" -czf "$out/check.tgz" check && rm -rf "$o"
  exit 0
fi
# `device-run.sh dfsph`: test_dfsph [cuda] with its whole output, `solvo bench fluid` at
# 100k (wcsph and dfsph side by side: the ratio of simulated seconds per wall second), and
# the 1M dam break with wcsph and with dfsph at dt_max 5 ms ramped from dt_start 5e-5 s.
if [ "$mode" = dfsph ]; then
  export SOLVO_CACHE_DIR="$PWD/device-cache" SOLVO_TEST_SCENES_DIR="$PWD/tests/plugins/scenes"
  SOLVO_TEST_BACKEND=cuda timeout 200 "$bin/test_dfsph" >"$out/test_dfsph_cuda.txt" 2>&1
  echo "== test_dfsph [cuda]: $(tail -3 "$out/test_dfsph_cuda.txt" | tr '\n' ' ')"
  grep -A3 "warning:" "$out/test_dfsph_cuda.txt" | grep -v '^--'
  b() { timeout "$1" "$bin/solvo" bench fluid --backend cuda "${@:2}" 2>&1 | grep -v '\] info:' | tee -a "$out/fluid.txt"; }
  b 240 --sizes 100000 --end 0.3 --out "$out/bench_fluid_cuda.json"
  b 120 --sizes 1000000 --end 0.3 --solvers wcsph --out "$out/bench_fluid_1m_wcsph_cuda.json"
  b 120 --sizes 1000000 --end 0.3 --solvers dfsph --set fluid.dt_start=5e-5 \
    --out "$out/bench_fluid_1m_dfsph_ramp_cuda.json"
  exit 0
fi
# `device-run.sh fluid`: `solvo bench fluid` on CUDA (#29): wcsph and dfsph at 100k and 1M
# (dt_max 0.5 ms),
# wcsph at 10M, wcsph at 1M without the neighbour list (its bytes per particle), then the
# largest dam break that an 80 GB card holds (grid cells of h; from the bytes per particle
# without the list, which the run drops past 2^31 slots) for 100 steps; and test_dfsph [cuda]
# with its whole output.
if [ "$mode" = fluid ]; then
  export SOLVO_CACHE_DIR="$PWD/device-cache" SOLVO_TEST_SCENES_DIR="$PWD/tests/plugins/scenes"
  for t in test_dfsph test_plugin_scenes; do
    SOLVO_TEST_BACKEND=cuda timeout 150 "$bin/$t" >"$out/${t}_cuda.txt" 2>&1
    echo "== $t [cuda]: $(tail -3 "$out/${t}_cuda.txt" | tr '\n' ' ')"
  done
  b() { timeout "$1" "$bin/solvo" bench fluid --backend cuda "${@:2}" 2>&1 | grep -v '\] info:' | tee -a "$out/fluid.txt"; }
  b 240 --sizes 100000 --end 0.3 --out "$out/bench_fluid_cuda.json"
  # At 5 mm dfsph needs steps of at most 0.5 ms from rest (docs/dfsph.md); wcsph's are 20 us.
  b 200 --sizes 1000000 --end 0.3 --set time.dt_max=0.0005 --out "$out/bench_fluid_1m_cuda.json"
  b 150 --sizes 10000000 --solvers wcsph --steps 2000 --out "$out/bench_fluid_10m_cuda.json"
  b 100 --sizes 1000000 --solvers wcsph --steps 2000 --set fluid.neighbour_list=0 \
    --out "$out/bench_fluid_no_list_cuda.json"
  bpp=$(python3 -c "import json; print(json.load(open('$out/bench_fluid_no_list_cuda.json'))['runs'][0]['bytes_per_particle'])" 2>/dev/null)
  if [ -n "$bpp" ]; then
    # 80 GB over the bytes per particle, less the walls (about 1/8 of the particles there).
    n=$(python3 -c "print(int(0.92 * 80e9 / $bpp / 1.125))")
    echo "== the largest for an 80 GB card: $n fluid particles ($bpp bytes per particle at 1M)" | tee -a "$out/fluid.txt"
    b 300 --sizes "$n" --solvers wcsph --steps 100 --set fluid.grid_cells_per_radius=1 \
      --out "$out/bench_fluid_largest_cuda.json"
  fi
  exit 0
fi
# `device-run.sh study`: the paper's Fig. 13 study (data/studies/eq5.yaml, 18 members on
# CUDA) with its fit, and the full river scenes with a few outputs for the gallery.
if [ "$mode" = study ]; then
  export SOLVO_CACHE_DIR="$PWD/device-cache"
  timeout 420 "$bin/solvo" sweep data/studies/eq5.yaml --out /tmp/eq5 -j 1 2>&1 | tail -25 | tee "$out/study.txt"
  "$bin/solvo" sweep collect /tmp/eq5 2>&1 | tail -3 | tee -a "$out/study.txt"
  "$bin/solvo" calibrate /tmp/eq5/results.csv --out /tmp/eq5/fit.json 2>&1 | tee -a "$out/study.txt"
  mkdir -p "$out/eq5"
  cp /tmp/eq5/results.* /tmp/eq5/fit.json "$out/eq5/" 2>/dev/null
  for m in /tmp/eq5/*/; do
    n=$(basename "$m"); mkdir -p "$out/eq5/$n"; cp "$m"/*.csv "$m"/*.log "$out/eq5/$n/" 2>/dev/null
  done
  mkdir -p "$out/gallery"
  for s in river_bed river_bed_sediment; do
    timeout 150 "$bin/solvo" run "data/scenes/$s.yaml" --backend cuda --quiet --out "$out/gallery/$s" \
      --set time.output_interval=0.75 >"$out/gallery/$s.log" 2>&1
    echo "== $s: rc $?; $(grep summary "$out/gallery/$s.log" | sed 's/.*summary: //')" | tee -a "$out/study.txt"
  done
  tar -C "$out" -czf "$out/study.tgz" eq5 gallery && rm -rf "$out/eq5" "$out/gallery"
  exit 0
fi
if [ "$mode" = scenes ]; then
  mkdir -p build/cpu/data/meshes && cp .device/meshes/bunny00.off build/cpu/data/meshes/
  export SOLVO_CACHE_DIR="$PWD/device-cache"
  bash bench/sphere_pour.sh .device/bin/solvo cuda 2000 "$out/sphere_pour_cuda.json" | tee "$out/bench.txt"
  bash bench/sphere_pour.sh .device/bin/solvo openmp 100 "$out/sphere_pour_openmp.json" | tee -a "$out/bench.txt"
  bash scripts/figures.sh run .device/bin/solvo cuda "$out/scenes"
  # Many small files do not come back from the device: one archive does.
  tar -C "$out" -czf "$out/scenes.tgz" scenes && rm -rf "$out/scenes"
  exit 0
fi
if [ "$mode" = physics ]; then
  python3 -m pip install -q --no-index --no-deps --no-compile --no-cache-dir --target /tmp/site \
    .whl/*.whl && export PYTHONPATH=/tmp/site
  s=.device/bin/solvo
  $s run data/scenes/hydrostatic.yaml --backend cuda --quiet --out "$out/run"
  echo "== hydrostatic tank, cuda (the scene as the check runs it)"
  python3 tests/apps/check_hydrostatic.py "$out/run" | tee -a "$out/physics.txt"
  rm -rf "$out/run"
  bash scripts/archimedes-study.sh $s cuda "$out/archimedes" | tee -a "$out/physics.txt"
  exit 0
fi
if [ "$mode" = pour ]; then
  mkdir -p "$out/pour"
  for volume in sampled particle; do
    for scene in sphere_pour sphere_pour_fine; do
      echo "== $scene, solid_volume $volume" | tee -a "$out/pour.txt"
      timeout 200 .device/bin/solvo run data/scenes/$scene.yaml --backend cuda --quiet \
        --set 'writers=[]' --set boundary.solid_volume=$volume --out "$out/pour/$scene-$volume" \
        >"$out/pour/$scene-$volume.log" 2>&1
      grep -E "steps to t|error" "$out/pour/$scene-$volume.log" | tee -a "$out/pour.txt"
    done
  done
  tar -C "$out" -czf "$out/pour.tgz" pour && rm -rf "$out/pour"
  exit 0
fi
if [ "$mode" = ab ]; then
  export SOLVO_CACHE_DIR="$PWD/device-cache"
  b=.device/bin
  bash bench/sphere_pour_ab.sh - $b/solvo cuda 2000 "$out/ab" 2>&1 | tail -40
  for t in test_wcsph test_dissolution test_rigid_bodies; do
    echo "== $t [cuda]" | tee -a "$out/tests.txt"
    SOLVO_TEST_BACKEND=cuda timeout 100 $b/$t 2>&1 | tail -3 | tee -a "$out/tests.txt"
  done
  mkdir -p "$out/ens"
  for rep in 1 2; do
    for name in sphere_pour sphere_pour_fine; do
      for v in own fluid; do
        timeout 60 $b/solvo run data/scenes/$name.yaml --backend cuda --quiet --set 'writers=[]' \
          --set phenomena.1.excitation_pass=$v --out "$out/ens/$name-$v-$rep" \
          >"$out/ens/$name-$v-$rep.log" 2>&1
        echo "$name excitation_pass=$v $rep rc $? $(grep -E 'steps to t' "$out/ens/$name-$v-$rep.log" |
          sed 's/.*summary: //')"
      done
    done
  done
  tar -C "$out" -czf "$out/ens.tgz" ens && rm -rf "$out/ens"
  if [ -n "$nsys" ]; then
    kernel_table pour $b/solvo run data/scenes/sphere_pour.yaml --backend cuda --quiet \
      --out "$out/run" --set time.max_steps=2000 --set 'writers=[]'
    rm -rf "$out/run"
  fi
  exit 0
fi
if [ "$mode" = profile ]; then
  s=.device/bin/solvo
  bash bench/sphere_pour.sh $s cuda 2000 "$out/sphere_pour_cuda.json" | tee "$out/bench.txt"
  EXTRA=--profile bash bench/sphere_pour.sh $s cuda 2000 "$out/sphere_pour_cuda_profile.json" | tee -a "$out/bench.txt"
  bash bench/dam_break.sh $s cuda 1000 "$out/dam_break_cuda.json" | tee -a "$out/bench.txt"
  EXTRA=--profile bash bench/dam_break.sh $s cuda 1000 "$out/dam_break_cuda_profile.json" | tee -a "$out/bench.txt"
  for backend in cuda openmp; do
    "$bin/bench_components" --backend $backend --out "$out/bench_components_$backend.json" | tee -a "$out/bench.txt"
  done
  if [ -n "$nsys" ]; then
    for scene in sphere_pour dam_break; do
      kernel_table $scene $s run data/scenes/$scene.yaml --backend cuda --quiet --out "$out/run" \
        --set time.max_steps=1000 --set 'writers=[]'
    done
    kernel_table components "$bin/bench_components" --backend cuda --algorithm union_find \
      --out "$out/components_nsys.json"
    rm -rf "$out/run"
  else
    echo "no nsys here" | tee -a "$out/bench.txt"
  fi
  exit 0
fi
if ! "$bin/test_core_backend" "reorder permutes every column" >"$out/carried.log" 2>&1; then
  cat "$out/carried.log"
  export LD_LIBRARY_PATH=
  echo "carried binaries do not run here; building the header-only configuration"
  cmake -S . -B build/device -G Ninja -DCMAKE_BUILD_TYPE=Release -DSOLVO_WITH_CUDA=ON \
    -DCMAKE_CUDA_ARCHITECTURES=90 -DSOLVO_BUILD_APPS=OFF -DSOLVO_WITH_IO=OFF \
    -DSOLVO_WITH_MESHES=OFF \
    -DSOLVO_CATCH2_INCLUDE_DIR="$PWD/.device/include" \
    -DSOLVO_JSON_INCLUDE_DIR="$PWD/.device/include" >"$out/configure.log" 2>&1 &&
    cmake --build build/device -j 16 >"$out/build.log" 2>&1 || { tail -50 "$out/build.log"; exit 1; }
  mkdir -p build/device/bin
  cp build/device/tests/core/test_core_backend build/device/tests/plugins/test_gravity_box \
    build/device/tests/plugins/test_wcsph build/device/tests/geometry/test_sph_sampler \
    build/device/bench/bench_neighbours build/device/bench/bench_components build/device/bin/
  bin=build/device/bin
fi
status=0
export SOLVO_BUNNY="$PWD/.device/meshes/bunny00.off" SOLVO_CACHE_DIR="$PWD/device-cache"
tests=(test_core_backend test_gravity_box test_wcsph test_sph_sampler)
[ -x "$bin/test_dissolution" ] && tests+=(test_dissolution)
[ -x "$bin/test_rigid_bodies" ] && tests+=(test_rigid_bodies)
[ -x "$bin/test_solid_boundaries" ] && tests+=(test_solid_boundaries)
[ -x "$bin/test_samplers" ] && tests+=(test_samplers)
# Every plugin's short scene against the one-thread reference (needs the scene loader).
[ -x "$bin/test_plugin_scenes" ] && tests+=(test_plugin_scenes) &&
  export SOLVO_TEST_SCENES_DIR="$PWD/tests/plugins/scenes"
for t in "${tests[@]}"; do
  for backend in cuda openmp; do
    echo "== $t [$backend]"
    SOLVO_TEST_BACKEND=$backend "$bin/$t" 2>&1 | tail -3 | tee -a "$out/tests.txt" || status=1
  done
done
"$bin/bench_neighbours" --backend cuda --out "$out/bench_neighbours_cuda.json" | tee "$out/bench.txt"
"$bin/bench_neighbours" --backend openmp --out "$out/bench_neighbours_openmp.json" | tee -a "$out/bench.txt"
for backend in cuda openmp; do
  "$bin/bench_components" --backend $backend --out "$out/bench_components_$backend.json" | tee -a "$out/bench.txt"
done
if [ -x "$bin/bench_rigid_bodies" ]; then
  "$bin/bench_rigid_bodies" --backend cuda --out "$out/bench_rigid_bodies_cuda.json" | tee -a "$out/bench.txt"
fi
# The whole command on the GPU: the default scene with --backend cuda (carried build only).
if [ -x .device/bin/solvo ] && [ "$bin" = .device/bin ]; then
  for backend in cuda openmp; do
    echo "== solvo run bouncing_block --backend $backend"
    .device/bin/solvo run data/scenes/bouncing_block.yaml --backend "$backend" --quiet \
      --out "$out/run-$backend" 2>&1 | tail -2 | tee -a "$out/run.txt"
  done
  rm -rf "$out"/run-*
  # The sph sampler on the bunny, per backend, at 22 000 and 220 000 samples.
  for backend in cuda openmp; do
    for n in 22000 220000; do
      echo "== solvo sample bunny --count $n --backend $backend"
      .device/bin/solvo sample "$SOLVO_BUNNY" --count "$n" --backend "$backend" --no-cache \
        --out "$out/sample-$backend-$n" 2>&1 | grep -E "samples by|rho_min|std|q6" | tee -a "$out/sample.txt"
      rm -f "$out/sample-$backend-$n".{h5,xdmf,pvd} "$out/sample-$backend-$n"_*.vtp
    done
  done
  # The dam break at about 100k and 1M fluid particles on the GPU (bench/dam_break.sh).
  bash bench/dam_break.sh .device/bin/solvo cuda 500 "$out/dam_break_cuda.json" | tee -a "$out/bench.txt"
fi
exit $status
