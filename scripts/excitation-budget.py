"""Where a solid's excitation comes from: Eq. 2's sums recomputed from a run's particles.h5.

usage: python3 scripts/excitation-budget.py RUN [RUN ...] [--h H] [--e0 E0] [--json OUT]

Each RUN is an output folder written with the hdf5 writer and at least the fields id, phase,
velocity, volume_mass, mass, density and excitation (position is always written); with
origin too, the share of B that comes from fluid that was solid is printed as well. For every
output after the first, over the solid particles (a fixed solid: v_s = 0, no spin):

  A = sum_s V_s sum_f (m_f / rho_f) W(x_s - x_f)          the fluid the solid's kernels see
  B = sum_s V_s 1/2 sum_f (m_f / rho_f) (|v_l| + eps)^2 W  Eq. 2 / m_vs, times V_s
  B / A                                                   the squared speed Eq. 2 weighs
  P = sum_s V_s (E_s(t) - E_s(t_prev)) / (e0 m_vs) / dt    progress towards E0 per second
    = sum_s (E_s(t) - E_s(t_prev)) / (e0 rho_s) / dt      (from the excitation column)

with V_s = m_vs / rho_s (rho_s the scene's solid density, 1200 kg/m^3 here), W the
poly6 kernel of support H (the fluid's h) and |v_l| Eq. 3 with the unit direction. A and B
are per step; P is what the run accumulated between outputs over the particles solid at
the last output (until they detach). Volumes are in cm^3.
"""
import json
import math
import sys

import numpy as np
from particles_h5 import fluid_near, outputs

EPS = 1e-5


def poly6(r2, h):
    return np.where(r2 < h * h, 315.0 / (64.0 * math.pi * h**9) * (h * h - r2) ** 3, 0.0)


def budget(folder, h, e0, rho_s):
    rows = []
    prev = None
    for g in outputs(folder):
        t = g.time
        ids = g["id"][()]
        x = g["position"][()].astype(np.float64)
        v = g["velocity"][()].astype(np.float64)
        solid = g.select("solid")
        # Every particle's excitation (a detached one keeps the E_s it had): what the
        # particles solid at the last output gained since, until they detached too.
        exc_all = dict(zip(ids.tolist(), g["excitation"][()].tolist()))
        exc = {k: exc_all[k] for k in ids[solid].tolist()}
        mvs = g["volume_mass"][()][solid].astype(np.float64)
        row = {"time": t, "solid": int(solid.sum())}
        if prev is not None and solid.any():
            xs = x[solid]
            fluid = fluid_near(g, x, xs, h)
            rho = g["density"][()]
            xf, vf = x[fluid], v[fluid]
            # Fluid that was solid (origin > 0, when the run wrote the column) apart.
            dissolved = g["origin"][()][fluid] > 0 if "origin" in g else np.zeros(len(xf), bool)
            vol_f = (g["mass"][()][fluid] / rho[fluid]).astype(np.float64)
            a = np.zeros(len(xs))
            b = np.zeros(len(xs))
            b_dissolved = np.zeros(len(xs))
            for lo in range(0, len(xs), 128):
                r = xs[lo : lo + 128, None, :] - xf[None, :, :]  # x_s - x_f
                r2 = (r * r).sum(axis=2)
                w = poly6(r2, h) * vol_f[None, :]
                vl = np.maximum(-(vf[None, :, :] * r).sum(axis=2) / np.sqrt(np.maximum(r2, 1e-30)), 0)
                a[lo : lo + 128] = w.sum(axis=1)
                b[lo : lo + 128] = 0.5 * (w * (vl + EPS) ** 2).sum(axis=1)
                b_dissolved[lo : lo + 128] = 0.5 * (w * (vl + EPS) ** 2)[:, dissolved].sum(axis=1)
            vs = mvs / rho_s
            gained = sum(exc_all[k] - e for k, e in prev[1].items() if k in exc_all)
            progress = gained / (e0 * rho_s) / (t - prev[0])
            row.update(
                seen=int((a > 1e-3).sum()),
                A_cm3=float((vs * a).sum() * 1e6),
                B_cm3_m2s2=float((vs * b).sum() * 1e6),
                speed2=float((vs * b).sum() / max((vs * a).sum(), 1e-30)),
                B_dissolved_share=float((vs * b_dissolved).sum() / max((vs * b).sum(), 1e-30)),
                P_cm3_per_s=float(progress * 1e6),
            )
        prev = (t, exc)
        rows.append(row)
    return rows


def main(argv):
    h, e0, out, runs = 0.0072, 30.0, None, []
    it = iter(argv)
    for a in it:
        if a == "--h":
            h = float(next(it))
        elif a == "--e0":
            e0 = float(next(it))
        elif a == "--json":
            out = next(it)
        else:
            runs.append(a)
    rho_s = 1200.0
    result = {}
    for run in runs:
        rows = budget(run, h, e0, rho_s)
        result[run] = rows
        print(f"== {run}")
        print("  t (s)  solid  seen   A (cm^3)   B/A (m^2/s^2)  P (cm^3/s)  B from dissolved")
        for r in rows:
            if "A_cm3" in r:
                print(f"  {r['time']:.3f} {r['solid']:6d} {r['seen']:5d} {r['A_cm3']:10.3f} "
                      f"{r['speed2']:14.3f} {r['P_cm3_per_s']:11.2f} {r['B_dissolved_share']:10.3f}")
    if out:
        with open(out, "w") as f:
            json.dump(result, f, indent=1)


if __name__ == "__main__":
    main(sys.argv[1:])
