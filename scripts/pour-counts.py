"""Remaining solid volume of the sphere pour at one time against the sphere's particle count.

usage: /usr/bin/python3 scripts/pour-counts.py OUT.png TIME RUN_FOLDER ...
Each RUN_FOLDER is a run of sphere_pour.yaml with `--set solids.0.count=N` (its log
states the count; scripts/figures.sh counts makes them), read by scripts/dissolution_curve.py.
Plots the fraction left at TIME against the solid's spacing (V / N)^(1/3) and N, prints a line
per run and writes OUT.json.
"""
import json
import re
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

from dissolution_curve import curve

out, when, runs = sys.argv[1], float(sys.argv[2]), sys.argv[3:]
rows = []
for folder in runs:
    log = open(folder.rstrip("/") + ".log").read()
    m = re.search(r"(\d+) particles by '\w+'.*?spacing ([0-9.e-]+) m", log)
    if not m:
        raise SystemExit(f"{folder}.log: no solid particle count and spacing")
    t, v = curve(folder)
    rows.append((int(m.group(1)), float(m.group(2)), float(np.interp(when, t, v))))
rows.sort()
for n, d, f in rows:
    print(f"{n:6d} particles, spacing {1e3 * d:.2f} mm: {100 * f:.1f} % left at t = {when} s")
fig, ax = plt.subplots(figsize=(6, 4))
ax.plot([1e3 * d for _, d, _ in rows], [100 * f for *_, f in rows], "o-")
for n, d, f in rows:
    ax.annotate(str(n), (1e3 * d, 100 * f), textcoords="offset points", xytext=(4, 4), fontsize=8)
ax.set_xlabel("solid spacing (V / N)^(1/3) (mm)")
ax.set_ylabel(f"remaining solid volume at t = {when} s (%)")
ax.invert_xaxis()
fig.tight_layout()
fig.savefig(out, dpi=120)
with open(out.rsplit(".", 1)[0] + ".json", "w") as f:
    json.dump({"time": when, "runs": [{"count": n, "spacing": d, "fraction": f} for n, d, f in rows]},
              f, indent=1)
print(f"wrote {out}")
