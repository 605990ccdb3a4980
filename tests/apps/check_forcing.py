"""forcing against momentum balance (tests/apps/forcing_block.yaml: no gravity, no wall
within reach, so only the forcing changes the fluid's momentum).

usage: check_forcing.py SOLVO SCENE OUT
1. acceleration a = 1 m/s^2 everywhere for t = 0.1 s: the mean velocity is a t = 0.1 m/s.
   Tolerance 0.5 %: the pair forces cancel to float rounding, but the artificial
   viscosity and the pressure terms are summed in float32 over 1 000 particles and 100 steps.
2. the same only in the region x < 0.15 m (a box over the block's lower half in x): the
   momentum grows by a t times the fluid mass in the region. The plane lies between two
   layers of particles, 5 mm from each, and the forced half moves at most a t^2 / 2 = 5 mm
   in 0.1 s, so the region keeps its five layers: mean 0.05 m/s, within 2 % (a layer that
   crossed early would add 20 %).
3. no constant acceleration, a drive to u = 0.1 m/s with tau = 0.01 s: <v>' = (u - <v>)/tau
   gives <v>(t) = u (1 - exp(-t / tau)) = 0.09995 at t = 0.1 s; within 0.5 % (the drive
   reads the mean at the start of each step, explicit Euler with dt / tau about 0.04, whose
   lag has decayed with the rest by t = 10 tau).
"""
import subprocess
import sys

import h5py
import numpy as np

solvo, scene, out = sys.argv[1:4]


def mean_velocity(extra, name):
    folder = f"{out}/{name}"
    subprocess.run([solvo, "run", scene, "--quiet", "--out", folder] + extra, check=True)
    with h5py.File(f"{folder}/particles.h5") as f:
        steps = sorted(k for k in f if k.startswith("step_"))
        g = f[steps[-1]]
        fluid = g["phase"][()] == 0
        return g.attrs["time"], g["velocity"][()][fluid].mean(axis=0)


failures = 0


def check(name, got, want, tol):
    global failures
    ok = abs(got - want) <= tol * abs(want)
    failures += not ok
    print(f"{name}: {got:.6g} against {want:.6g} ({100 * (got / want - 1):+.2f} %, "
          f"tolerance {100 * tol:.1f} %) {'ok' if ok else 'FAILED'}")


t, v = mean_velocity([], "everywhere")
check("everywhere", v[0], 1.0 * t, 0.005)
t, v = mean_velocity(["--set", "phenomena.0.region={type: box, size: [0.2, 0.4, 0.4], "
                      "translate: [0.05, 0.15, 0.15]}"], "region")
check("in the region x < 0.15 m", v[0], 0.5 * 1.0 * t, 0.02)
t, v = mean_velocity(["--set", "phenomena.0.acceleration=[0, 0, 0]",
                      "--set", "phenomena.0.target_velocity=[0.1, 0, 0]",
                      "--set", "phenomena.0.relaxation_time=0.01"], "drive")
check("driven to 0.1 m/s", v[0], 0.1 * (1 - np.exp(-t / 0.01)), 0.005)
sys.exit(1 if failures else 0)
