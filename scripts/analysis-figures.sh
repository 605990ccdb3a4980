#!/usr/bin/env bash
# The pictures of docs/analysis.md: runs the reduced sphere pour (1 s) and the Martin & Moyce
# dam break (a/10), then renders each solvo ParaView filter's result headless.
# About 8 minutes on one CPU thread. Usage: bash scripts/analysis-figures.sh [SOLVO] [WORK_DIR]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
solvo=${1:-$root/build/cpu/apps/solvo/solvo}
work=${2:-$root/out/analysis}
mkdir -p "$work"
"$solvo" run "$root/data/scenes/sphere_pour_small_coarse.yaml" --out "$work/pour" --quiet \
  --threads 1 --set time.output_interval=0.05
"$solvo" run "$root/data/scenes/martin_moyce.yaml" --out "$work/mm10" --quiet --threads 1
xvfb-run -a "$root/scripts/pvpython" "$root/scripts/analysis-figures.py" "$work/pour" "$work/mm10" \
  "$root/docs/figures"
