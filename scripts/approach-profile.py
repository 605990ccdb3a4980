"""How the fluid meets a fixed solid: distance, approach speed and pressure near its surface.

usage: python3 scripts/approach-profile.py RUN [RUN ...] [--h H] [--shell D] [--json OUT]

Each RUN is an output folder written with the hdf5 writer and at least the fields id, phase,
velocity, density, pressure and origin (position is always written). For every output, each
fluid particle within H of the solid gets its nearest solid particle s (brute force) at
distance d, and its approach speed u = max(v_f . (x_s - x_f) / d, 0) towards it (the solid
fixed: Eq. 3's |v_l| towards the nearest particle). Printed per output, for the poured fluid
(origin 0) and for the fluid that was solid (origin > 0) apart:

  n      particles within H of the solid;
  d      their mean distance to the nearest solid particle (mm);
  shell  particles within D (default: the fluid spacing 3.6 mm), and of those
  u, u2  the mean approach speed (m/s) and mean squared approach speed (m^2/s^2);
  p      the mean pressure (Pa).

and, for the poured fluid in the shell from the second output on, split by whether a solid
particle that was there at the previous output and is gone now lay within D of it:

  by     particles next to such a recession, and their mean squared approach speed;
  else   the others, and theirs.

It asks whether the fluid comes closer to one sampling of the solid, faster, or under more
pressure (docs/validation.md, sphere pour).
"""
import argparse
import json

import numpy as np
from particles_h5 import fluid_near, outputs


def nearest(xf, xs, block=64):
    """Distance to and index of each fluid particle's nearest solid particle."""
    d2 = np.empty(len(xf))
    k = np.empty(len(xf), dtype=np.int64)
    for lo in range(0, len(xf), block):
        r = xf[lo : lo + block, None, :] - xs[None, :, :]
        q = (r * r).sum(axis=2)
        k[lo : lo + block] = q.argmin(axis=1)
        d2[lo : lo + block] = q[np.arange(len(q)), k[lo : lo + block]]
    return np.sqrt(d2), k


def profile(folder, h, shell):
    rows = []
    before = None  # the solid at the previous output: ids and positions
    for g in outputs(folder):
        solid = g.select("solid")
        if not solid.any():
            continue
        x = g["position"][()].astype(np.float64)
        xs = x[solid]
        ids = g["id"][()][solid]
        near = fluid_near(g, x, xs, h)
        xf = x[near]
        d, k = nearest(xf, xs)
        within, in_shell = d < h, d < shell
        v = g["velocity"][()].astype(np.float64)[near]
        towards = (xs[k] - xf) / np.maximum(d, 1e-12)[:, None]
        u = np.maximum((v * towards).sum(axis=1), 0.0)
        p = g["pressure"][()].astype(np.float64)[near]
        dissolved = g["origin"][()][near] > 0
        row = {"time": g.time, "solid": int(solid.sum())}
        for label, part in (("poured", ~dissolved), ("dissolved", dissolved)):
            m = part & within
            s = part & in_shell
            row[label] = {
                "n": int(m.sum()),
                "d_mm": float(1e3 * d[m].mean()) if m.any() else None,
                "shell": int(s.sum()),
                "u": float(u[s].mean()) if s.any() else None,
                "u2": float((u[s] ** 2).mean()) if s.any() else None,
                "p": float(p[s].mean()) if s.any() else None,
            }
        poured = ~dissolved & in_shell
        gone = before[1][~np.isin(before[0], ids)] if before is not None else xs[:0]
        by = np.zeros(len(xf), dtype=bool)
        if len(gone):
            by[poured] = nearest(xf[poured], gone)[0] < shell
        for label, m in (("by_recession", by), ("elsewhere", poured & ~by)):
            row[label] = {"shell": int(m.sum()),
                          "u2": float((u[m] ** 2).mean()) if m.any() else None}
        rows.append(row)
        before = (ids, xs)
    return rows


def show(value, fmt):
    return "-" if value is None else format(value, fmt)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("runs", nargs="+")
    ap.add_argument("--h", type=float, default=0.0072, help="the fluid's support radius (m)")
    ap.add_argument("--shell", type=float, default=0.0036, help="shell width D (m)")
    ap.add_argument("--json")
    a = ap.parse_args()
    out = {}
    for run in a.runs:
        rows = profile(run, a.h, a.shell)
        out[run] = rows
        print(f"== {run}")
        print("   t (s)  solid | poured: n  d(mm) shell  u(m/s) u2     p(Pa) | dissolved: n  d(mm) shell  u2     p(Pa) | by: n  u2  | else: n  u2")
        for r in rows:
            P, D = r["poured"], r["dissolved"]
            print(f"  {r['time']:6.3f} {r['solid']:6d} | {P['n']:6d} {show(P['d_mm'], '5.2f')} "
                  f"{P['shell']:5d} {show(P['u'], '6.3f')} {show(P['u2'], '6.4f')} "
                  f"{show(P['p'], '7.0f')} | {D['n']:6d} {show(D['d_mm'], '5.2f')} {D['shell']:5d} "
                  f"{show(D['u2'], '6.4f')} {show(D['p'], '7.0f')} | "
                  f"{r['by_recession']['shell']:5d} {show(r['by_recession']['u2'], '6.4f')} | "
                  f"{r['elsewhere']['shell']:5d} {show(r['elsewhere']['u2'], '6.4f')}")
    if a.json:
        with open(a.json, "w") as f:
            json.dump(out, f, indent=1)


if __name__ == "__main__":
    main()
