"""Opens a run's .xdmf and .pvd in ParaView (pvpython) and reads every time step they list:
each must have points. After a run was killed, every listed step was completed before.

usage: scripts/pvpython open_steps.py FOLDER MIN_STEPS
"""
import sys

from paraview import servermanager
from paraview.simple import OpenDataFile

folder, min_steps = sys.argv[1], int(sys.argv[2])
for name in ("particles.xdmf", "particles.pvd"):
    reader = OpenDataFile(f"{folder}/{name}")
    if reader is None:
        sys.exit(f"{name}: ParaView cannot open it")
    # One time step comes as a bare float, more as a list.
    t = reader.TimestepValues
    times = [t] if isinstance(t, (int, float)) else list(t)
    if len(times) < min_steps:
        sys.exit(f"{name}: {len(times)} steps, expected at least {min_steps}")
    for t in times:
        reader.UpdatePipeline(t)  # the proxy's: paraview.simple's takes 0.0 as "no time"
        data = servermanager.Fetch(reader)
        if data.IsA("vtkCompositeDataSet"):
            data = data.GetBlock(0)
        if data is None or data.GetNumberOfPoints() == 0:
            sys.exit(f"{name} at t = {t}: no points")
    print(f"pvpython read {name}: {len(times)} steps")
