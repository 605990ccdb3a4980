# Eq. 3's approach speed on a coarse and a fine sampling of one sphere, for imposed flows.
# The fluid's positions, masses and densities are those of session 8's still-water tank
# (../../session8_cpu/submerged_sphere/scene.yaml, settled 0.3 s); its velocities are set
# here: "sliding" U (e - (e.n) n) along the surface (no normal component: a smooth surface
# would see no approach), "impinging" -U n (straight in), and "uniform" U e, with U = 1 m/s,
# e = x, n the outward normal of the sphere at the fluid particle. For each sampling:
#   A = sum_s V_s sum_f V_f W(x_s - x_f)   and   B / A = <1/2 |v_l|^2>_W  (Eq. 2, 3; unit
# direction, eps omitted), V_s = the sphere's volume / N.
# usage: /usr/bin/python3 analyse.py FOLDER  (FOLDER/n8538, FOLDER/n22274 from
#   solvo run scene.yaml --set solids.0.count=N --out FOLDER/nN)
import sys

import h5py
import numpy as np
from scipy.spatial import cKDTree

h = 0.0072
c = np.array([0.0612, 0.05, 0.0612])
R = 0.03
e = np.array([1.0, 0.0, 0.0])


def poly6(r2):
    return np.where(r2 < h * h, (h * h - r2) ** 3, 0) * 315 / (64 * np.pi * h**9)


for n in (8538, 22274):
    with h5py.File(f"{sys.argv[1]}/n{n}/particles.h5", "r") as f:
        s = f[sorted((k for k in f if k.startswith("step_")), key=lambda k: f[k].attrs["time"])[-1]]
        x = s["position"][()].astype(float)
        ph = s["phase"][()]
        vol = (s["mass"][()] / np.where(s["density"][()] > 0, s["density"][()], np.inf)).astype(float)
    fl = np.where(ph == 0)[0]
    xs = x[ph == 2]
    Vs = 4 / 3 * np.pi * R**3 / n
    nf = x[fl] - c
    nf /= np.linalg.norm(nf, axis=1)[:, None]
    flows = {
        "sliding": e[None, :] - (nf @ e)[:, None] * nf,
        "impinging": -nf,
        "uniform": np.repeat(e[None, :], len(fl), axis=0),
    }
    tree = cKDTree(x[fl])
    pairs = tree.query_ball_point(xs, h)
    out = [f"n {n}:"]
    A = 0.0
    B = {k: 0.0 for k in flows}
    for a, idx in enumerate(pairs):
        if not idx:
            continue
        idx = np.array(idx)
        r = xs[a] - x[fl[idx]]
        r2 = (r * r).sum(1)
        w = vol[fl[idx]] * poly6(r2)
        A += Vs * w.sum()
        u = r / np.sqrt(np.maximum(r2, 1e-30))[:, None]
        for k, v in flows.items():
            vl = np.maximum((v[idx] * u).sum(1), 0)
            B[k] += Vs * 0.5 * (w * vl * vl).sum()
    out.append(f"A {A * 1e6:.3f} cm^3")
    out += [f"{k} B/A {B[k] / A:.4f} m^2/s^2" for k in flows]
    print("  ".join(out))
