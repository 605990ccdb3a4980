"""Submerged fraction of the floating body over time, from a run's particles.h5.

usage: /usr/bin/python3 scripts/archimedes.py RUN_FOLDER EDGE [SPACING [RHO0]]
EDGE: the cube's edge (m); SPACING: the fluid's spacing (default 0.01 m); RHO0: the fluid's
rest density (default 1000 kg/m^3). The run writes phase and volume_mass.

Archimedes' value is taken from the run: the body's mass, the sum of its particles' volume
masses (Eq. 4; the rigid body's mass), over rho0 EDGE^3. For the scenes' lattices Eq. 4's
sums are exact to 1e-5, so it is the density ratio; it is computed, not assumed, so that a
sampling whose volume masses differ is measured against its own body.

The water level is the height of the top layer of fluid particles far from the body, plus
half the fluid spacing. The submerged fraction is Archimedes' own quantity, the body's
volume below that level over its whole volume: every solid particle stands for a cube of
edge s = EDGE / N^(1/3) (the sampling spacing of a cube tiled by N particles), of which
the part below the level counts. This holds whatever the body's attitude: a cube of
density ratio 0.5 cannot float flat (its metacentre lies below its centre of gravity for
density ratios between 0.21 and 0.79) and rolls, in our runs onto a corner, so its centre's
height says nothing about its draught. The body's height (top to bottom of its particles'
cubes: EDGE when flat, about EDGE sqrt 3 corner up) shows its attitude. Prints the fraction at some outputs
and its mean over the last 0.5 s.
"""
import sys

import numpy as np
from particles_h5 import outputs

folder, edge = sys.argv[1], float(sys.argv[2])
spacing = float(sys.argv[3]) if len(sys.argv) > 3 else 0.01
rho0 = float(sys.argv[4]) if len(sys.argv) > 4 else 1000.0
rows, expected = [], None
for g in outputs(folder):
    x, is_solid = g["position"], g.select("solid")
    solid, fluid = x[is_solid], x[g.select("fluid")]
    if expected is None:
        if "volume_mass" not in g:
            sys.exit(f"archimedes.py: {folder}/particles.h5 has no volume_mass column: write "
                     f"it (writers: [{{plugin: hdf5, fields: \"phase,volume_mass\"}}])")
        expected = float(g["volume_mass"][is_solid].sum()) / (rho0 * edge**3)
    s = edge / np.cbrt(len(solid))
    centre = solid.mean(axis=0)
    far = fluid[np.hypot(fluid[:, 0] - centre[0], fluid[:, 2] - centre[2]) > 1.5 * edge]
    # The free surface: the top of the columns of fluid away from the body.
    level = np.percentile(far[:, 1], 99) + 0.5 * spacing
    below = np.clip((level - (solid[:, 1] - 0.5 * s)) / s, 0.0, 1.0)
    height = solid[:, 1].max() - solid[:, 1].min() + s
    rows.append((g.time, float(centre[1]), float(level), float(height),
                 float(below.mean())))
step = max(1, len(rows) // 10)
for t, c, l, hgt, fr in rows[::step]:
    print(f"t = {t:.2f} s  centre {c:.4f} m  water level {l:.4f} m  body height {hgt:.4f} m"
          f"  submerged {fr:.3f}")
tail = [fr for t, c, l, hgt, fr in rows if t >= rows[-1][0] - 0.5]
print(f"Archimedes (body mass over rho0 V): {expected:.4f}")
print(f"mean submerged fraction over the last 0.5 s: {np.mean(tail):.3f}"
      f" ({100 * (np.mean(tail) / expected - 1):+.1f} % from Archimedes)")
