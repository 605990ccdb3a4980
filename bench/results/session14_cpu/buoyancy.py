"""The fluid's vertical force on the solid particles over rho0 g V, per output, and its mean
over a window (whole periods of the tank's sloshing, about 0.6 s at 1 cm).

usage: /usr/bin/python3 buoyancy.py RUN EDGE [T0 T1]
"""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "../../../scripts"))
from particles_h5 import FLUID, SOLID, outputs  # noqa: E402

folder, edge = sys.argv[1], float(sys.argv[2])
t0, t1 = (float(sys.argv[3]), float(sys.argv[4])) if len(sys.argv) > 4 else (0.3, 1.5)
weight = 1000 * 9.81 * edge**3
rows = []
for g in outputs(folder):
    phase, f = g["phase"][()], g["boundary_force"][()]
    rows.append((float(g.attrs["time"]), f[phase == SOLID, 1].sum() / weight))
r = np.array(rows)
print("F_y / rho0 g V by output:", " ".join(f"{v:.2f}" for v in r[:, 1]))
m = (r[:, 0] >= t0 - 1e-9) & (r[:, 0] < t1 - 1e-9)
print(f"mean over {t0}-{t1} s: {r[m, 1].mean():.4f}")
