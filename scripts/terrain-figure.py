#!/usr/bin/env python3
"""A heightfield solid and its strata from a run: the solid particles of the first output.

usage: terrain-figure.py RUN OUT.png

RUN: a run whose scene has a terrain solid with `layers:` (docs/erosion.md's example); its
particles.h5 with phase, position and activation_energy. Top: the solid seen from
above, coloured by height (the relief); bottom: a section at the middle z coloured by E0,
where the depth band (the soft skin) follows the relief, the sides and the base. Needs numpy, h5py and
matplotlib.
"""
import os
import sys

import matplotlib
import numpy as np

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.colors import LogNorm  # noqa: E402

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "python"))
import solvo_analysis as sa  # noqa: E402

run_path, out = sys.argv[1:3]
with sa.Run(run_path) as run:
    step = run.step(0)
    solid = step.select("solid")
    x = step["position"][solid]
    e0 = step["activation_energy"][solid]
fig, (ax, ax2) = plt.subplots(2, 1, figsize=(9, 7), gridspec_kw={"height_ratios": [1.1, 1]})
# The relief: the highest particle over each 5 mm square of the footprint.
cell = 0.005
ij = np.floor(x[:, [0, 2]] / cell).astype(int)
keys, inverse = np.unique(ij, axis=0, return_inverse=True)
highest = np.full(len(keys), -np.inf)
np.maximum.at(highest, inverse.ravel(), x[:, 1])
top = ax.scatter((keys[:, 0] + 0.5) * cell, (keys[:, 1] + 0.5) * cell, c=highest,
                 cmap="terrain", s=30, marker="s", lw=0)
ax.set_aspect("equal")
ax.set_xlabel("x (m)")
ax.set_ylabel("z (m)")
ax.set_title(f"the heightfield solid ({len(x)} particles): its highest particle per 5 mm")
fig.colorbar(top, ax=ax, label="highest y (m)", shrink=0.9)
zc = 0.5 * (x[:, 2].min() + x[:, 2].max())
cut = np.abs(x[:, 2] - zc) <= 0.003
norm = LogNorm(vmin=e0.min(), vmax=e0.max())
sc = ax2.scatter(x[cut, 0], x[cut, 1], c=e0[cut], cmap="copper_r", norm=norm, s=14, lw=0)
ax2.set_aspect("equal")
ax2.set_xlabel("x (m)")
ax2.set_ylabel("y (m)")
ax2.set_title(f"section at z = {zc:.3f} m by E0: the soft skin (light) follows every face")
fig.colorbar(sc, ax=ax2, label="E0 (J)", shrink=0.9)
fig.tight_layout()
fig.savefig(out, dpi=110)
print(f"wrote {out}")
