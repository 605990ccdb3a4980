#!/usr/bin/env bash
# Runs the validation scenes and regenerates the plots of docs/validation.md:
# the hydrostatic tank (2 s) and the Martin & Moyce dam break at a/10 and a/16.
# About 3 minutes on 2 cores. Usage: bash scripts/validate.sh [SOLVO] [WORK_DIR]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
solvo=${1:-$root/build/cpu/apps/solvo/solvo}
work=${2:-$root/out/validation}
mkdir -p "$work"
# Outputs every 4 ms, a tenth of the tank's acoustic period (about 4 H / c = 0.04 s): the
# pressure rings, and outputs far apart sample the ringing, not its mean (at 0.1 s they
# read 70 % high). Only the columns the plots need.
"$solvo" run "$root/data/scenes/hydrostatic.yaml" --out "$work/hydrostatic" --quiet \
  --set time.end=2 --set time.output_interval=0.004 \
  --set 'writers=[{plugin: hdf5, fields: "phase, pressure, velocity, mass, boundary_force"}]'
"$solvo" run "$root/data/scenes/martin_moyce.yaml" --out "$work/mm10" --quiet
"$solvo" run "$root/data/scenes/martin_moyce.yaml" --out "$work/mm16" --quiet --set fluid.spacing=0.003572
for run in mm10 mm16; do
  echo "== Martin & Moyce, $run"
  /usr/bin/python3 "$root/scripts/validate-martin-moyce.py" "$work/$run" 0.05715 \
    "$root/../shared/validation/martin_moyce_1952_surge_front.csv"
done
/usr/bin/python3 "$root/scripts/validation-plots.py" "$work/hydrostatic" "$work/mm10,$work/mm16" \
  "$root/docs/figures"
