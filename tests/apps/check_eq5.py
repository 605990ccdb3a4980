"""The reduced Fig. 13 study (data/studies/eq5_small.yaml) through solvo sweep and calibrate.

usage: check_eq5.py SOLVO STUDY FOLDER
1. All 15 members (sphere, cube, spiky cube x 5 activation energies) complete and every
   solid dissolves to 1 % within the run (the forcing keeps the water moving).
2. The recorded surface areas (solvo's meshing of each shape) are in the paper's ratio
   4.83 : 6.00 : 8.20 within 1.5 % (measured against the cube: sphere +0.1 %, spiky -0.7 %).
3. For every shape the largest E0 takes more than twice as long as the smallest (measured
   2.5 to 2.8 times): the trend that Eq. 5 fits.
4. solvo calibrate fits the table: alpha > 0 with its 95 % interval clear of 0.
"""
import csv
import json
import os
import shutil
import subprocess
import sys

solvo, study, folder = sys.argv[1:4]
shutil.rmtree(folder, ignore_errors=True)
failures = 0


def expect(ok, what):
    global failures
    failures += not ok
    print(("ok: " if ok else "FAILED: ") + what)


p = subprocess.run([solvo, "sweep", study, "--out", folder, "-j", "2"], capture_output=True,
                   text=True)
print(p.stderr[-1500:])
expect(p.returncode == 0, f"the sweep exits 0 (got {p.returncode})")
rows = list(csv.DictReader(open(os.path.join(folder, "results.csv"))))
expect(len(rows) == 15 and all(r["status"] == "ok" for r in rows), "15 members ok")
reached = [r for r in rows if r["dissolution_time"] not in ("", "not reached")]
expect(len(reached) == 15, f"{len(reached)} of 15 solids dissolve to 1 %")
# The dissolution plugin's own measure (Plugin::measure): what is left when the run ends,
# at most the 1 % the dissolution time is taken at.
left = [float(r.get("dissolution.remaining_fraction") or "nan") for r in rows]
expect(all(0 <= f <= 0.01 for f in left),
       f"dissolution.remaining_fraction in [0, 0.01] for every member ({min(left)} .. {max(left)})")
area = {r["shape"]: float(r["surface_area"]) for r in rows}
for shape, ratio in (("sphere", 4.83 / 6.0), ("spiky_cube", 8.2 / 6.0)):
    got = area[shape] / area["cube"]
    expect(abs(got / ratio - 1) < 0.015, f"area {shape} / cube = {got:.4f} (paper {ratio:.4f})")
for shape in ("sphere", "cube", "spiky_cube"):
    t = sorted((float(r["activation_energy"]), float(r["dissolution_time"]))
               for r in reached if r["shape"] == shape)
    if len(t) == 5:
        expect(t[-1][1] > 2 * t[0][1], f"{shape}: T from {t[0][1]} s to {t[-1][1]} s")
fit_path = os.path.join(folder, "fit.json")
p = subprocess.run([solvo, "calibrate", os.path.join(folder, "results.csv"), "--out", fit_path],
                   capture_output=True, text=True)
print(p.stdout + p.stderr)
expect(p.returncode == 0, "calibrate fits the table")
if p.returncode == 0:
    f = json.load(open(fit_path))["beta_free"]
    expect(f["alpha"] - f["alpha_ci95"] > 0, f"alpha = {f['alpha']:.0f} +- {f['alpha_ci95']:.0f}")
sys.exit(1 if failures else 0)
