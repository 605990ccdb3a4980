#!/usr/bin/env bash
# dam_break.sh [SOLVO] [BACKEND] [STEPS] [OUT.json]: steps per second of the dam break
# (wcsph + akinci2012, no output) at about 100k and 1M fluid particles, with the time
# split by stage, as JSON. The water column of data/scenes/dam_break.yaml is refined:
# spacing 0.0108 m gives 101 611 fluid particles, 0.00504 m about 1.0M.
# The tank is left open (the scene itself has a lid), as in every figure in bench/results; the
# benchmark's steps end before the front reaches the far wall.
# SIZES="0.0108" runs one size; EXTRA="--set fluid.grid_cells_per_radius=1" adds options.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
solvo=${1:-$here/../build/cpu/apps/solvo/solvo}
backend=${2:-openmp}
steps=${3:-20}
json=${4:-dam_break_$backend.json}
work=$(mktemp -d)
logs=()
sizes=${SIZES:-0.0108 0.00504}
for d in $sizes; do
  "$solvo" run "$here/../data/scenes/dam_break.yaml" --backend "$backend" --quiet --out "$work/out" \
    --set "fluid.spacing=$d" --set "time.max_steps=$steps" --set 'writers=[]' \
    --set boundary.open_top=true ${EXTRA:-} \
    >"$work/dam_break_$d.log" 2>&1 ||
    { cat "$work/dam_break_$d.log"; exit 1; }
  logs+=("$work/dam_break_$d.log")
done
python3 "$here/scene_rate.py" "$backend" "${logs[@]}" --out "$json" \
  --benchmark dam-break --command "EXTRA=\"${EXTRA:-}\" bash bench/dam_break.sh $*"
rm -rf "$work"
