"""Checks a run of ice_block_flux_plate.yaml (heat_model conduction, a fixed-flux heater).

usage: /usr/bin/python3 check_melting_flux.py RUN_FOLDER Q AREA T_MELT

  - the energy budget: the other walls are adiabatic, so at every output the enthalpy of ice
    and water, H = sum_fluid m e + sum_solid m_s e, has grown by Q * AREA * t since the start,
    to 1e-6 of H and 1e-4 of the gain (float enthalpies accumulate their rounding);
    m_s, the mass a solid particle melts into, is read off the melted particles (one solid);
  - a solid particle is never warmer than its melting temperature T_MELT;
  - the block melts: particles melted by the end, each as fluid, all finite.
"""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "python"))
import solvo_analysis as sa  # noqa: E402 (docs/analysis.md)

folder, q, area, t_melt = sys.argv[1], *map(float, sys.argv[2:5])
ok = True
with sa.open_run(folder) as run:
    last = run.step(-1)
    melted = np.asarray(last["melted_at"]) >= 0
    if not melted.any() or np.any(np.asarray(last["phase"])[melted] != 0):
        print("FAIL: nothing melted, or a melted particle is not fluid")
        sys.exit(1)
    m_melted = np.asarray(last["mass"], dtype=np.float64)[melted]
    m_s = float(m_melted[0])
    if np.ptp(m_melted) > 1e-6 * m_s:
        print("FAIL: the melted particles' masses differ (one solid: one m_s)")
        ok = False
    h0, worst_h, worst_gain, solid_max = None, 0.0, 0.0, -np.inf
    for k in range(len(run)):
        s = run.step(k)
        phase = np.asarray(s["phase"])
        e = np.asarray(s["enthalpy"], dtype=np.float64)
        t = np.asarray(s["temperature"], dtype=np.float64)
        if not (np.all(np.isfinite(e)) and np.all(np.isfinite(t))):
            print(f"FAIL: non-finite enthalpy or temperature at t = {s.time:.3f} s")
            sys.exit(1)
        m = np.asarray(s["mass"], dtype=np.float64)
        fluid, solid = phase == 0, phase == 2
        h = float(np.sum(m[fluid] * e[fluid]) + m_s * np.sum(e[solid]))
        if solid.any():
            solid_max = max(solid_max, float(t[solid].max()))
        if h0 is None:
            h0 = h
            continue
        expected = q * area * s.time
        worst_h = max(worst_h, abs(h - h0 - expected) / h)
        worst_gain = max(worst_gain, abs(h - h0 - expected) / expected)
    print(f"{len(run)} outputs to t = {last.time:.3f} s: enthalpy gain off q A t by at most "
          f"{worst_h:.3g} of the enthalpy, {worst_gain:.3g} of the gain (q A = {q * area:g} W); "
          f"solid at most {solid_max:.3f} K (T_m {t_melt}); {int(melted.sum())} particles melted")
    if worst_h > 1e-6 or worst_gain > 1e-4:
        print("FAIL: the enthalpy does not grow by q A t")
        ok = False
    if solid_max > t_melt + 0.01:
        print("FAIL: a solid particle above its melting temperature")
        ok = False
sys.exit(0 if ok else 1)
