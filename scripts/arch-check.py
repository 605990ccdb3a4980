#!/usr/bin/env python3
"""Has an arch formed? The coastal arch (paper Fig. 16, section 8.2) measured on a run's output.

usage: arch-check.py RUN [--flow x|z] [--step N] [--json OUT.json]

RUN: the run folder (its particles.h5, the hdf5 writer's index file, with the columns id,
phase, position and activation_energy). The strata are found from the first output: the soft
middle stratum is the solid particles whose E0 lies below the geometric mean of the smallest
and largest E0 (the layers of the scene differ by a factor, not by a few per cent); the top
stratum is the other solid particles above it, the bottom those below. d is the solid's
spacing, the median distance from a solid particle to its nearest neighbour at the start.
On the last output (or output N, counted from 0; negative: from the end) it checks:

1. the middle stratum has lost a larger fraction of its particles (by id) than the top and
   the bottom;
2. a straight line through the rock along the flow (FLOW, default x), at the middle
   stratum's mean height and through the rock's centre across the flow, passes no solid
   particle over the rock's whole length: none within d of it, so that a probe of a
   particle's radius d / 2 sent along the line touches no particle of radius d / 2 (at the
   first output the same line must pass some, else the check could not fail);
3. the top stratum is still one connected body (solid particles linked within 1.5 d) and
   it lies over that opening: along the line's whole length, every slice one d long has top
   particles within 1.5 d of the line's vertical plane.

Prints one line per check ("ok: ..." or "FAILED: ...") and the measures; exits 1 when a check
fails, 2 when the run cannot be read or has no soft stratum. Needs numpy and h5py only.
"""
import argparse
import json
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "python"))
import solvo_analysis as sa  # noqa: E402


def nearest_distance(x, chunk=512):
    """Distance from each point of x (n x 3) to its nearest other point (brute force)."""
    out = np.empty(len(x))
    for a in range(0, len(x), chunk):
        d2 = ((x[a:a + chunk, None, :] - x[None, :, :]) ** 2).sum(axis=2)
        d2[np.arange(len(d2)), np.arange(a, a + len(d2))] = np.inf
        out[a:a + chunk] = np.sqrt(d2.min(axis=1))
    return out


