"""Opens the bubbles of a run in ParaView (pvpython), as a user would: in the .pvd and the .xdmf
the bubbles are a block of their own (part 1, the XDMF's `bubbles` grid) with radius,
velocity and age, so that glyphs need no filter.

usage: scripts/pvpython check_bubbles.py FOLDER
At some output time each file must hold bubbles with radius > 0, age >= 0, phase 3 and a
velocity vector, and its first block no bubble.
"""
import glob
import sys

import numpy as np
from paraview import servermanager
from paraview.simple import OpenDataFile, UpdatePipeline
from vtkmodules.numpy_interface import dataset_adapter as dsa

folder = sys.argv[1]
failures = []
files = sorted(glob.glob(f"{folder}/*.xdmf") + glob.glob(f"{folder}/*.pvd"))
if not files:
    failures.append(f"{folder}: no .xdmf or .pvd")
for path in files:
    reader = OpenDataFile(path)
    most = 0
    # Latest first: the Xdmf3 reader answers its first request at t = 0 with every step.
    steps = reader.TimestepValues  # one time step comes as a bare float, more as a list
    for t in reversed([steps] if isinstance(steps, (int, float)) else list(steps)):
        UpdatePipeline(time=t, proxy=reader)
        data = servermanager.Fetch(reader)
        blocks = []
        it = data.NewIterator()
        it.InitTraversal()
        while not it.IsDoneWithTraversal():
            blocks.append(dsa.WrapDataObject(it.GetCurrentDataObject()))
            it.GoToNextItem()
        if len(blocks) != 2:
            failures.append(f"{path}: {len(blocks)} blocks at t = {t}, expected particles and bubbles")
            break
        particles, bubbles = blocks
        if particles.GetNumberOfPoints() and (np.asarray(particles.PointData["phase"]) == 3).any():
            failures.append(f"{path}: bubbles in the particles' block at t = {t}")
        n = bubbles.GetNumberOfPoints()
        if n == 0:
            continue
        for name in ("radius", "age", "velocity", "phase", "id"):
            if bubbles.PointData[name] is None:
                failures.append(f"{path}: no {name} in the bubbles' block")
        radius = np.asarray(bubbles.PointData["radius"])
        age = np.asarray(bubbles.PointData["age"])
        velocity = np.asarray(bubbles.PointData["velocity"])
        if not (radius > 0).all() or not (age >= 0).all() or velocity.shape != (n, 3):
            failures.append(f"{path}: bad radius, age or velocity at t = {t}")
        if not (np.asarray(bubbles.PointData["phase"]) == 3).all():
            failures.append(f"{path}: a bubble's phase is not 3 at t = {t}")
        most = max(most, n)
    if most == 0:
        failures.append(f"{path}: no bubbles at any output time")
    print(f"{path}: up to {most} bubbles")
if failures:
    print("\n".join(failures))
    sys.exit(1)
