"""deposit-map.py OUT --out PNG [--title TEXT]: where the grains of a sediment run
(data/scenes/river_bed_sediment*.yaml) deposited, seen from above, at its last output: each
deposit a dot over the channel's x-z plane, the boulder's footprint outlined, and the boxes
that tests/apps/check_river.py --lee compares (the wake, the front, beside the wake), with
their deposits per m^2 (solvo_analysis.deposits_around)."""
import argparse
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "python"))
import solvo_analysis as sa  # noqa: E402 (docs/analysis.md)

ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
ap.add_argument("run")
ap.add_argument("--out", required=True)
ap.add_argument("--title", default="")
a = ap.parse_args()

run = sa.open_run(a.run)
steps = list(run)
first, last = steps[0], steps[-1]
SOLID = run.phase_value("solid")
solid0 = first["phase"] == SOLID
# The boulder: the solid that does not erode (solvo_analysis.strata_by_e0, as check_river.py).
boulder = first["position"][sa.strata_by_e0(first["activation_energy"], solid0)[2]]
b0, b1, z0, z1 = sa.footprint(boulder)
cx0, cx1, cz0, cz1 = sa.footprint(first["position"][solid0])
dep = last["position"][(last["phase"] == SOLID) & (last["deposited"] > 0)]

fig, ax = plt.subplots(figsize=(8, 8 * (cz1 - cz0) / (cx1 - cx0) + 1.2))
ax.scatter(dep[:, 0], dep[:, 2], s=2, c="tab:red", lw=0, label=f"{len(dep)} deposits")
ax.add_patch(plt.Rectangle((b0, z0), b1 - b0, z1 - z0, fc="0.6", ec="k", label="boulder"))


regions = sa.deposits_around(dep, (b0, b1, z0, z1), (cx0, cx1, cz0, cz1))
for name, colour in (("wake", "tab:blue"), ("front", "tab:green"),
                     ("beside the wake", "tab:orange"),
                     ("the band away from the obstacle", "tab:purple")):
    for x, z, dx, dz in regions.rects[name]:
        ax.add_patch(plt.Rectangle((x, z), dx, dz, fill=False, ec=colour, lw=1.5))
    ax.plot([], [], color=colour, label=f"{name}: {regions.per_area(name):.0f} per m$^2$")
ax.set_xlim(cx0, cx1)
ax.set_ylim(cz0, cz1)
ax.set_aspect("equal")
ax.set_xlabel("x (m), the flow along +x")
ax.set_ylabel("z (m)")
ax.set_title(a.title or f"deposits at t = {last.time:.2f} s")
ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.15), ncol=2, fontsize=8)
fig.tight_layout()
fig.savefig(a.out, dpi=130)
print(f"wrote {a.out}")
