#!/usr/bin/env bash
# sphere_pour.sh [SOLVO] [BACKEND] [STEPS] [OUT.json]: steps per second of the paper's sphere
# pour (data/scenes/sphere_pour.yaml: about 100k fluid, a sphere of 8 538 solid particles,
# wcsph + akinci2012 + akinci2013 + dissolution, no output), with the time split by stage.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
solvo=${1:-$here/../build/cpu/apps/solvo/solvo}
backend=${2:-openmp}
steps=${3:-20}
json=${4:-sphere_pour_$backend.json}
work=$(mktemp -d)
"$solvo" run "$here/../data/scenes/sphere_pour.yaml" --backend "$backend" --quiet --out "$work/out" \
  --set "time.max_steps=$steps" --set 'writers=[]' ${EXTRA:-} >"$work/sphere_pour.log" 2>&1 ||
  { cat "$work/sphere_pour.log"; exit 1; }
python3 "$here/scene_rate.py" "$backend" "$work/sphere_pour.log" --out "$json" \
  --benchmark sphere-pour --command "EXTRA=\"${EXTRA:-}\" bash bench/sphere_pour.sh $*"
rm -rf "$work"
