"""Resolution independence over repeated runs: the remaining solid volume of a coarse and a
fine sampling, each run several times, and how far apart they are against how far runs of
one sampling scatter.

usage: /usr/bin/python3 scripts/resolution-ensemble.py OUT.png COARSE_RUN,... FINE_RUN,...
Each RUN is a run folder, read by scripts/dissolution_curve.py (its dissolution.csv, or
particles.h5; FOLDER:NAME picks the solid NAME).
GPU runs are not repeatable: atomics order the particles within a grid cell differently in
every run, the sums round differently, and the splash that dissolves the solid is chaotic.
So one pair of runs measures the resolution difference plus that scatter. Prints, in % of
the solid's volume: the largest difference of every coarse-fine pair, the scatter within
each sampling (largest spread between its runs at one time), and the largest difference
between the two samplings' mean curves; writes OUT.png and OUT.json.
"""
import json
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

from dissolution_curve import curve


out = sys.argv[1]
sets = [sys.argv[2].split(","), sys.argv[3].split(",")]
curves = [[curve(f) for f in s] for s in sets]
t = curves[0][0][0]
for group in curves:
    for time, _ in group:
        if len(time) != len(t) or not np.allclose(time, t):
            raise SystemExit("runs have different output times")
frac = [np.array([c[1] for c in group]) for group in curves]
pairs = [float(np.abs(a - b).max()) for a in frac[0] for b in frac[1]]
spread = [float((f.max(axis=0) - f.min(axis=0)).max()) for f in frac]
means = [f.mean(axis=0) for f in frac]
mean_diff = float(np.abs(means[0] - means[1]).max())
at = float(t[np.argmax(np.abs(means[0] - means[1]))])
result = {
    "pairs_max_difference": pairs,
    "spread_within": {"coarse": spread[0], "fine": spread[1]},
    "mean_curves_max_difference": mean_diff,
    "mean_curves_max_difference_at_s": at,
    "left_at_end": {"coarse": [float(v) for v in frac[0][:, -1]],
                    "fine": [float(v) for v in frac[1][:, -1]]},
}
print(f"{len(pairs)} coarse-fine pairs: largest difference "
      f"{100 * min(pairs):.1f} to {100 * max(pairs):.1f} % (median {100 * np.median(pairs):.1f} %)")
print(f"scatter within one sampling: coarse {100 * spread[0]:.1f} %, fine {100 * spread[1]:.1f} %")
print(f"mean curves: largest difference {100 * mean_diff:.1f} % at t = {at:.2f} s; left at the "
      f"end {100 * means[0][-1]:.1f} % and {100 * means[1][-1]:.1f} %")
fig, ax = plt.subplots(figsize=(6, 4))
for f, colour, label in zip(frac, ("C0", "C1"), ("coarse", "fine")):
    for k, run in enumerate(f):
        ax.plot(t, 100 * run, color=colour, lw=0.7, alpha=0.5)
    ax.plot(t, 100 * f.mean(axis=0), color=colour, lw=2, label=f"{label}: mean of {len(f)} runs")
ax.set_xlabel("time (s)")
ax.set_ylabel("solid volume left (%)")
ax.set_title(f"mean curves {100 * mean_diff:.1f} % apart at most; runs scatter "
             f"{100 * max(spread):.1f} %", fontsize=9)
ax.legend()
ax.grid(alpha=0.3)
fig.tight_layout()
fig.savefig(out, dpi=120)
with open(out.rsplit(".", 1)[0] + ".json", "w") as f:
    json.dump(result, f, indent=2)
