#!/usr/bin/env bash
# periodic.sh [SOLVO] [BACKEND] [STEPS] [OUT.json]: the cost of periodic boundaries. The same
# 99 225 fluid particles (bench/scenes/channel_100k.yaml, wcsph with the morris viscosity)
# stepped in a closed box and in a channel periodic along x and z, no output; steps/s and the
# split by stage of both, as JSON. The periodic channel has no side walls (fewer boundary
# particles); its fluid passes (density, forces) carry the cost of the wrapped stencil.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
solvo=${1:-$here/../build/cpu/apps/solvo/solvo}
backend=${2:-openmp}
steps=${3:-50}
json=${4:-periodic_$backend.json}
work=$(mktemp -d)
for p in closed xz; do
  axes=$([ "$p" = closed ] && echo '""' || echo "$p")
  "$solvo" run "$here/scenes/channel_100k.yaml" --backend "$backend" --quiet --out "$work/out_$p" \
    --set "time.max_steps=$steps" --set 'writers=[]' --set "boundary.periodic=$axes" \
    >"$work/channel_$p.log" 2>&1 || { cat "$work/channel_$p.log"; exit 1; }
done
python3 "$here/scene_rate.py" "$backend" "$work/channel_closed.log" "$work/channel_xz.log" --out "$json" \
  --benchmark periodic-channel --command "bash bench/periodic.sh $*"
rm -rf "$work"
