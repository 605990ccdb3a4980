"""Surge front of a dam-break run against Martin & Moyce (1952).

usage: python3 scripts/validate-martin-moyce.py OUT_FOLDER [A] [CSV]
Front (solvo_analysis.surge_front, docs/analysis.md): the largest x of a fluid particle with
at least 4 fluid neighbours within two spacings (ignores isolated spray, follows the toe of
the surge), plus half a particle spacing (a particle stands for the cube of fluid around its
centre, so the initial column's front is at x = a, not a - d/2), Z = x / a, at
T = t sqrt(2 g / a); the experiment's Z(T) is interpolated at the simulated times.
Prints the relative error per experimental point for T <= 3 and the largest one.
"""
import os
import sys

import numpy as np
from particles_h5 import sa

folder = sys.argv[1]
a = float(sys.argv[2]) if len(sys.argv) > 2 else 0.05715
csv = sys.argv[3] if len(sys.argv) > 3 else os.path.join(
    os.path.dirname(os.path.abspath(__file__)), "..", "data", "validation",
    "martin_moyce_1952_surge_front.csv")
exp = np.loadtxt(csv, delimiter=",", comments="#", skiprows=0, dtype=str)
exp = np.array([[float(v) for v in row] for row in exp if row[0] != "T"])
g = 9.81
with sa.open_run(folder) as run:
    # The front rule and the spacing (the initial lattice: centres d/2 from the closed wall)
    # are the package's, sa.surge_front.
    front = sa.surge_front(run)
T, Z = front.times * np.sqrt(2 * g / a), front.front / a
worst = 0.0
for te, ze in exp:
    if te > 3 or te > T[-1]:
        continue
    zs = np.interp(te, T, Z)
    err = (zs - ze) / ze
    worst = max(worst, abs(err))
    print(f"T = {te:4.2f}: Z = {zs:5.3f} simulated, {ze:5.3f} measured, {100 * err:+5.1f} %")
print(f"largest relative error for T <= 3: {100 * worst:.1f} %")
