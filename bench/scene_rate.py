#!/usr/bin/env python3
"""scene_rate.py LABEL LOG [LOG...] --out OUT.json: steps per second of `solvo run` logs.

Reads each log's particle counts, summary and "time by stage" lines (as printed by
`solvo run`), and with `solvo run --profile` the time of each plugin's work, and writes one JSON record per log: steps/s, ms per step, the split by stage,
simulated seconds per wall-clock second. The benchmark scripts (dam_break.sh,
sphere_pour.sh) run the scenes; this turns their logs into figures.

The JSON is one object stamped as bench/results/ wants it (scripts/bench-index.py): benchmark
(--benchmark, default the first log's scene name), machine (--machine, else $SOLVO_MACHINE,
else "unknown"), date (today, UTC), commit (--commit, else $SOLVO_COMMIT, else `git rev-parse
--short HEAD` of this checkout, else "unknown"), command (--command, else this script's
arguments), a one-line summary and the records under "runs".
"""
import argparse
import datetime
import json
import os
import re
import subprocess
import sys

ap = argparse.ArgumentParser()
ap.add_argument("backend")
ap.add_argument("logs", nargs="+")
ap.add_argument("--out", required=True)
ap.add_argument("--benchmark")
ap.add_argument("--machine", default=os.environ.get("SOLVO_MACHINE", "unknown"))
ap.add_argument("--commit", default=os.environ.get("SOLVO_COMMIT"))
ap.add_argument("--command")
a = ap.parse_args()
if not a.commit:
    try:
        a.commit = subprocess.run(["git", "-C", os.path.dirname(os.path.abspath(__file__)), "rev-parse", "--short",
                                   "HEAD"], capture_output=True, text=True, check=True).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        a.commit = "unknown"
results = []
for path in a.logs:
    log = open(path).read()
    m = re.search(r"summary: (\d+) steps to t = ([0-9.e-]+) s in ([0-9.]+) s wall", log)
    if not m:
        raise SystemExit(f"{path}: no summary line (did the run fail?)")
    steps, t, wall = int(m[1]), float(m[2]), float(m[3])
    counts = {name: int(n) for n, name in
              re.findall(r"(\d+) (fluid|boundary|solid|bubble)", log.split(" particles (")[1].split(")")[0])}
    stage_line = log.split("time by stage:")[1].split("\n")[0]
    split = {k: float(v) for k, v in re.findall(r"(\w+) ([0-9.]+) s \(", stage_line)}
    # `solvo run --profile`: each plugin's work, synchronised.
    work = {w: float(ms) for ms, w in
            re.findall(r"info:\s+([0-9.]+) ms/step\s+[0-9.]+ %\s+(.+) \(\d+ calls\)", log)}
    r = {"backend": a.backend, "log": path.rsplit("/", 1)[-1], "particles": counts,
         "steps": steps, "wall_s": wall, "steps_per_s": steps / wall, "ms_per_step": 1000 * wall / steps,
         "simulated_s_per_wall_s": t / wall,
         "ms_per_step_by_stage": {k: 1000 * v / steps for k, v in split.items()}}
    mem = re.search(r"memory: peak ([0-9.]+) MB on the \w+ backend, ([0-9]+) bytes per particle", log)
    if mem:
        r["peak_memory_mb"] = float(mem[1])
        r["bytes_per_particle"] = int(mem[2])
        r["bytes_per_fluid_particle"] = round(1e6 * float(mem[1]) / max(counts.get("fluid", 1), 1))
    if work:
        r["profiled"] = True
        r["ms_per_step_by_work"] = work
    results.append(r)
    stages = ", ".join(f"{k} {v:.2f}" for k, v in r["ms_per_step_by_stage"].items() if v > 0)
    what = ", ".join(f"{n} {k}" for k, n in counts.items())
    memory = f", {r['bytes_per_particle']} bytes per particle" if mem else ""
    print(f"{a.backend}: {what}: {r['steps_per_s']:8.1f} steps/s, {r['ms_per_step']:8.2f} ms/step "
          f"({stages} ms), {r['simulated_s_per_wall_s']:.4f} sim s per wall s{memory}")
summary = "; ".join(f"{r['particles'].get('fluid', 0)} fluid: {r['steps_per_s']:.0f} steps/s ({r['ms_per_step']:.3g} ms/step)"
                    for r in results)
stamped = {"benchmark": a.benchmark or results[0]["log"].split(".")[0],
           "machine": a.machine, "date": datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d"),
           "commit": a.commit, "command": a.command or " ".join(sys.argv), "summary": summary, "runs": results}
with open(a.out, "w") as f:
    json.dump(stamped, f, indent=1)
    f.write("\n")
print("wrote", a.out)
