"""The floating cube's submerged fraction with two water levels: scripts/archimedes.py's
(the 99th percentile of the far fluid's heights, plus half a spacing) and the mean free
surface (the highest particle of each d x d column of the far fluid, averaged over the
columns, plus half a spacing), which waves on the tank do not bias towards their crests.

usage: /usr/bin/python3 archimedes_level.py RUN EDGE SPACING
"""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "../../../scripts"))
from particles_h5 import FLUID, SOLID, outputs  # noqa: E402

folder, edge, d = sys.argv[1], float(sys.argv[2]), float(sys.argv[3])
rows = []
for g in outputs(folder):
    x, phase = g["position"][()], g["phase"][()]
    solid, fluid = x[phase == SOLID], x[phase == FLUID]
    s = edge / np.cbrt(len(solid))
    centre = solid.mean(axis=0)
    far = fluid[np.hypot(fluid[:, 0] - centre[0], fluid[:, 2] - centre[2]) > 1.5 * edge]
    p99 = np.percentile(far[:, 1], 99) + 0.5 * d
    b = float(sys.argv[4]) * d if len(sys.argv) > 4 else d
    key = np.floor(far[:, 0] / b).astype(np.int64) * 100003 + np.floor(far[:, 2] / b).astype(np.int64)
    order = np.argsort(key)
    k, y = key[order], far[order, 1]
    starts = np.r_[0, np.flatnonzero(np.diff(k)) + 1]
    tops = np.maximum.reduceat(y, starts)
    mean_top = tops.mean() + 0.5 * d

    def fraction(level):
        return float(np.clip((level - (solid[:, 1] - 0.5 * s)) / s, 0.0, 1.0).mean())

    rows.append((float(g.attrs["time"]), p99, mean_top, fraction(p99), fraction(mean_top),
                 float(np.std(tops))))
for t, a, b, fa, fb, sd in rows[:: max(1, len(rows) // 10)]:
    print(f"t = {t:.2f} s  level {a:.4f} (p99) {b:.4f} (mean top, rms {sd * 1e3:.1f} mm)"
          f"  fraction {fa:.3f} / {fb:.3f}")
tail = [r for r in rows if r[0] >= rows[-1][0] - 0.5]
print(f"last 0.5 s: fraction {np.mean([r[3] for r in tail]):.3f} (p99 level), "
      f"{np.mean([r[4] for r in tail]):.3f} (mean top); levels differ by "
      f"{1e3 * np.mean([r[1] - r[2] for r in tail]):.2f} mm")
