#!/usr/bin/env bash
# output_cost.sh [SOLVO] [OUT.json]: the cost of writing output. Runs the 97k-particle scene
# (1000 steps, an output every 100 steps, 11 outputs) with hdf5 only and with vtk only, and
# reads the output stage's share of the run from solvo's "time by stage" summary.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
solvo=${1:-$here/../build/cpu/apps/solvo/solvo}
json=${2:-output_cost.json}
work=$(mktemp -d)
for w in hdf5 vtk; do
  "$solvo" run "$here/scenes/output_cost.yaml" --out "$work/$w" --quiet \
    --set "writers=[{plugin: $w}]" >"$work/$w.log" 2>&1
done
python3 - "$work" "$json" <<'PY'
import json, re, sys
work, path = sys.argv[1], sys.argv[2]
res = {"particles": 97336, "steps": 1000, "outputs": 11}
for w in ("hdf5", "vtk"):
    log = open(f"{work}/{w}.log").read()
    wall = float(re.search(r" in ([0-9.]+) s wall", log).group(1))
    out_s = float(re.search(r"output ([0-9.]+) s", log).group(1))
    physics = wall - out_s
    res[w] = {"run_s": wall, "output_s": out_s, "ms_per_output": 1000 * out_s / 11,
              "share_of_this_run": out_s / wall,
              "share_at_60ms_per_step": out_s / (out_s + 1000 * 0.060)}
    print(f"{w:5s}: {1000 * out_s / 11:6.2f} ms per output of 97k particles; "
          f"{100 * out_s / wall:5.1f} % of this run (gravity_box, {physics / 1000 * 1e3:.2f} ms/step); "
          f"{100 * res[w]['share_at_60ms_per_step']:.2f} % of a run at 60 ms/step (SPH at 100k)")
json.dump(res, open(path, "w"), indent=2)
print("wrote", path)
PY
rm -rf "$work"
