"""Plots for docs/validation.md from real runs (see scripts/validate.sh).

usage: python3 scripts/validation-plots.py HYDROSTATIC_OUT MARTIN_MOYCE_OUT[,MORE...] FIGURES_DIR
"""
import os
import sys

import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

here = os.path.dirname(os.path.abspath(__file__))
hydro, mm_runs, figures = sys.argv[1], sys.argv[2].split(","), sys.argv[3]
os.makedirs(figures, exist_ok=True)
g, rho0 = 9.81, 1000.0


def steps(path):
    f = h5py.File(os.path.join(path, "particles.h5"), "r")
    return f, sorted(k for k in f if k.startswith("step_"))


# Hydrostatic tank: time-averaged pressure per 2 cm layer over the last 0.5 s, and KE(t).
f, names = steps(hydro)
H = 0.2
ke, t = [], []
for k in names:
    s = f[k]
    fluid = s["phase"][()] == 0
    v, m = s["velocity"][()][fluid], s["mass"][()][fluid]
    ke.append(0.5 * float(np.sum(m * np.sum(v * v, axis=1))))
    t.append(float(s.attrs["time"]))
layers = np.arange(0, H, 0.02)
profiles = []
end = float(f[names[-1]].attrs["time"])
reaction, weight = [], 0.0
for k in names:
    s = f[k]
    if float(s.attrs["time"]) < end - 0.5:
        continue
    phase = s["phase"][()]
    reaction.append(-float(s["boundary_force"][()][phase == 1, 1].sum()))
    weight = 9.81 * float(s["mass"][()][phase == 0].sum())
    fluid = s["phase"][()] == 0
    y, p = s["position"][()][fluid][:, 1], s["pressure"][()][fluid]
    profiles.append([p[(y >= lo) & (y < lo + 0.02)].mean() for lo in layers])
p_mean = np.mean(profiles, axis=0)
yc = layers + 0.01
fig, ax = plt.subplots(1, 2, figsize=(10, 4))
ax[0].plot(rho0 * g * (H - yc), yc, "k-", label=r"$\rho_0 g (H - y)$")
ax[0].plot(p_mean, yc, "o", label="wcsph, layer means (last 0.5 s, every 4 ms)")
ax[0].set_xlabel("pressure [Pa]")
ax[0].set_ylabel("height y [m]")
ax[0].legend()
ax[0].set_title("hydrostatic tank")
ax[1].semilogy(t, np.maximum(ke, 1e-12))
ax[1].set_xlabel("t [s]")
ax[1].set_ylabel("kinetic energy [J]")
ax[1].set_title("kinetic energy")
fig.tight_layout()
fig.savefig(os.path.join(figures, "hydrostatic.png"), dpi=110)
err = 100 * (p_mean - rho0 * g * (H - yc)) / (rho0 * g * H)
print("hydrostatic: error per layer (% of rho0 g H), bottom to top:", " ".join(f"{e:+.1f}" for e in err))
print(f"hydrostatic: walls' vertical reaction / fluid weight, mean over the last 0.5 s: "
      f"{np.mean(reaction) / weight:.4f} ({len(reaction)} outputs)")

# Martin & Moyce: surge front against the experiment.
csv = os.path.join(here, "..", "..", "shared", "validation", "martin_moyce_1952_surge_front.csv")
exp = np.array([[float(v) for v in line.split(",")] for line in open(csv) if line[0].isdigit()])
fig, ax = plt.subplots(figsize=(6, 4))
ax.plot(exp[:, 0], exp[:, 1], "ks", label="Martin & Moyce 1952")
for run in mm_runs:
    a = 0.05715
    fr, names = steps(run)
    T, Z, Zp = [], [], []
    d = None
    for k in names:
        s = fr[k]
        fluid = s["phase"][()] == 0
        x = s["position"][()][fluid]
        if d is None:
            d = 2 * x[:, 0].min()
        order = np.argsort(-x[:, 0])
        toe = next(x[i, 0] for i in order if np.count_nonzero(np.sum((x - x[i]) ** 2, 1) < (2 * d) ** 2) > 4)
        T.append(float(s.attrs["time"]) * np.sqrt(2 * g / a))
        Z.append((toe + d / 2) / a)
        Zp.append((np.percentile(x[:, 0], 99.5) + d / 2) / a)
    ax.plot(T, Z, "-", label=f"wcsph d = a/{a / d:.0f}, toe")
    ax.plot(T, Zp, "--", label=f"wcsph d = a/{a / d:.0f}, 99.5th percentile")
ax.set_xlim(0, 3.2)
ax.set_ylim(1, 4.2)
ax.set_xlabel(r"$T = t \sqrt{2g/a}$")
ax.set_ylabel(r"$Z = x / a$")
ax.legend(fontsize=8)
ax.set_title("dam break: surge front")
fig.tight_layout()
fig.savefig(os.path.join(figures, "martin_moyce.png"), dpi=110)
print("wrote", figures)
