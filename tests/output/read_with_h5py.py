"""Reads a run's particles.h5 with h5py, as a Python user would, and checks its layout.

usage: python3 read_with_h5py.py FOLDER STEPS PARTICLES END_TIME
"""
import sys

import h5py
import numpy as np

folder, steps, particles, end_time = sys.argv[1], int(sys.argv[2]), int(sys.argv[3]), float(sys.argv[4])
failures = []


def check(condition, message):
    if not condition:
        failures.append(message)


with h5py.File(f"{folder}/particles.h5", "r") as f:
    for key in ("scene", "solvo_version", "git_revision", "phase_values"):
        check(key in f.attrs, f"file attribute '{key}' missing")
    check(b"gravity_box" in bytes(f.attrs["scene"]), "the scene text is not stored")
    groups = sorted(k for k in f if k.startswith("step_"))
    check(len(groups) == steps, f"{len(groups)} step groups, expected {steps}")
    times = [float(f[g].attrs["time"]) for g in groups]
    check(times == sorted(times) and abs(times[0]) < 1e-12, f"times {times} not increasing from 0")
    check(abs(times[-1] - end_time) < 1e-12, f"last time {times[-1]}, expected {end_time}")
    first, last = f[groups[0]], f[groups[-1]]
    check(first["position"].shape == (particles, 3), f"position shape {first['position'].shape}")
    check(first["position"].attrs["unit"] == b"m" or first["position"].attrs["unit"] == "m", "position unit")
    check(last["velocity"].attrs["unit"] in (b"m/s", "m/s"), "velocity unit")
    check(np.all(first["phase"][()] == 0), "phase is not all fluid (0)")
    # Follow particle id 5 from the first step to the last by its stable id.
    i0 = int(np.nonzero(first["id"][()] == 5)[0][0])
    i1 = int(np.nonzero(last["id"][()] == 5)[0][0])
    x0, x1 = first["position"][i0], last["position"][i1]
    check(abs(x1[0] - x0[0] - 1.5 * end_time) < 1e-4 or x1[0] <= 1.0, "particle 5 did not move in x as thrown")
    check(int(last.attrs["step"]) > 0, "step attribute missing")
print(f"h5py read {steps} steps of {particles} particles: " + ("FAIL" if failures else "OK"))
if failures:
    print("\n".join("FAIL: " + m for m in failures))
    sys.exit(1)
