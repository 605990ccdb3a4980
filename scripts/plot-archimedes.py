"""The Archimedes check's convergence plot from scripts/archimedes-study.sh output.

usage: /usr/bin/python3 scripts/plot-archimedes.py STUDY.txt OUT.png [ARCHIMEDES]
ARCHIMEDES: the value to plot against, for a study written before scripts/archimedes.py
printed it (the H100 study in bench/results/archimedes-h100-2026-12-13.json: 0.500, the cube's
volume masses over rho0 V).
Plots the submerged volume fraction against the fluid spacing for each solid volume model,
with a fit f0 - C d^p over its spacings (printed; three or more), and the body's Archimedes
value (its volume masses over rho0 V, as scripts/archimedes.py prints it for each run).
"""
import re
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

runs, values = {}, set()
for line in open(sys.argv[1]):
    m = re.match(r"solid_volume (\w+), d = ([0-9.e-]+) m .*last 0.5 s: ([0-9.]+)", line)
    if m:
        runs.setdefault(m.group(1), []).append((float(m.group(2)), float(m.group(3))))
        v = re.search(r"over rho0 V\): ([0-9.]+)", line)
        values.add(round(float(v.group(1)), 3) if v else None)
if len(sys.argv) > 3:
    values = {float(sys.argv[3])}
if len(values) != 1 or None in values:
    sys.exit(f"plot-archimedes.py: the runs' Archimedes values differ or are missing: {values}")


def fit(d, f):
    """Least squares f0 - C d^p, p on a grid of 0.01."""
    best = None
    for p in np.arange(0.3, 3.0, 0.01):
        A = np.stack([np.ones_like(d), -(d ** p)], axis=1)
        coef, res, *_ = np.linalg.lstsq(A, f, rcond=None)
        r = float(np.sum((A @ coef - f) ** 2))
        if best is None or r < best[0]:
            best = (r, p, coef[0], coef[1])
    return best[1:]


expected = values.pop()
fig, ax = plt.subplots(figsize=(6.4, 4.2))
for volume, rows in sorted(runs.items()):
    rows.sort()
    d = np.array([r[0] for r in rows]) * 1000
    f = np.array([r[1] for r in rows])
    print(f"{volume}: " + ", ".join(f"{a:.2f} mm {b:.3f} ({100 * (b / expected - 1):+.1f} %)"
                                    for a, b in zip(d, f)))
    line, = ax.plot(d, f, "o", label=f"solid_volume: {volume}")
    if len(d) >= 3:  # three parameters
        p, f0, C = fit(d, f)
        print(f"  fit {f0:.3f} - {C:.4f} d^{p:.2f} (d in mm)")
        dd = np.linspace(0, d.max(), 100)
        ax.plot(dd, f0 - C * dd ** p, "--", color=line.get_color(),
                label=f"fit {f0:.3f} - {C:.3f} d^{p:.2f}")
ax.axhline(expected, color="k", lw=1, label=f"Archimedes: {expected:.3f}")
ax.axhspan(expected * 0.97, expected * 1.03, color="k", alpha=0.08, label="goal: within 3 %")
ax.set_xlabel("fluid spacing d (mm); the cube sampled at d / 2")
ax.set_ylabel("submerged volume fraction")
ax.set_title("floating cube, density ratio 0.5 (mean over the last 0.5 s of 4 s)")
ax.set_xlim(0, None)
ax.legend(fontsize=8)
fig.tight_layout()
fig.savefig(sys.argv[2], dpi=100)
print(f"wrote {sys.argv[2]}")
