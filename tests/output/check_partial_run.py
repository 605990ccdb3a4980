"""Checks the output of a run that was stopped early (SIGINT) or killed (SIGKILL): every
step the XDMF index and the PVD collection list must be readable, with h5py and by path.

usage: python3 check_partial_run.py FOLDER MIN_STEPS
"""
import os
import sys
import xml.etree.ElementTree as ET

import h5py

folder, min_steps = sys.argv[1], int(sys.argv[2])
failures = []
xdmf = ET.parse(os.path.join(folder, "particles.xdmf")).getroot()
grids = xdmf.findall("./Domain/Grid/Grid")
if len(grids) < min_steps:
    failures.append(f"the XDMF lists {len(grids)} steps, expected at least {min_steps}")
for grid in grids:
    files = {}
    for item in grid.iter("DataItem"):
        if item.attrib.get("Format") != "HDF":
            continue
        name, path = item.text.split(":")
        if name not in files:
            files[name] = h5py.File(os.path.join(folder, name), "r")
        dims = tuple(int(d) for d in item.attrib["Dimensions"].split())
        data = files[name][path][()]
        if data.shape != dims:
            failures.append(f"{name}:{path}: shape {data.shape}, the XDMF says {dims}")
        if path == "/polyvertex" and (data != range(dims[0])).any():
            failures.append(f"{name}:/polyvertex is not 0, 1, ..., {dims[0] - 1}")
    for f in files.values():
        f.close()
# The index file links every step the XDMF lists. The writer replaces the index first and
# the XDMF after it, so a kill between the two leaves the index one completed step ahead:
# both list only steps that are complete, and every linked step must open.
with h5py.File(os.path.join(folder, "particles.h5"), "r") as f:
    steps = sorted(k for k in f.keys() if k.startswith("step_"))
    if not len(grids) <= len(steps) <= len(grids) + 1:
        failures.append(f"particles.h5 links {len(steps)} steps, the XDMF lists {len(grids)}")
    for k in steps:
        f[k]["position"][()]
pvd = ET.parse(os.path.join(folder, "particles.pvd")).getroot()
for ds in pvd.iter("DataSet"):
    if not os.path.getsize(os.path.join(folder, ds.attrib["file"])):
        failures.append(f"{ds.attrib['file']} is empty")
leftovers = [n for n in os.listdir(folder) if n.endswith(".tmp")]
print(f"{len(grids)} XDMF steps and {len(pvd.findall('.//DataSet'))} PVD steps readable; "
      f"temporary files left: {leftovers}")
if failures:
    print("\n".join("FAIL: " + m for m in failures))
    sys.exit(1)
