"""check_poiseuille.py OUT: Poiseuille flow (data/scenes/poiseuille.yaml) against Morris,
Fox & Zhu 1997's solution for plates at y = 0 and y = L driven from rest by a body force F:

  u(y, t) = F y (L - y) / (2 nu)
            - sum_n 4 F L^2 / (nu pi^3 (2n+1)^3) sin((2n+1) pi y / L) exp(-(2n+1)^2 pi^2 nu t / L^2)

Each output's fluid particles are binned by y into 20 layers of one spacing; the layer means
of u_x are compared with u at the layers' mean y. Error: L2 over the layers, relative to the
steady centre velocity u0 = F L^2 / (8 nu). Checks:
- steady profile (the last output, t = 0.99 s = 0.99 L^2 / nu, where the slowest mode has
  decayed to 6e-5 of u0): L2 error within 2 % (the issue's goal);
- start-up, at t = 0.0225, 0.045, 0.1125 and 0.225 s (Morris's Fig. 3): L2 error within 2 %.
Prints every figure; with SOLVO_TEST_CSV_DIR set, writes poiseuille.csv (t, y, u_sph, u_exact)
for scripts/erosion-plots.py. Exit 1 when a check fails.
"""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "python"))
import solvo_analysis as sa  # noqa: E402 (docs/analysis.md)

F, L, nu = 1.0e-4, 1.0e-3, 1.0e-6
u0 = F * L * L / (8 * nu)
layers = 20


def exact(y, t):
    u = F * y * (L - y) / (2 * nu)
    for n in range(200):
        k = 2 * n + 1
        u -= (4 * F * L * L / (nu * np.pi**3 * k**3) * np.sin(k * np.pi * y / L)
              * np.exp(-k * k * np.pi**2 * nu * t / (L * L)))
    return u


run = sa.open_run(sys.argv[1])
failures, rows = [], []
checked = {0.0225: "start-up", 0.045: "start-up", 0.1125: "start-up", 0.225: "start-up"}
last = run.step(-1)
for s in run:
    t = s.time
    label = next((v for k, v in checked.items() if abs(k - t) < 1e-6), None)
    if s.name == last.name:
        label = "steady"
    if label is None:
        continue
    fluid = s.select("fluid")
    y, u = s["position"][fluid][:, 1], s["velocity"][fluid][:, 0]
    k = np.clip((y / (L / layers)).astype(int), 0, layers - 1)
    ym = np.array([y[k == i].mean() for i in range(layers)])
    um = np.array([u[k == i].mean() for i in range(layers)])
    ue = exact(ym, t)
    err = float(np.sqrt(np.mean((um - ue) ** 2)) / u0)
    rows += [(t, a, b, c) for a, b, c in zip(ym, um, ue)]
    print(f"t = {t:.4f} s ({label}): centre {um[layers // 2 - 1:layers // 2 + 1].mean() / u0:.4f} u0 "
          f"(exact {ue[layers // 2 - 1:layers // 2 + 1].mean() / u0:.4f}), L2 error {100 * err:.2f} % of u0")
    if err > 0.02:
        failures.append(f"t = {t:.4f} s: L2 error {100 * err:.2f} % of u0 > 2 %")
csv_dir = os.environ.get("SOLVO_TEST_CSV_DIR")
if csv_dir:
    with open(os.path.join(csv_dir, "poiseuille.csv"), "w") as f:
        f.write("t,y,u_sph,u_exact\n")
        for r in rows:
            f.write(",".join(f"{v:.9g}" for v in r) + "\n")
if failures:
    print("FAILED:\n  " + "\n  ".join(failures))
    sys.exit(1)
print("poiseuille: all checks passed")
