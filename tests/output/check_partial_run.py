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
with h5py.File(os.path.join(folder, "particles.h5"), "r") as f:
    for grid in grids:
        for item in grid.iter("DataItem"):
            if item.attrib.get("Format") != "HDF":
                continue  # the HyperSlab around /polyvertex and its start-stride-count
            name, path = item.text.split(":")
            dims = tuple(int(d) for d in item.attrib["Dimensions"].split())
            data = f[path][()]
            if data.shape != dims:
                failures.append(f"{path}: shape {data.shape}, the XDMF says {dims}")
        # The Polyvertex connectivity: the first N rows of /polyvertex must be 0 .. N - 1.
        n = int(grid.find("Topology").attrib["NumberOfElements"])
        if (f["polyvertex"][:n] != range(n)).any():
            failures.append(f"/polyvertex does not start 0, 1, ..., {n - 1}")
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
