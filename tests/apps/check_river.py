"""check_river.py OUT [--sediment [--lee]]: the river bed (data/scenes/river_bed*.yaml) from its
written output. Checks:
- the water keeps flowing: the mean x velocity of the original water over the second half of
  the run within 40 % of the forcing's 0.5 m/s target;
- it flows through the periodic seam: water particles that left at x = L and came back at 0
  (x dropping by more than L / 2 between outputs), at least one per 20 water particles;
- no particle is lost: fluid + solid (+ sediment) the same at every output, and every
  position finite;
- strata: the soft bed (the smaller activation energy) lost a larger fraction than the rock;
- the eroded particles are exported and selectable: "dissolved" (fluid that was solid) as many
  as the solid lost (without --sediment), or as many grains (phase sediment) as the solid lost
  (with --sediment, deposits counted as solid again);
- with --lee, a deposit downstream of the boulder: its wake (two lengths behind it, its
  width) holds at least 1.2 times the deposits per area of the bed beside the wake and of
  its own band away from the boulder.
Prints the figures; exit 1 when a check fails.
"""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "python"))
import solvo_analysis as sa  # noqa: E402 (docs/analysis.md)

sediment = "--sediment" in sys.argv
lee_check = "--lee" in sys.argv
run = sa.open_run(sys.argv[1])
steps = list(run)
first, last = steps[0], steps[-1]
FLUID, SOLID = run.phase_value("fluid"), run.phase_value("solid")
SEDIMENT = 4
length = float(np.ptp(first["position"][first["phase"] == SOLID][:, 0])) + 1e-9
failures = []

ids0 = first["id"]
is_solid, a0 = first["phase"] == SOLID, first["activation_energy"]
# The terrain's soft bed and rock, and a boulder that does not erode (solvo_analysis's rule).
soft, rock, obstacle = sa.strata_by_e0(a0, is_solid)
n_other_solid = int(obstacle.sum())
soft_ids = set(ids0[soft].tolist())
rock_ids = set(ids0[rock].tolist())
water_ids = ids0[first["phase"] == FLUID]

total = len(ids0)
crossed = set()
prev_x = dict(zip(first["id"].tolist(), first["position"][:, 0].tolist()))
vx_late = []
for s in steps[1:]:
    ph, ids, x, v = s["phase"], s["id"], s["position"], s["velocity"]
    if len(ids) != total:
        failures.append(f"t = {s.time:.2f} s: {len(ids)} particles, {total} at the start")
    if not np.isfinite(x).all() or not np.isfinite(v).all():
        failures.append(f"t = {s.time:.2f} s: a non-finite position or velocity")
    fluid = ph == FLUID
    water = fluid & np.isin(ids, water_ids)
    for i, xi in zip(ids[water].tolist(), x[water][:, 0].tolist()):
        if i in prev_x and prev_x[i] - xi > 0.5 * length:
            crossed.add(i)
    prev_x = dict(zip(ids.tolist(), x[:, 0].tolist()))
    if s.time >= 0.5 * last.time:
        vx_late.append(float(v[water][:, 0].mean()))

ph, ids = last["phase"], last["id"]
solid_now = set(ids[ph == SOLID].tolist())
soft_lost = 1 - len(solid_now & soft_ids) / max(len(soft_ids), 1)
rock_lost = 1 - len(solid_now & rock_ids) / max(len(rock_ids), 1)
lost = len(soft_ids) + len(rock_ids) - len(solid_now & (soft_ids | rock_ids))
deposited = len(solid_now - soft_ids - rock_ids)
mean_vx = float(np.mean(vx_late))
print(f"water: mean u_x over the second half {mean_vx:.3f} m/s (target 0.5); "
      f"{len(crossed)} of {len(water_ids)} water particles crossed the periodic seam")
print(f"strata: soft bed lost {100 * soft_lost:.1f} % of {len(soft_ids)}, rock {100 * rock_lost:.1f} % "
      f"of {len(rock_ids)}; {lost} eroded")
if abs(mean_vx - 0.5) > 0.2:
    failures.append(f"mean u_x {mean_vx:.3f} m/s is not within 0.2 of 0.5")
if len(crossed) < len(water_ids) / 20:
    failures.append(f"only {len(crossed)} water particles crossed the seam")
if not soft_lost > rock_lost:
    failures.append("the soft bed did not lose a larger fraction than the rock")
if lost == 0:
    failures.append("nothing eroded")
if sediment:
    # Grains keep their ids; deposits are solid again (column `deposited`).
    grains = int((ph == SEDIMENT).sum())
    deposited = int(last["deposited"][ph == SOLID].sum()) if "deposited" in last.columns else 0
    print(f"sediment: {grains} grains suspended, {deposited} deposited")
    if grains + int((ph == SOLID).sum()) != len(soft_ids) + len(rock_ids) + n_other_solid:
        failures.append("solid + suspended grains is not the initial solid count")
    if int((ph == FLUID).sum()) != len(water_ids):
        failures.append("the water's particle count changed (eroded particles must become grains)")
    if deposited == 0:
        failures.append("no grain deposited")
    # The mass balance of every output, exactly (sediment.csv: solid + suspended + deposited).
    import csv
    with open(os.path.join(sys.argv[1], "sediment.csv")) as f:
        rows = list(csv.DictReader(f))
    bad = [r["time_s"] for r in rows if float(r["total_kg"]) != float(r["initial_kg"])]
    print(f"mass balance: {len(rows)} rows, total == initial in {len(rows) - len(bad)}")
    if bad:
        failures.append(f"mass balance off at t = {', '.join(bad[:5])}")
    boulder = first["position"][obstacle]
    if len(boulder):
        b0, b1, z0, z1 = sa.footprint(boulder)
        dep = last["position"][(ph == SOLID) & (last["deposited"] > 0)]
        # Deposits per m^2 of bed, seen from above (solvo_analysis.deposits_around): in the
        # wake, in front, beside the wake, in the boulder's band away from it and over the
        # channel. A lee deposit is a wake that collects more per area than the bed beside
        # it and than its own band away from the boulder.
        channel = sa.footprint(first["position"][is_solid])
        regions = sa.deposits_around(dep, (b0, b1, z0, z1), channel)
        print("deposits per m^2 of bed: " +
              "; ".join(f"{k} {regions.per_area(k):.0f}" for k in sa.deposits.REGIONS))
        others = [k for k in sa.deposits.REGIONS if k != "wake"]
        print("wake against: " + "; ".join(f"{k} {regions.wake_ratio(k):.2f}" for k in others))
        if lee_check:
            # Each by at least 20 % (a wake of a hundred grains or more: Poisson's spread
            # 10 % or less).
            for k in ("beside the wake", "the band away from the obstacle"):
                if not regions.wake_ratio(k) >= 1.2:
                    failures.append(f"no lee deposit: the wake holds {regions.wake_ratio(k):.2f} "
                                    f"times {k}")
else:
    dissolved = int(last.select("dissolved").sum())
    print(f"eroded particles exported: {dissolved} selected as 'dissolved'")
    if dissolved != lost:
        failures.append(f"{dissolved} 'dissolved' particles, {lost} eroded")
if failures:
    print("FAILED:\n  " + "\n  ".join(failures))
    sys.exit(1)
print("river: all checks passed")
