"""Checks a short sphere-pour run: solid particles dissolved, none lost, nothing non-finite.

usage: /usr/bin/python3 check_pour.py RUN_FOLDER
"""
import sys

import h5py
import numpy as np

with h5py.File(f"{sys.argv[1]}/particles.h5", "r") as f:
    steps = sorted(k for k in f if k.startswith("step_"))
    first, last = f[steps[0]], f[steps[-1]]
    solid0 = int(np.count_nonzero(first["phase"][()] == 2))
    solid1 = int(np.count_nonzero(last["phase"][()] == 2))
    dissolved = int(np.count_nonzero(last["dissolved_at"][()] >= 0))
    ok = True
    if not (0 < solid0 - solid1 == dissolved):
        print(f"FAIL: {solid0} solid particles at start, {solid1} at the end, {dissolved} dissolved")
        ok = False
    if last["position"].shape[0] != first["position"].shape[0]:
        print("FAIL: the particle count changed")
        ok = False
    if not np.all(np.isfinite(last["position"][()])) or not np.all(np.isfinite(last["excitation"][()])):
        print("FAIL: non-finite values")
        ok = False
    print(f"{solid0 - solid1} of {solid0} solid particles dissolved by t = {last.attrs['time']:.3f} s")
    sys.exit(0 if ok else 1)
