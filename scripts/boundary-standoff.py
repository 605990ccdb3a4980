"""Where a fluid at rest settles above a flat boundary, from the density sums alone.

usage: /usr/bin/python3 scripts/boundary-standoff.py
Fluid on a cubic lattice of spacing d (poly6, support h = 2 d, masses calibrated on the
lattice sum, as wcsph does); a flat boundary sampled on a lattice of spacing s with exact
volumes s^3 (Psi = rho0 s^3: walls' lattice volumes, solids' `solid_volume: particle`).
The first fluid layer feels rho0 where the boundary's sum equals the fluid's missing half
of the lattice; prints that distance from the boundary's face (d / 2 would tile) and from its
first layer of particles, for s = d, d / 2, d / 4. Pressure forces are left out: this is the
zero-pressure, density-only balance.
"""
import numpy as np

h, d = 2.0, 1.0


def poly6(r):
    return np.where(r < h, 315 / (64 * np.pi * h ** 9) * (h * h - r * r) ** 3, 0.0)


def layer(y, s):
    """Sum of W over one lattice plane of spacing s at height y, times s^3."""
    g = np.arange(-int(h / s) - 1, int(h / s) + 2) * s
    x, z = np.meshgrid(g, g)
    return poly6(np.sqrt(x ** 2 + z ** 2 + y * y)).sum() * s ** 3


bulk = sum(layer(k * d, d) for k in range(-3, 4))
missing = sum(layer(k * d, d) for k in range(1, 4)) / bulk
gaps = np.linspace(0.2, 1.0, 801)
for s in (d, d / 2, d / 4):
    sums = np.array([sum(layer(g + s / 2 + j * s, s) for j in range(int(h / s) + 2)) / bulk
                     for g in gaps])
    g = gaps[np.argmin(abs(sums - missing))]
    print(f"boundary spacing {s:.2f} d: fluid {g:.3f} d from the face "
          f"({g - 0.5:+.3f} d against tiling), {g + s / 2:.3f} d from its first layer")
