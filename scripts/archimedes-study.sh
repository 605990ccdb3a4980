#!/usr/bin/env bash
# The Archimedes check's convergence: the floating cube (archimedes_floating.yaml, density
# ratio 0.5) at fluid spacings d from 1 cm down to 2.7 mm, the cube sampled at d / 2 so that
# its lattice tiles the 8 cm exactly (16 to 60 layers), for each solid volume model.
# Prints one line per run: the submerged volume fraction averaged over the last 0.5 s of
# 4 s (scripts/archimedes.py) against Archimedes' value, the body's mass (its volume masses)
# over rho0 V, read from the same run.
#   [VOLUMES="particle sampled"] [RUN_TIMEOUT=300] bash scripts/archimedes-study.sh SOLVO BACKEND OUT [SPACINGS...]
# A run at 2.7 mm has a million particles: for the GPU (scripts/device-run.sh physics).
set -uo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
solvo=$1 backend=$2 out=$3
shift 3
spacings=("$@")
[ ${#spacings[@]} -gt 0 ] || spacings=(0.01 0.008 0.005333333333 0.004 0.002666666667)
py=python3  # the first with h5py and numpy
for p in python3 /usr/bin/python3; do $p -c "import h5py, numpy" 2>/dev/null && { py=$p; break; }; done
mkdir -p "$out"
for volume in ${VOLUMES:-particle sampled}; do
  for d in "${spacings[@]}"; do
    s=$($py -c "print($d / 2)")
    run="$out/run"
    timeout "${RUN_TIMEOUT:-300}" "$solvo" run "$root/data/scenes/archimedes_floating.yaml" --backend "$backend" \
      --quiet --out "$run" --set time.end=4 --set time.output_interval=0.1 \
      --set fluid.spacing="$d" --set solids.0.spacing="$s" --set boundary.solid_volume=$volume \
      --set 'writers=[{plugin: hdf5, fields: "phase,volume_mass"}]' >"$out/log.txt" 2>&1
    rc=$?
    summary=$(grep -E "steps to t" "$out/log.txt" | sed 's/.*info: //')
    result=$($py "$root/scripts/archimedes.py" "$run" 0.08 "$d" | tail -2 | tr '\n' ' ')
    echo "solid_volume $volume, d = $d m (rc $rc): $result| $summary"
    rm -rf "$run"
  done
done
