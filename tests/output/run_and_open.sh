#!/usr/bin/env bash
# run_and_open.sh SOLVO OUT_DIR: runs the small scene, then opens its outputs with ParaView
# (pvpython) and with h5py, as users would.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
solvo=$1 out=$2
rm -rf "$out"
"$solvo" run "$here/small_scene.yaml" --out "$out" --quiet
"$root/scripts/pvpython" "$here/open_in_paraview.py" "$out" 5 441 0.2 0.1 0.5 0.1
/usr/bin/python3 "$here/read_with_h5py.py" "$out" 5 441 0.2
