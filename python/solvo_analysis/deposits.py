"""Where grains deposit around an obstacle in a channel that runs along +x, seen from above
(the x-z plane): the boxes that tests/apps/check_river.py --lee and scripts/deposit-map.py
compare, with the deposits per m^2 of each (docs/erosion.md, the sediment river).

With the obstacle's footprint [x0, x1] x [z0, z1] (length w = x1 - x0, width wz = z1 - z0)
in the channel [cx0, cx1] x [cz0, cz1]:

- wake: two lengths behind it, its own width: [x1, x1 + 2 w] x [z0, z1];
- front: the same box before it: [x0 - 2 w, x0] x [z0, z1];
- beside the wake: the same lengths, the channel's strips half a width or more to either
  side of the obstacle's band: [x1, x1 + 2 w] x ([cz0, z0 - wz / 2] and [z1 + wz / 2, cz1]);
- the band away from the obstacle: its band outside the front, the footprint and the wake:
  ([cx0, x0 - 2 w] and [x1 + 2 w, cx1]) x [z0, z1];
- channel: the whole channel less the footprint.
"""
from dataclasses import dataclass, field

import numpy as np

REGIONS = ("wake", "front", "beside the wake", "the band away from the obstacle", "channel")


@dataclass
class DepositRegions:
    """Deposits counted in each region (REGIONS) and the region's area in m^2; `rects` holds
    each region's rectangles (x, z, dx, dz), the channel's the whole channel."""
    obstacle: tuple
    channel: tuple
    rects: dict = field(default_factory=dict)
    counts: dict = field(default_factory=dict)
    areas: dict = field(default_factory=dict)

    def per_area(self, name):
        """Deposits per m^2 of region NAME."""
        return self.counts[name] / self.areas[name] if self.areas[name] > 0 else float("nan")

    def wake_ratio(self, name):
        """The wake's deposits per m^2 over region NAME's."""
        other = self.per_area(name)
        return self.per_area("wake") / other if other > 0 else float("inf")


def _inside(points, rect):
    x, z, dx, dz = rect
    return ((points[:, 0] > x) & (points[:, 0] < x + dx) & (points[:, 1] > z) &
            (points[:, 1] < z + dz))


def deposits_around(deposits, obstacle, channel):
    """DEPOSITS: positions (n x 3, or n x 2 as x, z) of the deposited grains; OBSTACLE and
    CHANNEL: (x0, x1, z0, z1) of the obstacle's footprint and of the channel. Returns a
    DepositRegions."""
    d = np.asarray(deposits, dtype=np.float64)
    xz = d[:, [0, 2]] if d.ndim == 2 and d.shape[1] == 3 else d.reshape(-1, 2)
    x0, x1, z0, z1 = (float(v) for v in obstacle)
    cx0, cx1, cz0, cz1 = (float(v) for v in channel)
    w, wz = x1 - x0, z1 - z0
    rects = {
        "wake": [(x1, z0, 2 * w, wz)],
        "front": [(x0 - 2 * w, z0, 2 * w, wz)],
        "beside the wake": [(x1, cz0, 2 * w, z0 - wz / 2 - cz0),
                            (x1, z1 + wz / 2, 2 * w, cz1 - z1 - wz / 2)],
        "the band away from the obstacle": [(cx0, z0, x0 - 2 * w - cx0, wz),
                                            (x1 + 2 * w, z0, cx1 - x1 - 2 * w, wz)],
    }
    out = DepositRegions(obstacle=(x0, x1, z0, z1), channel=(cx0, cx1, cz0, cz1))
    for name, rs in rects.items():
        rs = [r for r in rs if r[2] > 0 and r[3] > 0]
        out.rects[name] = rs
        out.counts[name] = int(sum(_inside(xz, r).sum() for r in rs))
        out.areas[name] = float(sum(r[2] * r[3] for r in rs))
    whole = (cx0, cz0, cx1 - cx0, cz1 - cz0)
    footprint = _inside(xz, (x0, z0, w, wz))
    out.rects["channel"] = [whole]
    out.counts["channel"] = int((_inside(xz, whole) & ~footprint).sum())
    out.areas["channel"] = max(whole[2] * whole[3] - w * wz, 0.0)
    return out


def strata_by_e0(activation_energy, solid):
    """The river scenes' solids by their activation energy E0 (`activation_energy`, per
    particle; `solid`: a mask of the solid particles). E0 varies a little with each particle's
    volume mass: the soft bed lies within a factor 3 of the smallest E0, the rock within 1000,
    and a solid beyond that is an obstacle that does not erode (a boulder). Returns the masks
    (soft, rock, obstacle)."""
    e0 = np.asarray(activation_energy, dtype=np.float64)
    solid = np.asarray(solid, dtype=bool)
    e_min = float(e0[solid].min()) if solid.any() else 0.0
    soft = solid & (e0 < 3 * e_min)
    rock = solid & (e0 >= 3 * e_min) & (e0 < 1000 * e_min)
    return soft, rock, solid & ~soft & ~rock


def footprint(points):
    """(x0, x1, z0, z1) of POINTS (n x 3) seen from above: what deposits_around takes for the
    obstacle and the channel."""
    p = np.asarray(points, dtype=np.float64)
    return (float(p[:, 0].min()), float(p[:, 0].max()), float(p[:, 2].min()),
            float(p[:, 2].max()))
