#!/usr/bin/env bash
# Samples the Stanford bunny with every sampler (22 000 samples), renders the samples with
# ParaView and regenerates the figures and the metrics table of docs/sampling.md.
# About 30 s on 2 cores. Usage: bash scripts/sampling-report.sh [SOLVO] [WORK_DIR]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
solvo=${1:-$root/build/cpu/apps/solvo/solvo}
work=${2:-$root/out/sampling}
bunny=$root/build/cpu/data/meshes/bunny00.off
mkdir -p "$work"
for s in grid random poisson sph; do
  "$solvo" sample "$bunny" --sampler "$s" --count 22000 --out "$work/$s" --no-cache
done
xvfb-run -a "$root/scripts/pvpython" "$root/scripts/render-samples.py" "$root/docs/figures/sampling_bunny.png" \
  "$work/grid.pvd" "$work/random.pvd" "$work/poisson.pvd" "$work/sph.pvd"
/usr/bin/python3 "$root/scripts/sampling-plots.py" "$root/docs/figures" \
  "$work/grid.json" "$work/random.json" "$work/poisson.json" "$work/sph.json"
