"""The remaining solid volume of one run against time (scripts/dissolution-curves.py and
scripts/resolution-ensemble.py read runs through it).

curve(FOLDER or FOLDER:NAME) -> (times, fraction left). Each solid particle stands for V / N
of its solid, so the remaining volume fraction is the fraction of its particles still solid.
The folder's dissolution.csv (the dissolution plugin's log, written even without writers) is
read when present, else particles.h5; the first solid of the scene, or the solid NAME.
"""
import csv
import os

import numpy as np
from particles_h5 import SOLID, outputs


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
    first = None
    for g in outputs(folder):
        n = int(np.count_nonzero(g["phase"][()] == SOLID))
        first = n if first is None else first
        times.append(float(g.attrs["time"]))
        left.append(n / first if first else 0.0)
    return np.array(times), np.array(left)
