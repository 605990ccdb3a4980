"""Remaining solid volume against time from runs' particles.h5, plotted together, and the
largest difference between the first run and each other one (in % of the initial volume).

usage: /usr/bin/python3 scripts/dissolution-curves.py OUT.png LABEL=RUN_FOLDER [LABEL=RUN_FOLDER ...]
Each solid particle stands for V / N of its solid, so the remaining volume fraction is the
fraction of its particles still solid. A run folder's dissolution.csv (the dissolution
plugin's log, written even without writers) is read when present, else particles.h5; the
first solid of the scene is plotted (LABEL=FOLDER:NAME picks the solid NAME).
Prints one line per run and writes OUT.json beside the plot.
"""
import json
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

from dissolution_curve import curve


out, runs = sys.argv[1], [a.split("=", 1) for a in sys.argv[2:]]
curves = [(label, *curve(folder)) for label, folder in runs]
fig, ax = plt.subplots(figsize=(7, 4))
for label, t, v in curves:
    ax.plot(t, 100 * v, label=label)
ax.set_xlabel("t (s)")
ax.set_ylabel("remaining solid volume (%)")
ax.legend()
fig.tight_layout()
fig.savefig(out, dpi=120)
summary = {"runs": {}}
base_label, base_t, base_v = curves[0]
for label, t, v in curves:
    entry = {"final_remaining": float(v[-1]), "times": t.tolist(), "remaining": v.tolist()}
    if label != base_label:
        common = np.linspace(0, min(t[-1], base_t[-1]), 200)
        diff = np.abs(np.interp(common, t, v) - np.interp(common, base_t, base_v))
        entry["max_difference_vs_" + base_label] = float(diff.max())
        print(f"{label}: final {100 * v[-1]:.1f} % left; largest difference from {base_label} "
              f"{100 * diff.max():.2f} % of the volume at t = {common[diff.argmax()]:.2f} s")
    else:
        print(f"{label}: final {100 * v[-1]:.1f} % left")
    summary["runs"][label] = entry
with open(out.rsplit(".", 1)[0] + ".json", "w") as f:
    json.dump(summary, f, indent=1)
print("wrote", out)
