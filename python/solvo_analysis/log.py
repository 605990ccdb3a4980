"""The dissolution plugin's log, dissolution.csv: each solid's remaining particles and volume
fraction per output time (header: time_s, NAME_particles, NAME_fraction, ...)."""
import csv
import os

import numpy as np

from .errors import LayoutError, NotARunError
from .measures import RemainingSolid


def read_dissolution_log(path):
    """RemainingSolid from a dissolution.csv (PATH: the file or its run folder)."""
    if os.path.isdir(path):
        path = os.path.join(path, "dissolution.csv")
    if not os.path.isfile(path):
        raise NotARunError(f"{path}: missing (the dissolution plugin writes it; a run without "
                           f"the plugin, or `log: \"\"`, has none)")
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    if not rows or not rows[0] or rows[0][0] != "time_s":
        raise LayoutError(f"{path}:1: header does not start with time_s")
    head = rows[0]
    names = [h[: -len("_particles")] for h in head[1::2] if h.endswith("_particles")]
    if len(head) != 1 + 2 * len(names) or any(head[2 + 2 * i] != f"{n}_fraction"
                                              for i, n in enumerate(names)):
        raise LayoutError(f"{path}:1: header is not time_s,NAME_particles,NAME_fraction,...")
    data = []
    for i, row in enumerate(rows[1:], start=2):
        if len(row) != len(head):
            raise LayoutError(f"{path}:{i}: {len(row)} cells, the header has {len(head)}")
        data.append([float(v) for v in row])
    data = np.array(data, dtype=float).reshape(-1, len(head))
    return RemainingSolid(times=data[:, 0], names=names,
                          particles=data[:, 1::2].astype(np.int64), fraction=data[:, 2::2],
                          source=path)
