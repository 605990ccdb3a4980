#!/usr/bin/env bash
# sphere_pour_ab.sh BASE NEW [BACKEND] [STEPS] [OUT]: the sphere pour benchmark
# (bench/sphere_pour.sh) with two solvo builds, interleaved so that both meet the same machine:
# BASE, NEW, NEW with Eq. 2 in the dissolution's own pass (excitation_pass=own; on CUDA the
# default sums it in the fluid's force pass), NEW with surface tension in akinci2013's own pass
# (in_fluid_pass=false), NEW without the neighbour list (fluid.neighbour_list=0), NEW with all
# three, twice, then NEW and NEW with Eq. 2's own pass with --profile. One line per run in
# OUT/ab.txt and one JSON each (default OUT: ./sphere_pour_ab).
# BASE may be a wrapper script that sets LD_LIBRARY_PATH for its own libsolvo.so, or `-` for
# none: NEW with all three then comes nearest to an older build (the normals summed in the
# fluid's force pass stay there).
set -uo pipefail
here=$(cd "$(dirname "$0")" && pwd)
base=$1 new=$2 backend=${3:-cuda} steps=${4:-2000} out=${5:-sphere_pour_ab}
mkdir -p "$out"
run() {
  local solvo=$1 tag=$2
  shift 2
  EXTRA="$*" bash "$here/sphere_pour.sh" "$solvo" "$backend" "$steps" "$out/$tag.json" 2>&1 |
    grep -v '^wrote' | sed "s/^/$tag: /" | tee -a "$out/ab.txt"
}
for r in 1 2; do
  [ "$base" != - ] && run "$base" base_$r
  run "$new" new_$r
  run "$new" new_own_excitation_$r --set phenomena.1.excitation_pass=own
  run "$new" new_own_pass_$r --set phenomena.0.in_fluid_pass=false
  run "$new" new_nolist_$r --set fluid.neighbour_list=0
  run "$new" new_all_three_$r --set fluid.neighbour_list=0 --set phenomena.0.in_fluid_pass=false \
    --set phenomena.1.excitation_pass=own
done
run "$new" new_profile --profile
run "$new" new_own_excitation_profile --profile --set phenomena.1.excitation_pass=own
