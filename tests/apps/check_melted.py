"""Checks a short melting run: solid particles melted into fluid, none lost, nothing non-finite.

usage: /usr/bin/python3 check_melted.py RUN_FOLDER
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
    fluid0 = int(np.count_nonzero(first.select("fluid")))
    fluid1 = int(np.count_nonzero(last.select("fluid")))
    ok = 0 < solid0 - solid1 == fluid1 - fluid0 and np.all(np.isfinite(last["position"]))
    print(f"{solid0 - solid1} of {solid0} solid particles melted by t = {last.time:.3f} s "
          f"(fluid {fluid0} -> {fluid1})")
    sys.exit(0 if ok else 1)
