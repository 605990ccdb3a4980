"""Fig. 17 and Fig. 18 of the paper as measurements, from reduced melting runs.

usage: /usr/bin/python3 check_melting.py HOT COLD GRADIENT GRID [--json OUT.json]

Each argument is a run folder of bunny_melting_*_ci.yaml (its melting.csv and its particle
output). Checks, and prints:
  - Fig. 17: the hot pan melts half the bunny sooner than the cold pan (the ratio of the
    times to half melted, cold over hot, is reported; it must exceed 1.3: the heat input is
    twice the cold pan's, the sinking bunny's dynamics take a share of each time);
  - Fig. 17, gradient pan: the centroid of the places where particles melted, over the first
    quarter of the melt, lies on the pan's hot side (+x of its middle) and at least 3 mm
    further towards it than on the uniform hot pan;
  - Fig. 18: the popping measure P (docs/melting.md): the share of all melting that falls in
    the busiest 5 % of the intervals of BIN seconds between the first and the last melt,
    from each particle's melt time; the grid-sampled bunny must pop more than the
    SPH-sampled one on the same pan (P larger, and the coefficient of variation too).
"""
import csv
import json
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "python"))
import solvo_analysis as sa  # noqa: E402 (docs/analysis.md)

BIN = 0.005  # s, the intervals of the popping measure
PAN_MIDDLE_X = 0.09  # m, the reduced scenes' pan


def log(folder):
    with open(os.path.join(folder, "melting.csv")) as f:
        rows = list(csv.DictReader(f))
    return [{k: float(v) for k, v in r.items()} for r in rows]


def time_to_half(rows):
    solid0 = rows[0]["solid"]
    for a, b in zip(rows, rows[1:]):
        if b["solid"] <= 0.5 * solid0 < a["solid"] or b["solid"] <= 0.5 * solid0 == a["solid"]:
            f = (a["solid"] - 0.5 * solid0) / max(a["solid"] - b["solid"], 1e-30)
            return a["time"] + f * (b["time"] - a["time"])
    return math.inf


def melt_times(folder):
    with sa.open_run(folder) as run:
        t = np.asarray(run.step(-1)["melted_at"])
    return np.sort(t[t >= 0])


def popping(times):
    """P: share of the melting in the busiest 5 % of BIN intervals; and the series' CV."""
    if len(times) < 2:
        return math.nan, math.nan
    n = max(int(math.ceil((times[-1] - times[0]) / BIN)), 1)
    counts, _ = np.histogram(times, bins=n, range=(times[0], times[0] + n * BIN))
    k = max(int(math.ceil(0.05 * n)), 1)
    share = float(np.sort(counts)[::-1][:k].sum()) / float(counts.sum())
    cv = float(np.std(counts) / np.mean(counts))
    return share, cv


def main(argv):
    hot, cold, gradient, grid = argv[1:5]
    out = argv[argv.index("--json") + 1] if "--json" in argv else None
    ok = True
    t_hot, t_cold = time_to_half(log(hot)), time_to_half(log(cold))
    ratio = t_cold / t_hot
    print(f"Fig. 17: half melted after {t_hot:.3f} s on the hot pan (100 K), {t_cold:.3f} s on "
          f"the cold pan (50 K): ratio cold / hot {ratio:.2f}")
    if not (math.isfinite(t_hot) and math.isfinite(t_cold) and ratio > 1.3):
        print("FAIL: the hot pan does not melt half the bunny clearly sooner")
        ok = False

    # The melting places' centroid once a quarter of the bunny has melted, on the gradient
    # pan and on the uniform hot pan (the same bunny: its own shape puts the centroid off the
    # pan's middle); the gradient must move it towards the hot side.
    def quarter(folder):
        rows = log(folder)
        r = next((r for r in rows if r["melted"] >= 0.25 * rows[0]["solid"]), rows[-1])
        return r["centroid_x"], int(r["melted"])

    cx, n_g = quarter(gradient)
    cx_uniform, n_u = quarter(hot)
    print(f"Fig. 17, gradient pan: melting places' centroid x = {cx:.4f} m over the first {n_g} "
          f"melted particles, {cx_uniform:.4f} m on the uniform hot pan ({n_u}); pan middle "
          f"{PAN_MIDDLE_X} m, hot side +x: shift {1000 * (cx - cx_uniform):.1f} mm")
    if not (cx > PAN_MIDDLE_X and cx > cx_uniform + 0.003):
        print("FAIL: the melt does not lie on the hot side")
        ok = False

    p_sph, cv_sph = popping(melt_times(hot))
    p_grid, cv_grid = popping(melt_times(grid))
    print(f"Fig. 18: popping P (share of the melting in the busiest 5 % of {BIN} s intervals): "
          f"SPH sampling {p_sph:.3f} (CV {cv_sph:.2f}), grid sampling {p_grid:.3f} "
          f"(CV {cv_grid:.2f})")
    if not (p_grid > p_sph and cv_grid > cv_sph):
        print("FAIL: grid sampling does not pop more than SPH sampling")
        ok = False
    if out:
        with open(out, "w") as f:
            json.dump({"time_to_half_hot": t_hot, "time_to_half_cold": t_cold, "ratio": ratio,
                       "gradient_centroid_x": cx, "uniform_centroid_x": cx_uniform, "pan_middle_x": PAN_MIDDLE_X,
                       "popping_bin": BIN, "popping_sph": p_sph, "popping_grid": p_grid,
                       "cv_sph": cv_sph, "cv_grid": cv_grid}, f, indent=2)
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv))
