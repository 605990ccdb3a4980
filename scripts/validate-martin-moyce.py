"""Surge front of a dam-break run against Martin & Moyce (1952).

usage: python3 scripts/validate-martin-moyce.py OUT_FOLDER [A] [CSV]
Front: the largest x of a fluid particle with at least 4 fluid neighbours within two
spacings (ignores isolated spray, follows the toe of the surge), plus half a particle
spacing (a particle stands for the cube of fluid around its centre, so the initial column's
front is at x = a, not a - d/2), Z = x / a, at
T = t sqrt(2 g / a); the experiment's Z(T) is interpolated at the simulated times.
Prints the relative error per experimental point for T <= 3 and the largest one.
"""
import sys

import h5py
import numpy as np



def front(x, d):
    """Largest x of a particle with at least 4 neighbours within 2 d."""
    order = np.argsort(-x[:, 0])
    for i in order:
        if np.count_nonzero(np.sum((x - x[i]) ** 2, axis=1) < (2 * d) ** 2) - 1 >= 4:
            return x[i, 0]
    return x[order[-1], 0]


folder = sys.argv[1]
spacing = None
a = float(sys.argv[2]) if len(sys.argv) > 2 else 0.05715
csv = sys.argv[3] if len(sys.argv) > 3 else "../shared/validation/martin_moyce_1952_surge_front.csv"
exp = np.loadtxt(csv, delimiter=",", comments="#", skiprows=0, dtype=str)
exp = np.array([[float(v) for v in row] for row in exp if row[0] != "T"])
g = 9.81
T, Z = [], []
with h5py.File(f"{folder}/particles.h5", "r") as f:
    for k in sorted(k for k in f if k.startswith("step_")):
        s = f[k]
        fluid = s["phase"][()] == 0
        x = s["position"][()][fluid][:, 0]
        T.append(float(s.attrs["time"]) * np.sqrt(2 * g / a))
        if spacing is None:  # the initial lattice: centres d/2 from the closed wall
            spacing = 2 * x.min()
        Z.append((front(s["position"][()][fluid], spacing) + spacing / 2) / a)
T, Z = np.array(T), np.array(Z)
worst = 0.0
for te, ze in exp:
    if te > 3 or te > T[-1]:
        continue
    zs = np.interp(te, T, Z)
    err = (zs - ze) / ze
    worst = max(worst, abs(err))
    print(f"T = {te:4.2f}: Z = {zs:5.3f} simulated, {ze:5.3f} measured, {100 * err:+5.1f} %")
print(f"largest relative error for T <= 3: {100 * worst:.1f} %")
