"""Poiseuille flow's validation plot for docs/channels.md: runs data/scenes/poiseuille.yaml
(a few seconds), checks it with tests/apps/check_poiseuille.py (which writes the layer
profiles with SOLVO_TEST_CSV_DIR) and draws the SPH profiles against Morris 1997's series
solution at the start-up times and in the steady state.

usage: python3 scripts/poiseuille-plot.py [SOLVO] [PNG]
  SOLVO  default build/cpu/apps/solvo/solvo; PNG default docs/figures/poiseuille.png
"""
import csv
import os
import subprocess
import sys
import tempfile

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
solvo = sys.argv[1] if len(sys.argv) > 1 else os.path.join(root, "build", "cpu", "apps", "solvo", "solvo")
png = sys.argv[2] if len(sys.argv) > 2 else os.path.join(root, "docs", "figures", "poiseuille.png")
u0 = 1.0e-4 * 1.0e-3 ** 2 / (8 * 1.0e-6)

with tempfile.TemporaryDirectory() as work:
    out = os.path.join(work, "run")
    subprocess.run([solvo, "run", os.path.join(root, "data", "scenes", "poiseuille.yaml"), "--quiet",
                    "--out", out], check=True)
    checked = subprocess.run(["/usr/bin/python3", os.path.join(root, "tests", "apps", "check_poiseuille.py"), out],
                             env=dict(os.environ, SOLVO_TEST_CSV_DIR=work), capture_output=True, text=True)
    print(checked.stdout, end="")
    with open(os.path.join(work, "poiseuille.csv")) as f:
        rows = [[float(v) for v in r] for r in list(csv.reader(f))[1:]]

fig, ax = plt.subplots(figsize=(6, 4.2))
for i, t in enumerate(sorted({r[0] for r in rows})):
    sel = [r for r in rows if r[0] == t]
    y = [1e3 * r[1] for r in sel]
    ax.plot([r[3] / u0 for r in sel], y, "-", color=f"C{i}", lw=1)
    ax.plot([r[2] / u0 for r in sel], y, "o", color=f"C{i}", ms=3.5, label=f"t = {t:.4g} s")
ax.set_xlabel("u_x / u0 (u0 = F L² / 8ν = 1.25e-5 m/s)")
ax.set_ylabel("y (mm)")
ax.set_title("Poiseuille flow, morris viscosity, 20 particles across\n"
             "dots: solvo (layer means); lines: series solution", fontsize=9)
ax.legend(fontsize=8, loc="center left")
fig.tight_layout()
fig.savefig(png, dpi=130)
print("wrote", png)
