"""check_hydrostatic.py OUT: the hydrostatic tank (data/scenes/hydrostatic.yaml, 2 s, outputs
every 4 ms) against p = rho0 g (H - y).

Time-averaged pressure per 2 cm layer over the last 0.5 s (outputs 4 ms apart average the
tank's acoustic ringing, period about 4 H / c = 0.04 s). Checks, with the measured values in
docs/validation.md:
- no fluid particle leaves the tank, at any output;
- the walls carry the fluid's weight: vertical reaction / M g within 1 % (measured 1.002);
- every layer within 2 % of rho0 g H, the goal (measured: within 0.5 % on 2 CPU cores);
- the kinetic energy decays: its mean over the last 0.5 s at most 15 % of its peak (the
  lattice settling, 0.05-0.08 J at 0.1-0.2 s; measured 7 %). It levels off there, from 0.5 s
  on, at about 5e-3 J (rms speed 3.4 cm/s, 0.2 % of the speed of sound): the weakly
  compressible fluid's acoustic noise, which this check does not ask to vanish.
Exit 1 with the figures when a check fails.
"""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "python"))
import solvo_analysis as sa  # noqa: E402 (docs/analysis.md)

g, rho0, H = 9.81, 1000.0, 0.2
lo_box, hi_box = np.array([0, 0, 0]), np.array([0.2, 0.3, 0.2])
run = sa.open_run(sys.argv[1])
end = run.step(-1).time
layers = np.arange(0, H, 0.02)
profiles, reaction, ke, ke_late, failures = [], [], [], [], []
weight = 0.0
for s in run:
    t = s.time
    fluid = s.select("fluid")
    x, v, m = s["position"][fluid], s["velocity"][fluid], s["mass"][fluid]
    outside = np.any((x < lo_box - 1e-6) | (x > hi_box + 1e-6), axis=1)
    if outside.any():
        failures.append(f"t = {t}: {int(outside.sum())} fluid particles outside the tank")
    e = 0.5 * float(np.sum(m * np.sum(v * v, axis=1)))
    ke.append(e)
    if t < end - 0.5:
        continue
    ke_late.append(e)
    weight = g * float(m.sum())
    reaction.append(-float(s["boundary_force"][s.select("boundary"), 1].sum()))
    y, p = x[:, 1], s["pressure"][fluid]
    profiles.append([p[(y >= lo) & (y < lo + 0.02)].mean() for lo in layers])
err = 100 * (np.mean(profiles, axis=0) - rho0 * g * (H - (layers + 0.01))) / (rho0 * g * H)
ratio = np.mean(reaction) / weight
print("layers, bottom to top, % of rho0 g H:", " ".join(f"{e:+.1f}" for e in err))
print(f"walls' vertical reaction / weight: {ratio:.4f}; kinetic energy: peak {max(ke):.3g} J, "
      f"last 0.5 s mean {np.mean(ke_late):.3g} J, at most {max(ke_late):.3g} J")
if abs(ratio - 1) > 0.01:
    failures.append(f"walls carry {ratio:.4f} of the weight (1 within 1 %)")
if np.any(np.abs(err) > 2):
    failures.append("a layer is off by more than 2 % of rho0 g H")
if np.mean(ke_late) > 0.15 * max(ke):
    failures.append(f"the kinetic energy does not decay: {np.mean(ke_late):.3g} J in the last "
                    f"0.5 s, more than 15 % of its peak {max(ke):.3g} J")
for line in failures:
    print("FAIL:", line)
sys.exit(1 if failures else 0)
