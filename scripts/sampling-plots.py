"""Plots of docs/sampling.md from `solvo sample` JSON files: the radial distribution g(r)
of each sampler, and the metrics as a Markdown table (printed).

usage: /usr/bin/python3 scripts/sampling-plots.py OUT_FOLDER NAME.json [NAME.json ...]
"""
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

out, files = sys.argv[1], sys.argv[2:]
runs = []
for f in files:
    with open(f) as h:
        runs.append((os.path.basename(f).rsplit(".", 1)[0], json.load(h)))

fig, ax = plt.subplots(figsize=(7, 4))
for name, r in runs:
    m = r["metrics"]
    xs = [(i + 0.5) * m["rdf_dr"] for i in range(len(m["rdf"]))]
    ax.plot(xs, m["rdf"], label=name)
ax.axhline(1, color="grey", lw=0.5)
ax.set_xlabel("r / spacing   (spacing = (V / N)^(1/3))")
ax.set_ylabel("g(r)")
ax.set_title("Radial distribution of interior samples, Stanford bunny, N = 22 000")
ax.legend()
fig.tight_layout()
path = os.path.join(out, "sampling_rdf.png")
fig.savefig(path, dpi=120)
print("wrote", path)

print("| sampler | N | rho_min | rho_avg | q6-bar | density std | outermost / spacing |"
      " sampled / shape volume | sampling time |")
print("|---|---|---|---|---|---|---|---|---|")
for name, r in runs:
    m, t = r["metrics"], r["timing"]
    print(f"| {name} | {m['count']} | {m['rho_min']:.3f} | {m['rho_avg']:.3f} | {m['q6']:.3f} |"
          f" {100 * m['density_std']:.2f} % | {-m['outermost_distance'] / m['spacing']:.2f} |"
          f" {m['sampled_volume'] / m['shape_volume']:.3f} | {t['sampling_seconds']:.2f} s |")
