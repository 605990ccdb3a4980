"""Plots for docs/validation.md from real runs (see scripts/validate.sh).

usage: python3 scripts/validation-plots.py HYDROSTATIC_OUT MARTIN_MOYCE_OUT[,MORE...] FIGURES_DIR
"""
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
from particles_h5 import sa

here = os.path.dirname(os.path.abspath(__file__))
hydro, mm_runs, figures = sys.argv[1], sys.argv[2].split(","), sys.argv[3]
os.makedirs(figures, exist_ok=True)
g, rho0 = 9.81, 1000.0


# Hydrostatic tank: time-averaged pressure per 2 cm layer over the last 0.5 s, and KE(t).
run = sa.open_run(hydro)
H = 0.2
ke, t = [], []
for s in run:
    fluid = s.select("fluid")
    v, m = s["velocity"][fluid], s["mass"][fluid]
    ke.append(0.5 * float(np.sum(m * np.sum(v * v, axis=1))))
    t.append(s.time)
layers = np.arange(0, H, 0.02)
profiles = []
end = run.step(-1).time
reaction, weight = [], 0.0
for s in run:
    if s.time < end - 0.5:
        continue
    fluid = s.select("fluid")
    reaction.append(-float(s["boundary_force"][s.select("boundary"), 1].sum()))
    weight = 9.81 * float(s["mass"][fluid].sum())
    y, p = s["position"][fluid][:, 1], s["pressure"][fluid]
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
csv = os.path.join(here, "..", "data", "validation", "martin_moyce_1952_surge_front.csv")
exp = np.array([[float(v) for v in line.split(",")] for line in open(csv) if line[0].isdigit()])
fig, ax = plt.subplots(figsize=(6, 4))
ax.plot(exp[:, 0], exp[:, 1], "ks", label="Martin & Moyce 1952")
for run in mm_runs:
    a = 0.05715
    with sa.open_run(run) as r:
        front = sa.surge_front(r)  # the toe rule of scripts/validate-martin-moyce.py
        d = front.spacing
        Zp = [(np.percentile(s["position"][s.select("fluid")][:, 0], 99.5) + d / 2) / a for s in r]
    T, Z = front.times * np.sqrt(2 * g / a), front.front / a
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
