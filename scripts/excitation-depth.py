"""How deep Eq. 2's excitation reaches into a solid that never dissolves.

usage: python3 scripts/excitation-depth.py RUN [RUN ...] [--e0 E0] [--radius R]
       [--centre X Y Z] [--bin B] [--bins K] [--json OUT]

Each RUN is an output folder of a sphere pour whose sphere cannot dissolve (say
`--set phenomena.1.specific_activation_energy=1e12`), written with the hdf5 writer and at
least the fields phase, excitation and volume_mass. Every solid particle s then gathers Eq. 2
for the whole run, and q_s = E_s / (e0 m_vs) is its progress towards the activation energy
that the scenes use (e0 = 30 J/kg). Printed per output:

  past    the share of the sphere's particles with q_s >= 1 (%): what would have passed E0
          by then if no particle had to wait until it is exposed;
  q(z)    the mean q_s of the particles at depth z below the sphere's surface, in K bins
          (default 8) of B each (default 1 mm); the last holds everything deeper.

With the solid's geometry the same for every sampling, two samplings of one sphere should
give the same q(z), if the sampling itself does not change what the fluid gives the solid.
"""
import argparse
import json

import numpy as np
from particles_h5 import outputs


def depth_profile(folder, e0, radius, centre, width, bins):
    rows = []
    for g in outputs(folder):
        solid = g.select("solid")
        x = g["position"][()].astype(np.float64)[solid]
        q = g["excitation"][()].astype(np.float64)[solid] / (
            e0 * g["volume_mass"][()].astype(np.float64)[solid])
        z = radius - np.sqrt(((x - centre) ** 2).sum(axis=1))
        k = np.minimum((np.maximum(z, 0) / width).astype(int), bins - 1)
        mean = [float(q[k == b].mean()) if (k == b).any() else None for b in range(bins)]
        rows.append({"time": g.time, "n": int(solid.sum()),
                     "past": float(100 * (q >= 1).mean()), "q": mean})
    return rows


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("runs", nargs="+")
    ap.add_argument("--e0", type=float, default=30.0, help="specific activation energy (J/kg)")
    ap.add_argument("--radius", type=float, default=0.03)
    ap.add_argument("--centre", type=float, nargs=3, default=[0.1, 0.05, 0.1])
    ap.add_argument("--bin", type=float, default=0.001, help="depth bin (m)")
    ap.add_argument("--bins", type=int, default=8)
    ap.add_argument("--json")
    a = ap.parse_args()
    out = {}
    for run in a.runs:
        rows = depth_profile(run, a.e0, a.radius, np.array(a.centre), a.bin, a.bins)
        out[run] = rows
        print(f"== {run}")
        heads = " ".join(f"{1e3 * a.bin * b:4.0f}-{1e3 * a.bin * (b + 1):.0f}" for b in range(a.bins))
        print(f"   t (s)  past(%) | mean q at depth (mm) {heads}")
        for r in rows:
            qs = " ".join("   -  " if v is None else f"{v:6.3f}" for v in r["q"])
            print(f"  {r['time']:6.3f}  {r['past']:6.2f} | {qs}")
    if a.json:
        with open(a.json, "w") as f:
            json.dump(out, f, indent=1)


if __name__ == "__main__":
    main()
