#!/usr/bin/env bash
# dam_break.sh [SOLVO] [BACKEND] [STEPS] [OUT.json]: steps per second of the dam break
# (wcsph + akinci2012, no output) at about 100k and 1M fluid particles, with the time
# split by stage, as JSON. The water column of data/scenes/dam_break.yaml is refined:
# spacing 0.0108 m gives 101 611 fluid particles, 0.00504 m about 1.0M.
# SIZES="0.0108" runs one size; EXTRA="--set fluid.grid_cells_per_radius=1" adds options.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
solvo=${1:-$here/../build/cpu/apps/solvo/solvo}
backend=${2:-openmp}
steps=${3:-20}
json=${4:-dam_break_$backend.json}
sizes=${SIZES:-"0.0108 0.00504"}
work=$(mktemp -d)
for d in $sizes; do
  "$solvo" run "$here/../data/scenes/dam_break.yaml" --backend "$backend" --quiet --out "$work/out" \
    --set "fluid.spacing=$d" --set "time.max_steps=$steps" --set 'writers=[]' ${EXTRA:-} \
    >"$work/$d.log" 2>&1 ||
    { cat "$work/$d.log"; exit 1; }
  grep -E "summary|time by stage" "$work/$d.log"
done
python3 - "$work" "$json" "$backend" $sizes <<'PY'
import json, re, sys
work, path, backend, sizes = sys.argv[1], sys.argv[2], sys.argv[3], sys.argv[4:]
results = []
for d in sizes:
    log = open(f"{work}/{d}.log").read()
    m = re.search(r"summary: (\d+) steps to t = ([0-9.e-]+) s in ([0-9.]+) s wall \((\d+) steps/s\), (\d+) particles", log)
    steps, t, wall, rate, particles = int(m[1]), float(m[2]), float(m[3]), int(m[4]), int(m[5])
    split = {k: float(v) for k, v in re.findall(r"(\w+) ([0-9.]+) s \(", log.split("time by stage:")[1])}
    fluid = round((0.4 / float(d)) ** 2 * (0.8 / float(d)))
    r = {"backend": backend, "spacing_m": float(d), "fluid_particles": fluid, "all_particles": particles,
         "steps": steps, "wall_s": wall, "steps_per_s": steps / wall, "ms_per_step": 1000 * wall / steps,
         "simulated_s_per_wall_s": t / wall, "ms_per_step_by_stage": {k: 1000 * v / steps for k, v in split.items()}}
    results.append(r)
    stages = ", ".join(f"{k} {v:.2f}" for k, v in r["ms_per_step_by_stage"].items() if v > 0)
    print(f"{backend}: {fluid:8d} fluid ({particles} in all): {r['steps_per_s']:8.1f} steps/s, "
          f"{r['ms_per_step']:8.2f} ms/step ({stages} ms), {r['simulated_s_per_wall_s']:.4f} sim s per wall s")
json.dump(results, open(path, "w"), indent=2)
print("wrote", path)
PY
rm -rf "$work"
