#!/usr/bin/env bash
# periodic.sh [SOLVO] [BACKEND] [STEPS] [OUT.json]: the cost of periodic boundaries. The same
# 99 225 fluid particles (bench/scenes/channel_100k.yaml, wcsph with the morris viscosity)
# stepped in a closed box and in a channel periodic along x and z, no output; steps/s and the
# split by stage of both, as JSON. The periodic channel has no side walls (fewer boundary
# particles); its fluid passes (density, forces) carry the cost of the wrapped stencil.
# Then the same pair with the water inset 4.8 cm from the sides of a 0.6 x 0.4 x 0.6 m box
# (the same 99 225 particles): there no water is near a side wall or the seam, so the two
# find the same neighbours and differ only by the periodic grid's own work. The inset pair has
# a lid (open_top false): the four collapsing faces splash up and, past about 1 800 steps,
# would throw a particle out of the open box's domain.
# EXTRA="--set fluid.neighbour_skin=0.05" adds options to every run.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
solvo=${1:-$here/../build/cpu/apps/solvo/solvo}
backend=${2:-openmp}
steps=${3:-50}
json=${4:-periodic_$backend.json}
work=$(mktemp -d)
inset=(--set boundary.box_max=[0.6,0.4,0.6] --set fluid.block_min=[0.048,0,0.048]
  --set fluid.block_max=[0.552,0.2,0.552] --set boundary.open_top=false)
for p in closed xz closed_inset xz_inset; do
  axes=$([ "${p%_inset}" = closed ] && echo '""' || echo xz)
  extra=()
  [ "$p" != "${p%_inset}" ] && extra=("${inset[@]}")
  "$solvo" run "$here/scenes/channel_100k.yaml" --backend "$backend" --quiet --out "$work/out_$p" \
    --set "time.max_steps=$steps" --set 'writers=[]' --set "boundary.periodic=$axes" "${extra[@]}" ${EXTRA:-} \
    >"$work/channel_$p.log" 2>&1 || { cat "$work/channel_$p.log"; exit 1; }
done
python3 "$here/scene_rate.py" "$backend" "$work/channel_closed.log" "$work/channel_xz.log" \
  "$work/channel_closed_inset.log" "$work/channel_xz_inset.log" --out "$json" \
  --benchmark periodic-channel --command "EXTRA=\"${EXTRA:-}\" bash bench/periodic.sh $*"
rm -rf "$work"
