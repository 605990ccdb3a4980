"""Submerged fraction of the floating body over time, from a run's particles.h5.

usage: /usr/bin/python3 scripts/archimedes.py RUN_FOLDER EDGE [SPACING]
EDGE: the cube's edge (m). The water level is the mean height of the top layer of fluid
particles far from the body, plus half the fluid spacing; the body's bottom is its centre
minus half the edge. Prints the fraction at each output and its mean over the last 0.5 s.
"""
import sys

import h5py
import numpy as np

folder, edge = sys.argv[1], float(sys.argv[2])
spacing = float(sys.argv[3]) if len(sys.argv) > 3 else 0.01
rows = []
with h5py.File(f"{folder}/particles.h5", "r") as f:
    for name in sorted(k for k in f if k.startswith("step_")):
        g = f[name]
        x, phase = g["position"][()], g["phase"][()]
        solid, fluid = x[phase == 2], x[phase == 0]
        centre = solid.mean(axis=0)
        far = fluid[np.hypot(fluid[:, 0] - centre[0], fluid[:, 2] - centre[2]) > 1.5 * edge]
        # The free surface: the top of the columns of fluid away from the body.
        level = np.percentile(far[:, 1], 99) + 0.5 * spacing
        fraction = (level - (centre[1] - 0.5 * edge)) / edge
        rows.append((float(g.attrs["time"]), float(centre[1]), float(level), float(fraction)))
for t, c, l, fr in rows[::4]:
    print(f"t = {t:.2f} s  centre {c:.4f} m  water level {l:.4f} m  submerged {fr:.3f}")
tail = [fr for t, c, l, fr in rows if t >= rows[-1][0] - 0.5]
print(f"mean submerged fraction over the last 0.5 s: {np.mean(tail):.3f}")
