"""The remaining solid volume of one run against time (scripts/dissolution-curves.py and
scripts/resolution-ensemble.py read runs through it).

curve(FOLDER or FOLDER:NAME) -> (times, fraction left). Each solid particle stands for V / N
of its solid, so the remaining volume fraction is the fraction of its particles still solid.
The folder's dissolution.csv (the dissolution plugin's log, written even without writers) is
read when present, else particles.h5; the first solid of the scene, or the solid NAME.
"""
import csv
import os

import h5py
import numpy as np

SOLID = 2


def curve(folder):
    folder, _, name = folder.partition(":")
    log = f"{folder}/dissolution.csv"
    if os.path.exists(log):
        with open(log) as f:
            rows = list(csv.DictReader(f))
        key = f"{name}_fraction" if name else next(k for k in rows[0] if k.endswith("_fraction"))
        return (np.array([float(r["time_s"]) for r in rows]),
                np.array([float(r[key]) for r in rows]))
    times, left = [], []
    with h5py.File(f"{folder}/particles.h5", "r") as f:
        steps = sorted(k for k in f if k.startswith("step_"))
        first = None
        for name in steps:
            g = f[name]
            n = int(np.count_nonzero(g["phase"][()] == SOLID))
            first = n if first is None else first
            times.append(float(g.attrs["time"]))
            left.append(n / first if first else 0.0)
    return np.array(times), np.array(left)
