"""The conduction model's validation plots for docs/melting.md: the SPH heat equation against
the erf solution of a semi-infinite slab, and the one-phase Stefan problem's melting front
against 2 lambda sqrt(alpha t) at two resolutions. Runs the test cases that compute them
(tests/plugins/test_melting.cpp, with SOLVO_TEST_CSV_DIR) and draws their curves.

usage: python3 scripts/melting-plots.py [BUILD_DIR] [PNG]
  BUILD_DIR  default build/cpu; PNG default docs/figures/melting_conduction.png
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
build = sys.argv[1] if len(sys.argv) > 1 else os.path.join(root, "build", "cpu")
png = sys.argv[2] if len(sys.argv) > 2 else os.path.join(root, "docs", "figures",
                                                        "melting_conduction.png")


def read(path):
    with open(path) as f:
        rows = list(csv.reader(f))
    return rows[0], [[float(v) for v in r] for r in rows[1:]]


with tempfile.TemporaryDirectory() as tmp:
    test = os.path.join(build, "tests", "plugins", "test_melting")
    subprocess.run([test, "conduction into a semi-infinite slab*,one-phase Stefan problem*"],
                   env=dict(os.environ, SOLVO_TEST_CSV_DIR=tmp, SOLVO_TEST_BACKEND="openmp"),
                   check=True, capture_output=True)
    _, erf = read(os.path.join(tmp, "conduction_erf.csv"))
    fronts = {n: read(os.path.join(tmp, f"stefan_front_{n}.csv"))[1] for n in (16, 32)}

fig, (a, b) = plt.subplots(1, 2, figsize=(10, 4))
x = [1e3 * r[0] for r in erf]
a.plot(x, [r[2] for r in erf], "k-", label="erf solution")
a.plot(x[::2], [r[1] for r in erf][::2], "o", ms=3, label="SPH (Cleary & Monaghan), d = 1 mm")
worst = max(abs(r[1] - r[2]) for r in erf) / 100
a.set(xlabel="x (mm)", ylabel="T (K)",
      title=f"slab heated at 400 K, t = 100 s: max error {100 * worst:.2f} % of the jump")
a.legend()
t = [r[0] for r in fronts[32]]
b.plot(t, [1e3 * r[2] for r in fronts[32]], "k-", label="2 lambda sqrt(alpha t)")
for n, mark in ((16, "s"), (32, "o")):
    err = max(abs(r[1] - r[2]) / r[2] for r in fronts[n])
    b.plot([r[0] for r in fronts[n]], [1e3 * r[1] for r in fronts[n]], mark, ms=5,
           label=f"SPH, {n} particles/cm (worst {100 * err:.1f} %)")
b.set(xlabel="t (s)", ylabel="front (mm)", title="one-phase Stefan problem, Stefan number 1")
b.legend()
fig.tight_layout()
fig.savefig(png, dpi=110)
print("wrote", png)
