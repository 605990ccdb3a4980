#!/usr/bin/env bash
# erosion.sh [SOLVO] [BACKEND] [STEPS] [OUT.json] [SCENE]: the cost of erosion. SCENE
# (default data/scenes/river_bed.yaml) stepped as it is and with its dissolution entries
# taken out of `phenomena` (the same fluid, terrain and forcing), no output; steps/s and the
# split by stage of both, as JSON (#24's goal: erosion adds at most 10 % to the step).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
solvo=${1:-$here/../build/cpu/apps/solvo/solvo}
backend=${2:-openmp}
steps=${3:-50}
json=${4:-erosion_$backend.json}
scene=${5:-$here/../data/scenes/river_bed.yaml}
work=$(mktemp -d)
without=$(python3 -c '
import json, sys, yaml
s = yaml.safe_load(open(sys.argv[1]))
print(json.dumps([p for p in s.get("phenomena", []) if p.get("plugin") != "dissolution"]))' "$scene")
"$solvo" run "$scene" --backend "$backend" --quiet --out "$work/with" \
  --set "time.max_steps=$steps" --set 'writers=[]' >"$work/erosion.log" 2>&1 ||
  { cat "$work/erosion.log"; exit 1; }
"$solvo" run "$scene" --backend "$backend" --quiet --out "$work/without" \
  --set "time.max_steps=$steps" --set 'writers=[]' --set "phenomena=$without" \
  >"$work/no_erosion.log" 2>&1 || { cat "$work/no_erosion.log"; exit 1; }
python3 "$here/scene_rate.py" "$backend" "$work/no_erosion.log" "$work/erosion.log" --out "$json" \
  --benchmark erosion-overhead --command "bash bench/erosion.sh $*"
rm -rf "$work"
