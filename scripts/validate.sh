#!/usr/bin/env bash
# Runs the validation scenes and regenerates the plots of docs/validation.md:
# the hydrostatic tank (2 s) and the Martin & Moyce dam break at a/10, a/16 and a/24.
# About 4 minutes on 2 cores. Usage: bash scripts/validate.sh [SOLVO] [WORK_DIR]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
solvo=${1:-$root/build/cpu/apps/solvo/solvo}
work=${2:-$root/out/validation}
mkdir -p "$work"
# The scene is set up as the check runs it (2 s, outputs every 4 ms; see its header).
"$solvo" run "$root/data/scenes/hydrostatic.yaml" --out "$work/hydrostatic" --quiet
"$solvo" run "$root/data/scenes/martin_moyce.yaml" --out "$work/mm10" --quiet
"$solvo" run "$root/data/scenes/martin_moyce.yaml" --out "$work/mm16" --quiet --set fluid.spacing=0.003572
"$solvo" run "$root/data/scenes/martin_moyce.yaml" --out "$work/mm24" --quiet --set fluid.spacing=0.0023813
for run in mm10 mm16 mm24; do
  echo "== Martin & Moyce, $run"
  /usr/bin/python3 "$root/scripts/validate-martin-moyce.py" "$work/$run" 0.05715 \
    "$root/data/validation/martin_moyce_1952_surge_front.csv"
done
/usr/bin/python3 "$root/scripts/validation-plots.py" "$work/hydrostatic" "$work/mm10,$work/mm16,$work/mm24" \
  "$root/docs/figures"
