"""Opens a run's .xdmf and .pvd in ParaView (pvpython), as a user would, and checks them:
steps, times, one point and one vertex cell per particle, fields, a particle's position.

usage: scripts/pvpython open_in_paraview.py FOLDER STEPS PARTICLES END_TIME X0 Y0 Z0
X0 Y0 Z0: expected position of the particle with id 0 at t = 0.
"""
import sys

from paraview import servermanager
from paraview.simple import OpenDataFile
from vtkmodules.numpy_interface import dataset_adapter as dsa

folder, steps, particles, end_time = sys.argv[1], int(sys.argv[2]), int(sys.argv[3]), float(sys.argv[4])
x0 = [float(v) for v in sys.argv[5:8]]
failures = []


def check(condition, message):
    if not condition:
        failures.append(message)


for name in ("particles.xdmf", "particles.pvd"):
    reader = OpenDataFile(f"{folder}/{name}")
    check(reader is not None, f"{name}: ParaView cannot open it")
    if reader is None:
        continue
    # One time step comes as a bare float, more as a list.
    t = reader.TimestepValues
    times = [t] if isinstance(t, (int, float)) else list(t)
    check(len(times) == steps, f"{name}: {len(times)} time steps, expected {steps}")
    check(abs(times[0]) < 1e-12, f"{name}: first time {times[0]}, expected 0")
    check(abs(times[-1] - end_time) < 1e-9, f"{name}: last time {times[-1]}, expected {end_time}")
    for t in (times[0], times[-1]):
        # The proxy method: paraview.simple.UpdatePipeline treats time=0.0 as "no time".
        reader.UpdatePipeline(t)
        data = servermanager.Fetch(reader)
        if data.IsA("vtkMultiBlockDataSet") or data.IsA("vtkCompositeDataSet"):
            data = data.GetBlock(0)
        wrapped = dsa.WrapDataObject(data)
        check(data.GetNumberOfPoints() == particles,
              f"{name} at t={t}: {data.GetNumberOfPoints()} points, expected {particles}")
        # One vertex cell per particle: with points but no cells ParaView draws nothing.
        check(data.GetNumberOfCells() == particles,
              f"{name} at t={t}: {data.GetNumberOfCells()} cells, expected {particles}")
        arrays = set(wrapped.PointData.keys())
        for field in ("id", "phase", "body", "velocity"):
            check(field in arrays, f"{name}: no point array '{field}' (has {sorted(arrays)})")
        if t == times[0] and "id" in arrays:
            ids = list(wrapped.PointData["id"])
            i = ids.index(0)
            p = wrapped.Points[i]
            check(all(abs(p[k] - x0[k]) < 1e-6 for k in range(3)),
                  f"{name}: particle id 0 at {list(p)}, expected {x0}")
            check(set(int(v) for v in wrapped.PointData["phase"]) == {0}, f"{name}: phase is not all fluid")
    print(f"{name}: {len(times)} steps, t = {times[0]} .. {times[-1]} s")

if failures:
    print("\n".join("FAIL: " + f for f in failures))
    sys.exit(1)
print("ParaView opened both outputs: OK")
