"""pvpython loads solvo's ParaView plugin (paraview/solvo_filters.py), applies every filter to a
run and compares the values with the solvo_analysis package's on the same files, then checks
that bad input gives a clear message in the output window, not a crash.

usage: scripts/pvpython check_plugin.py PLUGIN RUN NO_SOLID_RUN VTK_ONLY_FOLDER
(it writes hand-made runs, tests/analysis/handmade.py, beside NO_SOLID_RUN)
PLUGIN: the plugin file as `cmake --install` puts it (share/solvo/paraview/solvo_filters.py);
the package must then be imported from beside it (share/solvo/python), as users get it.
RUN: a run with a dissolving solid, both writers (tiny_dam_solid.yaml); NO_SOLID_RUN: a run
without solids (tests/output/small_scene.yaml); VTK_ONLY_FOLDER: a folder with a .pvd and
its .vtp files but no particles.h5.
Compared: Select phase, for every phase name at three outputs (the first, the first with
a dissolved particle, the last), holds exactly the package's
particles (by id); Remaining solid equals the package's table exactly and the dissolution
plugin's own log (dissolution.csv, counted in C++ by origin) in particles; Excitation ratio
equals the package's E_s / E0 per particle id (both divide the same float32 columns in
float64, so exactly); Surge front lies within one particle spacing of the package's. On the
hand-made run, Remaining solid and Surge front give the answers known by construction.
"""
import inspect
import math
import os
import sys

# ParaView 5.11 on Python 3.11 (docs/analysis.md): the plugin loader needs this first.
inspect.getargspec = getattr(inspect, "getargspec", inspect.getfullargspec)

from paraview import servermanager  # noqa: E402
from paraview.simple import LoadPlugin, OpenDataFile  # noqa: E402
from vtkmodules.numpy_interface import dataset_adapter as dsa  # noqa: E402
from vtkmodules.util.misc import calldata_type  # noqa: E402
from vtkmodules.vtkCommonCore import VTK_STRING, vtkCommand, vtkOutputWindow  # noqa: E402

import numpy as np  # noqa: E402

plugin, run_folder, no_solid, vtk_only = sys.argv[1:5]


class Errors:
    """The error texts shown in the output window (pvpython prints them to stderr too)."""

    def __init__(self):
        self.text = ""
        vtkOutputWindow.GetInstance().AddObserver(vtkCommand.ErrorEvent, self.seen)

    @calldata_type(VTK_STRING)
    def seen(self, caller, event, text):
        self.text += str(text)


log = Errors()
LoadPlugin(plugin, ns=globals())
import solvo_analysis as sa  # noqa: E402 (where the plugin found it)

failures = []


def check(condition, message):
    if not condition:
        failures.append(message)
        print("FAIL:", message)


def fetch(proxy, t=None):
    proxy.UpdatePipeline(t) if t is not None else proxy.UpdatePipeline()
    return dsa.WrapDataObject(servermanager.Fetch(proxy))


def column(table, name):
    return np.array(table.RowData[name], dtype=np.float64)


beside = os.path.realpath(os.path.join(os.path.dirname(plugin), "..", "python"))
check(os.path.realpath(sa.__file__).startswith(beside + os.sep),
      f"the plugin imported solvo_analysis from {sa.__file__}, not from {beside}")
run = sa.open_run(run_folder)
steps = list(run)
# Every filter carries its help text (the properties panel's "?").
probe = OpenDataFile(os.path.join(run_folder, "particles.xdmf"))
for name in ("SolvoSelectPhase", "SolvoExcitationRatio", "SolvoRemainingSolid", "SolvoSurgeFront"):
    doc = globals()[name](Input=probe).SMProxy.GetDocumentation()
    check(len(doc.GetShortHelp() or "") > 20 and len(doc.GetDescription() or "") > 80,
          f"{name}: no help text")
