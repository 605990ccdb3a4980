"""Runs a script under pvpython with the unpacked ParaView Python package first on sys.path."""
import os
import runpy
import sys

sys.path.insert(0, os.environ["SOLVO_PARAVIEW_PYTHON"])
for name in [m for m in sys.modules if m.split(".")[0] in ("vtkmodules", "paraview", "vtk")]:
    del sys.modules[name]
if len(sys.argv) < 2:
    sys.exit("usage: scripts/pvpython SCRIPT.py [ARGS...]")
script = sys.argv[1]
sys.argv = sys.argv[1:]
runpy.run_path(script, run_name="__main__")
