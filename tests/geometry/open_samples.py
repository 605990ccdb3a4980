"""Opens `solvo sample` outputs in ParaView and checks them against their JSON metrics.

usage: scripts/pvpython open_samples.py FOLDER NAME...
"""
import json
import sys

from paraview import servermanager
from paraview.simple import OpenDataFile
from vtkmodules.numpy_interface import dataset_adapter as dsa

folder, names = sys.argv[1], sys.argv[2:]
failures = []


def check(condition, message):
    if not condition:
        failures.append(message)


for name in names:
    with open(f"{folder}/{name}.json") as f:
        info = json.load(f)
    count = info["metrics"]["count"]
    check(count > 2500, f"{name}: only {count} samples")
    check(0 < info["metrics"]["rho_avg"] < 1.2, f"{name}: rho_avg {info['metrics']['rho_avg']}")
    for ext in ("xdmf", "pvd"):
        reader = OpenDataFile(f"{folder}/{name}.{ext}")
        check(reader is not None, f"{name}.{ext}: ParaView cannot open it")
        if reader is None:
            continue
        reader.UpdatePipeline(0.0)
        data = servermanager.Fetch(reader)
        if data.IsA("vtkCompositeDataSet"):
            data = data.GetBlock(0)
        check(data.GetNumberOfPoints() == count,
              f"{name}.{ext}: {data.GetNumberOfPoints()} points, JSON says {count}")
        arrays = dsa.WrapDataObject(data).PointData
        for field in ("volume_mass", "surface", "signed_distance", "phase"):
            check(field in arrays.keys(), f"{name}.{ext}: no field {field}")
        if "signed_distance" in arrays.keys():
            check(float(max(arrays["signed_distance"])) <= 1e-6,
                  f"{name}.{ext}: a sample lies outside the shape")
        if "volume_mass" in arrays.keys():
            total = float(sum(arrays["volume_mass"]))
            check(abs(total - info["volume_mass"]["total"]) < 1e-3 * total,
                  f"{name}.{ext}: volume mass {total} vs JSON {info['volume_mass']['total']}")

for f in failures:
    print("FAIL:", f)
print(f"{len(names)} sample sets opened, {len(failures)} failures")
sys.exit(1 if failures else 0)