def components(x, link, chunk=512):
    """Number of connected components of the points x when points closer than `link` are
    joined (union-find over the pairs, brute force)."""
    parent = np.arange(len(x))

    def find(i):
        while parent[i] != i:
            parent[i] = parent[parent[i]]
            i = parent[i]
        return i

    for a in range(0, len(x), chunk):
        d2 = ((x[a:a + chunk, None, :] - x[None, :, :]) ** 2).sum(axis=2)
        rows, cols = np.nonzero(d2 < link * link)
        for i, j in zip(rows + a, cols):
            ri, rj = find(i), find(j)
            if ri != rj:
                parent[ri] = rj
    return len({find(i) for i in range(len(x))})


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("run")
    ap.add_argument("--flow", choices=["x", "z"], default="x", help="the flow's direction")
    ap.add_argument("--step", type=int, default=-1, help="the output to check (default: the last)")
    ap.add_argument("--json", help="write the measures to this file")
    args = ap.parse_args()
    along = {"x": 0, "z": 2}[args.flow]
    across = 2 - along  # the horizontal axis across the flow

    try:
        run = sa.Run(args.run)
        first, last = run.step(0), run.step(args.step)
        solid0 = first.select("solid")
        ids0 = first["id"][solid0]
        x0 = first["position"][solid0].astype(float)
        e0 = first["activation_energy"][solid0].astype(float)
        solid1 = last.select("solid")
        ids1 = set(last["id"][solid1].tolist())
        x1 = last["position"][solid1].astype(float)
        id1 = last["id"][solid1]
    except sa.SolvoError as e:
        print(f"arch-check: {e}", file=sys.stderr)
        return 2
    if len(ids0) < 8:
        print(f"arch-check: {run.path}: the first output has {len(ids0)} solid particles",
              file=sys.stderr)
        return 2
    lo, hi = e0.min(), e0.max()
    if not (lo > 0 and hi > 2 * lo):
        print(f"arch-check: {run.path}: no soft stratum: E0 of the solid spans {lo:g} .. {hi:g} J "
              "(the middle layer needs an E0 well below the others')", file=sys.stderr)
        return 2
    soft = e0 < np.sqrt(lo * hi)
    y_soft = x0[soft, 1]
    layers = {
        "bottom": ~soft & (x0[:, 1] < y_soft.min()),
        "middle": soft,
        "top": ~soft & (x0[:, 1] > y_soft.max()),
    }
    d = float(np.median(nearest_distance(x0)))
    lost = {}
    for name, mask in layers.items():
        n = int(mask.sum())
        left = sum(1 for i in ids0[mask].tolist() if i in ids1)
        lost[name] = {"particles": n, "left": left, "lost_fraction": 1 - left / n if n else 0.0}
    failures = 0

    def expect(ok, what):
        nonlocal failures
        failures += not ok
        print(("ok: " if ok else "FAILED: ") + what)

    print(f"{run.path}: t = {first.time:g} .. {last.time:g} s, solid spacing d = {d * 1e3:.2f} mm")
    for name, m in lost.items():
        print(f"  {name}: {m['particles']} particles, {m['left']} left "
              f"({100 * m['lost_fraction']:.1f} % lost)")
    if lost["top"]["particles"] == 0 or lost["bottom"]["particles"] == 0:
        print(f"arch-check: {run.path}: the soft stratum is not between two others "
              f"(top {lost['top']['particles']}, bottom {lost['bottom']['particles']} particles)",
              file=sys.stderr)
        return 2
    mid = lost["middle"]["lost_fraction"]
    expect(mid > lost["top"]["lost_fraction"] and mid > lost["bottom"]["lost_fraction"],
           f"the middle stratum lost more ({100 * mid:.1f} %) than the top "
           f"({100 * lost['top']['lost_fraction']:.1f} %) and the bottom "
           f"({100 * lost['bottom']['lost_fraction']:.1f} %)")

    # The line: along the flow at the soft stratum's mean height, through the rock's centre.
    height = float(y_soft.mean())
    centre = float(0.5 * (x0[:, across].min() + x0[:, across].max()))
    start, end = float(x0[:, along].min()), float(x0[:, along].max())

    def on_line(x):
        on_span = (x[:, along] >= start - d / 2) & (x[:, along] <= end + d / 2)
        off_line = np.hypot(x[:, 1] - height, x[:, across] - centre)
        return on_span & (off_line < d), off_line[on_span]

    blocked_at_start, _ = on_line(x0)
    blocking, off = on_line(x1)
    axis = "xyz"
    where = (f"the line {axis[along]} = {start:.4f} .. {end:.4f} m at y = {height:.4f} m, "
             f"{axis[across]} = {centre:.4f} m")
    expect(blocked_at_start.any(),
           f"{where} passes {int(blocked_at_start.sum())} solid particles at the start")
    expect(not blocking.any(),
           f"{where} passes no solid particle within d at the end ({int(blocking.sum())} do"
           + (f"; nearest at {off.min() * 1e3:.2f} mm)" if len(off) else "; none left on it)"))

    # The top stratum: one body, over the opening.
    top_ids = set(ids0[layers["top"]].tolist())
    top = np.array([i in top_ids for i in id1.tolist()], dtype=bool)
    xt = x1[top]
    count = components(xt, 1.5 * d) if len(xt) else 0
    expect(count == 1, f"the top stratum is one connected body within 1.5 d "
                       f"({len(xt)} particles, {count} components)")
    near_plane = np.abs(xt[:, across] - centre) <= 1.5 * d
    slices = np.arange(start, end + 1e-12, d)
    covered = [bool(np.any(near_plane & (np.abs(xt[:, along] - s) <= d / 2))) for s in slices]
    expect(all(covered), f"the top stratum lies over the whole opening ({sum(covered)} of "
                         f"{len(slices)} slices {d * 1e3:.1f} mm long have top particles above "
                         "the line)")
    # Not checked, reported: what is left of the middle stratum (the arch's feet).
    mid_ids = set(ids0[soft].tolist())
    feet = np.array([i in mid_ids for i in id1.tolist()], dtype=bool)
    side = x1[feet, across] - centre
    print(f"  middle stratum left: {int(feet.sum())} particles, {int((side < 0).sum())} on one "
          f"side of the line and {int((side > 0).sum())} on the other")
    if args.json:
        with open(args.json, "w") as f:
            json.dump({"run": run.path, "time": last.time, "spacing": d, "strata": lost,
                       "line": {"height": height, "centre": centre, "start": start, "end": end,
                                "blocking": int(blocking.sum())},
                       "top_components": count, "top_cover": sum(covered) / len(slices),
                       "failures": failures}, f, indent=1)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
