"""Opens every .xdmf and .pvd a run wrote in ParaView (pvpython), as a user would.

usage: scripts/pvpython open_scene_output.py FOLDER PARTICLES [SOLIDS]
Each must load, have at least two time steps (t = 0 and the last), PARTICLES points at the
last one, and, unless SOLIDS is 0, solid particles (phase 2) in its phase array. Where a run
writes blocks of their own (bubbles), the file opens as a multiblock whose first block holds
the particles: the counts are taken there.
"""
import glob
import sys

from paraview import servermanager
from paraview.simple import OpenDataFile, UpdatePipeline
from vtkmodules.numpy_interface import dataset_adapter as dsa

folder, particles = sys.argv[1], int(sys.argv[2])
expect_solids = len(sys.argv) < 4 or sys.argv[3] != "0"
files = sorted(glob.glob(f"{folder}/*.xdmf") + glob.glob(f"{folder}/*.pvd"))
failures = [] if files else [f"{folder}: no .xdmf or .pvd written"]
for path in files:
    reader = OpenDataFile(path)
    if reader is None:
        failures.append(f"{path}: ParaView cannot open it")
        continue
    # One time step comes as a bare float, more as a list.
    t = reader.TimestepValues
    times = [t] if isinstance(t, (int, float)) else list(t)
    if len(times) < 2:
        failures.append(f"{path}: {len(times)} time steps, expected at least 2")
        continue
    UpdatePipeline(time=times[-1], proxy=reader)
    fetched = servermanager.Fetch(reader)
    if fetched.IsA("vtkCompositeDataSet"):  # the particles, then blocks of their own
        it = fetched.NewIterator()
        it.InitTraversal()
        fetched = it.GetCurrentDataObject()
    data = dsa.WrapDataObject(fetched)
    n = data.GetNumberOfPoints()
    if n != particles:
        failures.append(f"{path}: {n} points at t = {times[-1]}, expected {particles}")
    phase = data.PointData["phase"]
    solid = int((phase == 2).sum()) if phase is not None else 0
    if expect_solids and solid == 0:
        failures.append(f"{path}: no solid particles (phase 2) in the last step")
    print(f"{path}: {len(times)} steps, {n} points, {solid} solid")
if failures:
    print("\n".join(failures))
    sys.exit(1)
