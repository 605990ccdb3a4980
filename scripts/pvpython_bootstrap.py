"""Runs a script under pvpython with the unpacked ParaView Python package first on sys.path."""
import inspect
import os
import runpy
import sys

# ParaView 5.11 imports inspect.getargspec (removed in Python 3.11) when it loads a Python
# plugin (paraview/solvo_filters.py): give it the equivalent that remains.
if not hasattr(inspect, "getargspec"):
    inspect.getargspec = inspect.getfullargspec

sys.path.insert(0, os.environ["SOLVO_PARAVIEW_PYTHON"])
for name in [m for m in sys.modules if m.split(".")[0] in ("vtkmodules", "paraview", "vtk")]:
    del sys.modules[name]
if len(sys.argv) < 2:
    sys.exit("usage: scripts/pvpython SCRIPT.py [ARGS...]")
script = sys.argv[1]
sys.argv = sys.argv[1:]
runpy.run_path(script, run_name="__main__")
