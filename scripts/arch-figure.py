#!/usr/bin/env python3
"""The coastal arch (paper Fig. 16) from a run: sections of the rock at the start and the end.

usage: arch-figure.py RUN OUT.png [--flow x|z] [--across-at F]

RUN: a run of data/scenes/coastal_arch*.yaml (its particles.h5 with id, phase, position and
activation_energy). Strata as scripts/arch-check.py finds them (the soft middle: E0 below
the geometric mean of the smallest and largest). Three panels: the section along the flow
through the rock's centre at the start and at the end (solid particles within one spacing
of the plane, coloured by stratum; fluid particles in that slab grey, with their velocity
as arrows at the end), and the section across the flow at the end, a fraction F (default
0.9) of the rock's length downstream of its upstream face: the opening under the top
stratum, between what is left of the middle one. Needs numpy, h5py and matplotlib.
"""
import argparse
import os
import sys

import matplotlib
import numpy as np

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "python"))
import solvo_analysis as sa  # noqa: E402

COLOURS = {"bottom": "#9c8f80", "middle": "#e0b354", "top": "#5b4a3a"}


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("run")
    ap.add_argument("out")
    ap.add_argument("--flow", choices=["x", "z"], default="x")
    ap.add_argument("--across-at", type=float, default=0.9)
    args = ap.parse_args()
    along = {"x": 0, "z": 2}[args.flow]
    across = 2 - along
    with sa.Run(args.run) as run:
        first, last = run.step(0), run.step(-1)
        s0 = first.select("solid")
        x0, e0, ids0 = first["position"][s0], first["activation_energy"][s0], first["id"][s0]
        soft = e0 < np.sqrt(e0.min() * e0.max())
        ymin, ymax = x0[soft, 1].min(), x0[soft, 1].max()
        stratum = {int(i): ("middle" if s else "top" if y > ymax else "bottom")
                   for i, s, y in zip(ids0, soft, x0[:, 1])}
        d = np.median(np.sort(np.abs(np.diff(np.unique(np.round(x0[:, 1], 6))))))
        centre = 0.5 * (x0[:, across].min() + x0[:, across].max())
        lo, hi = x0[:, along].min(), x0[:, along].max()
        middle = lo + args.across_at * (hi - lo)
        fig, axes = plt.subplots(1, 3, figsize=(13, 4.2),
                                 gridspec_kw={"width_ratios": [1.6, 1.6, 1.0]})
        for ax, step, title in ((axes[0], first, "start"), (axes[1], last, "end")):
            x = step["position"]
            solid = step.select("solid")
            fluid = step.select("fluid")
            slab = np.abs(x[:, across] - centre) <= d
            f = fluid & slab
            ax.scatter(x[f, along], x[f, 1], s=3, c="#b8c8d8", lw=0)
            if step is last:
                v = step["velocity"][f]
                ax.quiver(x[f, along], x[f, 1], v[:, along], v[:, 1], color="#5a7fa8",
                          scale=8, width=0.002)
            for name, colour in COLOURS.items():
                m = solid & slab & np.array([stratum.get(int(i)) == name for i in step["id"]])
                ax.scatter(x[m, along], x[m, 1], s=6, c=colour, lw=0, label=name)
            ax.set_title(f"along the flow, t = {step.time:g} s")
            ax.set_xlabel(f"{'xyz'[along]} (m)")
            ax.set_ylabel("y (m)")
            ax.set_aspect("equal")
        axes[0].legend(loc="upper left", fontsize=8, markerscale=2)
        x = last["position"]
        solid = last.select("solid")
        cut = solid & (np.abs(x[:, along] - middle) <= d)
        for name, colour in COLOURS.items():
            m = cut & np.array([stratum.get(int(i)) == name for i in last["id"]])
            axes[2].scatter(x[m, across], x[m, 1], s=8, c=colour, lw=0)
        axes[2].set_title(f"across, {'xyz'[along]} = {middle:.3f} m, t = {last.time:g} s")
        axes[2].set_xlabel(f"{'xyz'[across]} (m)")
        axes[2].set_aspect("equal")
        fig.suptitle("coastal arch: the soft middle stratum eroded through along the flow")
        fig.tight_layout()
        fig.savefig(args.out, dpi=110)
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
