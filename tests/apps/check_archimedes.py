"""Checks of the Archimedes scenes' runs (ctest -L validation: validation.archimedes).

usage: /usr/bin/python3 check_archimedes.py FLOATING_RUN SINKING_RUN
Floating cube (density ratio 0.5, 1 cm fluid, solid_volume: particle):
- it floats: the submerged volume fraction over the last 0.5 s (scripts/archimedes.py) lies
  within 9 % of Archimedes' value, the body's mass (its volume masses, written by the run)
  over rho0 V, 0.500. The fraction converges from below at first order (docs/validation.md:
  -6.8 % at this spacing, within the 3 % goal from 4 mm on, on an H100); 9 % guards the
  1 cm figure, it is not the 3 % goal, which needs the finer runs;
- it leaves the flat attitude, which is unstable for density ratios between 0.21 and 0.79
  (metacentric height below zero): its particles span more than 9 cm vertically (8 cm flat).
Sinking cube (ratio 1.5): it goes down to the floor: its lowest particle ends within two
fluid spacings of the floor (with particle volumes it rests on the floor, its lowest
particles 0.2 mm past the floor's face at 2 s) and its centre below half the water's depth.
"""
import os
import re
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "python"))
import solvo_analysis as sa  # noqa: E402 (docs/analysis.md)

floating, sinking = sys.argv[1], sys.argv[2]
here = os.path.dirname(os.path.abspath(__file__))
script = os.path.join(here, "..", "..", "scripts", "archimedes.py")
out = subprocess.run([sys.executable, script, floating, "0.08", "0.01"], check=True,
                     capture_output=True, text=True).stdout
print(out, end="")
fraction = float(re.search(r"last 0.5 s: ([0-9.]+)", out).group(1))
expected = float(re.search(r"over rho0 V\): ([0-9.]+)", out).group(1))
height = float(re.findall(r"body height ([0-9.]+)", out)[-1])
failures = []
if abs(expected - 0.5) > 0.005:
    failures.append(f"floating: the body's mass is {expected:.4f} rho0 V, not the scene's 0.5")
if abs(fraction / expected - 1) > 0.09:
    failures.append(f"floating: submerged fraction {fraction:.3f}, more than 9 % from {expected:.3f}")
if height <= 0.09:
    failures.append(f"floating: body height {height:.4f} m, still flat (unstable at ratio 0.5)")
with sa.open_run(sinking) as run:
    last = run.step(-1)
    solid = last["position"][last.select("solid")]
    lowest, centre = float(solid[:, 1].min()), float(solid[:, 1].mean())
    time = last.time
print(f"sinking: lowest particle {lowest:.4f} m, centre {centre:.4f} m at t = {time:.2f} s")
if lowest > 0.02:
    failures.append(f"sinking: lowest particle {lowest:.4f} m above the floor (> 2 spacings)")
if centre > 0.075:
    failures.append(f"sinking: centre at {centre:.4f} m, not below half the depth")
for line in failures:
    print("FAIL:", line)
sys.exit(1 if failures else 0)
