#!/usr/bin/env bash
# erosion_cost.sh [SOLVO] [OUT.json]: what erosion adds to the time step. Runs the reduced
# coastal arch (data/scenes/coastal_arch_ci.yaml, 9 206 particles; SCENE=river: the river
# bed, data/scenes/river_bed.yaml, 88 502 particles) for STEPS steps (default 1000) without
# erosion (bench/scenes/coastal_arch_no_erosion.yaml or river_bed_no_erosion.yaml: no
# dissolution, no strata), with
# dissolution summing Eq. 2 in its own pass (excitation_pass: own, the OpenMP default) and
# in the fluid's force pass (excitation_pass: fluid), REPS times each (default 3) on THREADS
# threads (default 1) of BACKEND (default openmp), then once each with --profile for the split
# by plugin; steps/s per run through scene_rate.py, and the best of each case against the
# baseline's best.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
solvo=${1:-$here/../build/cpu/apps/solvo/solvo}
json=${2:-erosion_cost.json}
reps=${REPS:-3}
threads=${THREADS:-1}
work=$(mktemp -d)
backend=${BACKEND:-openmp}
steps=${STEPS:-1000}
common=(--quiet --backend "$backend" --set "time.max_steps=$steps" --set time.end=100 --set 'writers=[]')
[ "$backend" = openmp ] && common+=(--threads "$threads")
if [ "${SCENE:-arch}" = river ]; then
  arch=$here/../data/scenes/river_bed.yaml
  baseline=$here/scenes/river_bed_no_erosion.yaml
else
  arch=$here/../data/scenes/coastal_arch_ci.yaml
  baseline=$here/scenes/coastal_arch_no_erosion.yaml
fi
run() {  # NAME SCENE [ARGS...]
  local name=$1 scene=$2
  shift 2
  "$solvo" run "$scene" --out "$work/out" "${common[@]}" "$@" >"$work/$name.log" 2>&1 ||
    { cat "$work/$name.log"; exit 1; }
}
logs=()
for r in $(seq "$reps"); do
  run "none_$r" "$baseline"
  run "own_$r" "$arch" --set phenomena.1.excitation_pass=own
  run "fluid_$r" "$arch" --set phenomena.1.excitation_pass=fluid
  logs+=("$work/none_$r.log" "$work/own_$r.log" "$work/fluid_$r.log")
done
run none_profile "$baseline" --profile
run own_profile "$arch" --set phenomena.1.excitation_pass=own --profile
run fluid_profile "$arch" --set phenomena.1.excitation_pass=fluid --profile
logs+=("$work/none_profile.log" "$work/own_profile.log" "$work/fluid_profile.log")
python3 "$here/scene_rate.py" "$backend" "${logs[@]}" --out "$json" --benchmark erosion-cost \
  --command "SCENE=${SCENE:-arch} BACKEND=$backend STEPS=$steps REPS=$reps THREADS=$threads bash bench/erosion_cost.sh $*"
python3 - "$work" "$reps" "$json" "$(uptime)" "$(basename "$arch" .yaml)" <<'PY'
import json, re, sys
work, reps, path, load, scene = sys.argv[1], int(sys.argv[2]), sys.argv[3], sys.argv[4], sys.argv[5]
def ms(name):
    log = open(f"{work}/{name}.log").read()
    steps, wall = re.search(r"summary: (\d+) steps .* in ([0-9.]+) s wall", log).groups()
    return 1e3 * float(wall) / int(steps)
best = {c: min(ms(f"{c}_{r}") for r in range(1, reps + 1)) for c in ("none", "own", "fluid")}
res = json.load(open(path))
res["cases"] = ["none", "own", "fluid"] * reps + ["none --profile", "own --profile",
                                                   "fluid --profile"]
res["best_ms_per_step"] = best
lines = []
for c in ("own", "fluid"):
    res[f"added_{c}"] = best[c] / best["none"] - 1
    lines.append(f"excitation_pass {c}: {best[c]:.3f} ms/step against {best['none']:.3f} "
                 f"without erosion: +{100 * res[f'added_{c}']:.1f} % (best of {reps})")
    print("erosion, " + lines[-1])
res["summary"] = f"{scene}, {res['runs'][0]['steps']} steps; " + "; ".join(lines)
res["load"] = load.strip()
json.dump(res, open(path, "w"), indent=1)
for c in ("none", "own", "fluid"):
    print(f"--- {c}, --profile:")
    for line in open(f"{work}/{c}_profile.log"):
        if "ms/step" in line and "%" in line:
            print("   ", line.split("info: ", 1)[-1].rstrip())
PY
rm -rf "$work"
