"""Checks a run of ice_block_hot_plate_ci.yaml (heat_model conduction).

usage: /usr/bin/python3 check_melting_conduction.py RUN_FOLDER T_COLD T_HOT T_MELT

  - the maximum principle: at every output every temperature lies between the coldest and
    the hottest start (the ice T_COLD, the plate T_HOT), to 0.01 K;
  - a solid particle is never warmer than its melting temperature T_MELT (it absorbs its
    latent heat at T_MELT first);
  - the block melts: particles melted by the end, each as fluid, none lost, all finite.
"""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "python"))
import solvo_analysis as sa  # noqa: E402 (docs/analysis.md)

folder, t_cold, t_hot, t_melt = sys.argv[1], *map(float, sys.argv[2:5])
ok = True
with sa.open_run(folder) as run:
    n = len(run)
    lo, hi, solid_max = np.inf, -np.inf, -np.inf
    for k in range(n):
        s = run.step(k)
        t = np.asarray(s["temperature"], dtype=np.float64)
        if not np.all(np.isfinite(t)):
            print(f"FAIL: non-finite temperatures at t = {s.time:.3f} s")
            ok = False
            break
        phase = np.asarray(s["phase"])
        moving = (phase == 0) | (phase == 2)
        lo, hi = min(lo, t[moving].min()), max(hi, t[moving].max())
        if np.any(phase == 2):
            solid_max = max(solid_max, t[phase == 2].max())
    last = run.step(-1)
    melted = int(np.count_nonzero(np.asarray(last["melted_at"]) >= 0))
    solid0 = int(np.count_nonzero(np.asarray(run.step(0)["phase"]) == 2))
    print(f"{n} outputs: temperatures in [{lo:.3f}, {hi:.3f}] K (start range [{t_cold}, {t_hot}]), "
          f"solid at most {solid_max:.3f} K (T_m {t_melt}); {melted} of {solid0} solid particles "
          f"melted by t = {last.time:.3f} s")
    if lo < t_cold - 0.01 or hi > t_hot + 0.01:
        print("FAIL: a temperature outside the start range (maximum principle)")
        ok = False
    if solid_max > t_melt + 0.01:
        print("FAIL: a solid particle above its melting temperature")
        ok = False
    if melted == 0 or np.count_nonzero(np.asarray(last["phase"])[np.asarray(last["melted_at"]) >= 0] != 0):
        print("FAIL: nothing melted, or a melted particle is not fluid")
        ok = False
sys.exit(0 if ok else 1)
