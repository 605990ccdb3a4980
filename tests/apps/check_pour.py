"""Checks a short sphere-pour run: solid particles dissolved, none lost, nothing non-finite.

usage: /usr/bin/python3 check_pour.py RUN_FOLDER
"""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "python"))
import solvo_analysis as sa  # noqa: E402 (docs/analysis.md)

with sa.open_run(sys.argv[1]) as run:
    first, last = run.step(0), run.step(-1)
    solid0 = int(np.count_nonzero(first.select("solid")))
    solid1 = int(np.count_nonzero(last.select("solid")))
    dissolved = int(np.count_nonzero(last["dissolved_at"] >= 0))
    ok = True
    if not (0 < solid0 - solid1 == dissolved):
        print(f"FAIL: {solid0} solid particles at start, {solid1} at the end, {dissolved} dissolved")
        ok = False
    if len(last["position"]) != len(first["position"]):
        print("FAIL: the particle count changed")
        ok = False
    if not np.all(np.isfinite(last["position"])) or not np.all(np.isfinite(last["excitation"])):
        print("FAIL: non-finite values")
        ok = False
    print(f"{solid0 - solid1} of {solid0} solid particles dissolved by t = {last.time:.3f} s")
    sys.exit(0 if ok else 1)