for reader_name in ("particles.xdmf", "particles.pvd"):
    reader = OpenDataFile(os.path.join(run_folder, reader_name))
    # One time step comes as a bare float, more as a list.
    t = reader.TimestepValues
    times = [t] if isinstance(t, (int, float)) else list(t)
    check(len(times) == len(steps), f"{reader_name}: {len(times)} times, the run has {len(steps)}")
    # Per-step filters at the first output, the first with a particle dissolved, and the last.
    first_gone = next((k for k, s in enumerate(steps) if s.select("dissolved").any()), 0)
    picked = sorted({0, first_gone, len(steps) - 1})
    check(first_gone > 0, "no output with a dissolved particle")
    for name in run.phase_names():
        select = SolvoSelectPhase(Input=reader, Phase=name)  # noqa: F821 (from the plugin)
        for t, step in [(times[k], steps[k]) for k in picked]:
            got = fetch(select, t)
            ids = sorted(np.array(got.PointData["id"]).tolist()) if got.GetNumberOfPoints() else []
            want = sorted(step["id"][step.select(name)].tolist())
            check(ids == want, f"{reader_name}: Select phase {name} at t = {t}: {len(ids)} "
                               f"particles, the package {len(want)}")
    ratio = SolvoExcitationRatio(Input=reader)  # noqa: F821
    for t, step in [(times[k], steps[k]) for k in picked]:
        got = fetch(ratio, t)
        by_id = dict(zip(np.array(got.PointData["id"]).tolist(),
                         np.array(got.PointData["excitation_ratio"]).tolist()))
        want = dict(zip(step["id"].tolist(), sa.excitation_ratio(step).tolist()))
        bad = [i for i, r in want.items() if not (r == by_id.get(i) or (math.isnan(r) and math.isnan(by_id.get(i, 0))))]
        check(not bad, f"{reader_name}: Excitation ratio at t = {t} differs for {len(bad)} particles")
        check(any(not math.isnan(r) for r in want.values()), f"t = {t}: no solid particle to compare")

    left = sa.remaining_solid(run)
    table = fetch(SolvoRemainingSolid(Input=reader))  # noqa: F821
    check(column(table, "time").tolist() == left.times.tolist(), f"{reader_name}: Remaining solid times")
    for k, name in enumerate(left.names):
        check(column(table, f"{name}_particles").tolist() == left.particles[:, k].tolist(),
              f"{reader_name}: Remaining solid {name}_particles differ from the package")
        check(column(table, f"{name}_fraction").tolist() == left.fraction[:, k].tolist(),
              f"{reader_name}: Remaining solid {name}_fraction differs from the package")
    front = sa.surge_front(run)
    table = fetch(SolvoSurgeFront(Input=reader))  # noqa: F821
    gap = np.abs(column(table, "front") - front.front).max()
    check(gap <= front.spacing, f"{reader_name}: Surge front {gap} m from the package's (> {front.spacing})")
    print(f"{reader_name}: {len(times)} steps; fronts within {gap:.2g} m; remaining "
          f"{left.names[0]} {left.particles[-1, 0]} of {left.particles[0, 0]}")

# The C++ log counts the same particles (by origin, not by id): an independent reference.
csv = sa.read_dissolution_log(run_folder)
check(csv.particles.tolist() == left.particles.tolist(), "package and dissolution.csv disagree")
check(left.particles[-1, 0] < left.particles[0, 0], "the test run dissolved nothing: no test")
check(not log.text.strip(), f"errors on good input: {log.text}")

# The hand-made run (handmade.py), whose answers are known by construction.
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import handmade  # noqa: E402

made = os.path.join(os.path.dirname(os.path.abspath(no_solid)), "handmade")
handmade.write(made)
handmade.write_xdmf(made)
reader = OpenDataFile(os.path.join(made, "particles.xdmf"))
table = fetch(SolvoRemainingSolid(Input=reader))  # noqa: F821
for name, fractions in handmade.FRACTION.items():
    check(column(table, f"{name}_fraction").tolist() == fractions,
          f"hand-made run: {name}_fraction {column(table, f'{name}_fraction').tolist()}, expected {fractions}")
table = fetch(SolvoSurgeFront(Input=reader))  # noqa: F821
check(np.abs(column(table, "front") - handmade.FRONT).max() < 1e-6,
      f"hand-made run: front {column(table, 'front').tolist()}, expected {handmade.FRONT}")
old = os.path.join(os.path.dirname(made), "older_layout")
handmade.write(old, phase_values=None)
handmade.write_xdmf(old)

# Bad input: a message naming the file and what is missing, and pvpython goes on.
cases = [
    (os.path.join(old, "particles.xdmf"), "SolvoSelectPhase", "no root attribute 'phase_values'"),
    (os.path.join(no_solid, "particles.xdmf"), "SolvoRemainingSolid", "no solid particles"),
    (os.path.join(no_solid, "particles.xdmf"), "SolvoExcitationRatio", "no point array 'excitation'"),
    (os.path.join(vtk_only, "particles.pvd"), "SolvoSelectPhase", "particles.h5: missing"),
    (os.path.join(vtk_only, "particles.pvd"), "SolvoSurgeFront", "particles.h5: missing"),
]
for path, filter_name, expected in cases:
    log.text = ""
    reader = OpenDataFile(path)
    fetch(globals()[filter_name](Input=reader), 0.0)
    text = log.text
    check(expected in text and os.path.dirname(path) in text,
          f"{filter_name} on {path}: output window says {text.strip()!r}, expected {expected!r}")
    print(f"{filter_name} on {os.path.basename(os.path.dirname(path))}: {text.strip()}")
log.text = ""
reader = OpenDataFile(os.path.join(run_folder, "particles.xdmf"))
fetch(SolvoSelectPhase(Input=reader, Phase="melted"), 0.0)  # noqa: F821
check("no phase 'melted'; known: fluid, boundary, solid, bubble, sediment, wall, dissolved" in log.text,
      f"unknown phase: {log.text.strip()!r}")

if failures:
    sys.exit(f"{len(failures)} failures")
print("plugin filters equal the package's values: OK")
