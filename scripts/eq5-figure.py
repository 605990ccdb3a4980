#!/usr/bin/env python3
"""The paper's Fig. 13 from a sweep: dissolution time against activation energy per shape.

usage: eq5-figure.py RESULTS.csv FIT.json OUT.png [HELDOUT_RESULTS.csv]
RESULTS.csv: a solvo sweep table with columns shape, activation_energy, surface_area and
dissolution_time; FIT.json: `solvo calibrate` of that table. Points are the members, lines
Eq. 5 with the fitted coefficients (solid: beta free, dashed: beta = 1) at each shape's mean
area. HELDOUT_RESULTS.csv: members not in the fit, drawn with their prediction (beta free)
and its error printed and written to OUT.json.
"""
import csv
import json
import math
import sys
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import matplotlib.ticker  # noqa: E402

results, fit_path, out = sys.argv[1:4]
title = "Eq. 5"
heldout = sys.argv[4] if len(sys.argv) > 4 else None
fit = json.load(open(fit_path))


def t_of(f, e0, s):
    return math.exp(f["alpha"] * e0) / (f["theta"] * s ** f["beta"])


def rows(path):
    return [r for r in csv.DictReader(open(path)) if r["status"] == "ok"]


shapes = defaultdict(list)
for r in rows(results):
    shapes[r["shape"]].append((float(r["activation_energy"]), float(r["dissolution_time"]),
                               float(r["surface_area"])))
fig, ax = plt.subplots(figsize=(6, 4.2))
colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
report = {"fit": {k: fit[k] for k in ("beta_free", "beta_fixed")}, "heldout": []}
for k in report["fit"].values():
    k.pop("residuals_ln_T", None)
for i, (name, pts) in enumerate(sorted(shapes.items())):
    pts.sort()
    c = colours[i % len(colours)]
    area = sum(p[2] for p in pts) / len(pts)
    ax.plot([p[0] for p in pts], [p[1] for p in pts], "o", color=c,
            label=f"{name} (S = {area * 1e4:.1f} cm$^2$)")
    e = [pts[0][0] + (pts[-1][0] - pts[0][0]) * j / 50 for j in range(51)]
    ax.plot(e, [t_of(fit["beta_free"], x, area) for x in e], "-", color=c, lw=1)
    ax.plot(e, [t_of(fit["beta_fixed"], x, area) for x in e], "--", color=c, lw=0.8)
if heldout:
    for r in rows(heldout):
        e0, t, s = float(r["activation_energy"]), float(r["dissolution_time"]), float(r["surface_area"])
        p = t_of(fit["beta_free"], e0, s)
        p1 = t_of(fit["beta_fixed"], e0, s)
        err, err1 = (p - t) / t, (p1 - t) / t
        print(f"held out: {r['shape']} S = {s:.4g} m^2, E0 = {e0:g} J: measured T = {t:g} s, "
              f"predicted {p:.3f} s (beta free, error {100 * err:+.1f} %), {p1:.3f} s (beta = 1, "
              f"error {100 * err1:+.1f} %)")
        report["heldout"].append({"shape": r["shape"], "surface_area": s, "activation_energy": e0,
                                  "measured_T": t, "predicted_T_beta_free": p,
                                  "error_beta_free": err, "predicted_T_beta_fixed": p1,
                                  "error_beta_fixed": err1})
        ax.plot([e0], [t], "k*", ms=10, label=f"held out: {r['shape']} (measured)")
        ax.plot([e0], [p], "kx", ms=8, label="its prediction (beta free)")
ax.set_yscale("log")
ax.ticklabel_format(axis="x", style="sci", scilimits=(0, 0))
ax.yaxis.set_major_formatter(matplotlib.ticker.ScalarFormatter())
ax.yaxis.set_minor_formatter(matplotlib.ticker.ScalarFormatter())
ax.set_xlabel("activation energy $E_0$ (J)")
ax.set_ylabel("dissolution time $T_{1\\%}$ (s)")
bf = fit["beta_free"]
ax.set_title(f"Eq. 5: $\\alpha$ = {bf['alpha']:.0f} 1/J, $\\theta$ = {bf['theta']:.3g}, "
             f"$\\beta$ = {bf['beta']:.2f} (R$^2$ = {bf['r2']:.2f})", fontsize=10)
ax.legend(fontsize=7)
fig.tight_layout()
fig.savefig(out, dpi=130)
json.dump(report, open(out.rsplit(".", 1)[0] + ".json", "w"), indent=2)
print("wrote", out)
