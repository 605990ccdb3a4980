"""Renders a solvo run headless the way docs/gallery.md shows it (pvpython, ParaView 5.11).

The per-scene scripts beside this module (dam_break.py, sphere_pour.py, ...) each describe
one shipped scene with a `View` (times, camera direction, how solids are coloured) and call
`main`. The picture: fluid particles (phase 0) as points coloured by speed |v|, solid
particles (phase 2) coloured by their excitation E_s (Eq. 2) where the run has that column,
else in one colour; bubbles (phase 3) in green; sediment grains (phase 4) in red; walls
(phase 1) only as the outline of their box; one panel per time, in a grid in one PNG.
Usage of every script:

    scripts/pvpython paraview/views/SCENE.py RUN_FOLDER [--out FILE.png] [--source xdmf|pvd]
                     [--times T1 T2 ...] [--size W H] [--no-annotations]

RUN_FOLDER is what `solvo run SCENE --out RUN_FOLDER` wrote (particles.xdmf with
particles.h5, and/or particles.pvd with its .vtp files). Each time is snapped to the
nearest output step. Where there is no display, wrap the call in
`xvfb-run -a -s "-noreset -screen 0 1280x1024x24"` (tests/output/run_and_render.sh says why).
"""
import argparse
import math
import os
import sys
import tempfile
from dataclasses import dataclass
from typing import List, Optional, Tuple

from paraview import servermanager
from paraview import simple as pv
from vtkmodules.util import numpy_support
from vtkmodules.vtkIOImage import vtkPNGReader, vtkPNGWriter
from vtkmodules.vtkCommonDataModel import vtkImageData
import numpy as np

FLUID, WALL, SOLID, BUBBLE, SEDIMENT = 0, 1, 2, 3, 4
BACKGROUND = (1.0, 1.0, 1.0)  # white: a pixel of any other colour is drawn by something
# Fluid from light blue at rest to dark blue at speed; solids from yellow, no excitation,
# to dark red at the largest; one colour for solids of a run without an excitation column.
SPEED_COLOURS = ((0.62, 0.79, 0.96), (0.02, 0.12, 0.40))
EXCITATION_COLOURS = ((1.0, 0.85, 0.30), (0.60, 0.0, 0.05))
SOLID_COLOUR = (0.85, 0.45, 0.15)
BUBBLE_COLOUR = (0.05, 0.70, 0.35)  # bubbles (phase 3, their own block) in green
SEDIMENT_COLOUR = (0.90, 0.0, 0.0)  # eroded grains (phase 4, plugins/sediment) in red
OUTLINE_COLOUR = (0.35, 0.35, 0.35)


@dataclass
class View:
    """How one scene is shown."""

    name: str
    times: List[float]  # s; each snapped to the nearest output step
    direction: Tuple[float, float, float] = (0.4, 0.45, 1.0)  # from the focal point to the camera
    up: Tuple[float, float, float] = (0.0, 1.0, 0.0)
    cut_fluid: bool = False  # drop the fluid in front of a vertical plane through the centre
    point_size: Optional[float] = None  # pixels; None: about one particle spacing
    zoom: float = 1.0  # > 1 moves the camera closer
    speed_max: Optional[float] = None  # m/s; None: the 99th percentile over the panels
    panel: Tuple[int, int] = (400, 300)  # pixels of one panel
    columns: int = 2  # panels per row
    outline: bool = True  # the walls' box, or without walls the box around every particle
    excitation: bool = True  # solids coloured by E_s where the run has it; False: one colour
    eroded: bool = False  # fluid that was solid (dissolved_at >= 0) in red, as grains are


def open_run(folder: str, source: Optional[str] = None):
    """The reader of FOLDER/particles.xdmf (or .pvd); source 'xdmf' or 'pvd' forces one."""
    names = {"xdmf": "particles.xdmf", "pvd": "particles.pvd"}
    order = [source] if source else ["xdmf", "pvd"]
    for kind in order:
        path = os.path.join(os.path.abspath(folder), names[kind])
        if os.path.isfile(path):
            reader = pv.OpenDataFile(path)
            if reader is None:
                sys.exit(f"{path}: ParaView cannot open it")
            return reader, path
    wanted = " or ".join(names[k] for k in order)
    sys.exit(f"{folder}: no {wanted} here; is it the --out folder of a solvo run?")


def _dataset(reader, t):
    reader.UpdatePipeline(t)  # the proxy's method: 0.0 is a time here, not "no time"
    data = servermanager.Fetch(reader)
    if data.IsA("vtkCompositeDataSet"):  # the particles first, then blocks of their own
        it = data.NewIterator()
        it.InitTraversal()
        data = it.GetCurrentDataObject()
    return data


def _array(data, name):
    a = data.GetPointData().GetArray(name)
    return None if a is None else numpy_support.vtk_to_numpy(a)


def _snap(reader, wanted):
    steps = reader.TimestepValues  # one time step comes as a bare float, more as a list
    times = ([steps] if isinstance(steps, (int, float)) else list(steps)) or [0.0]
    return [min(times, key=lambda s: abs(s - t)) for t in wanted]


def _measure(reader, times):
    """Bounds of every particle, the fluid speed scale and the solid excitation scale."""
    lo, hi = np.full(3, np.inf), np.full(3, -np.inf)
    walls_lo, walls_hi = np.full(3, np.inf), np.full(3, -np.inf)
    speeds, excitations, has_excitation = [], [], False
    spacing = {}
    for t in times:
        data = _dataset(reader, t)
        if data.GetNumberOfPoints() == 0:
            continue
        x = numpy_support.vtk_to_numpy(data.GetPoints().GetData())
        phase = _array(data, "phase")
        phase = np.zeros(len(x), int) if phase is None else phase
        lo, hi = np.minimum(lo, x.min(0)), np.maximum(hi, x.max(0))
        for p, fill in ((FLUID, 1.0), (SOLID, math.pi / 6)):
            # Particle spacing from the first time a phase shows: its box's volume over its
            # count; fluid starts as a block, solids fill about a sphere's share of their box.
            if p not in spacing and (phase == p).sum() > 1:
                ext = np.ptp(x[phase == p], axis=0)
                ext = ext[ext > 0]
                vol = float(np.prod(ext)) * fill if len(ext) == 3 else 0.0
                spacing[p] = (vol / (phase == p).sum()) ** (1 / 3) if vol > 0 else None
        if (phase == WALL).any():
            walls_lo = np.minimum(walls_lo, x[phase == WALL].min(0))
            walls_hi = np.maximum(walls_hi, x[phase == WALL].max(0))
        v = _array(data, "velocity")
        if v is not None and (phase == FLUID).any():
            speeds.append(np.linalg.norm(v[phase == FLUID], axis=1))
        e = _array(data, "excitation")
        if e is not None:
            has_excitation = True
            if (phase == SOLID).any():
                excitations.append(e[phase == SOLID])
    if not np.isfinite(lo).all():
        sys.exit("the run has no particles at the chosen times")
    # The 99th percentile: a few splashed particles should not wash out the colour scale.
    speed = float(np.percentile(np.concatenate(speeds), 99)) if speeds else 1.0
    excitation = float(np.percentile(np.concatenate(excitations), 99)) if excitations else 0.0
    walls = (walls_lo, walls_hi) if np.isfinite(walls_lo).all() else None
    scales = dict(speed=max(speed, 1e-6), excitation=max(excitation, 1e-30), spacing=spacing)
    return (lo, hi), walls, has_excitation, scales


def _phase(source, value):
    t = pv.Threshold(Input=source)
    # Set one by one, the range last: given to the constructor, ParaView may reset the
    # range to the array's whole range once the input's arrays are known.
    t.Scalars = ["POINTS", "phase"]
    t.ThresholdMethod = "Between"
    t.LowerThreshold = t.UpperThreshold = value
    return t


def _outline(lo, hi, render_view):
    box = pv.Box(XLength=hi[0] - lo[0], YLength=hi[1] - lo[1], ZLength=hi[2] - lo[2],
                 Center=list((lo + hi) / 2))
    d = pv.Show(pv.Outline(Input=box), render_view)
    d.ColorArrayName = ["POINTS", ""]
    d.AmbientColor = d.DiffuseColor = OUTLINE_COLOUR
    d.LineWidth = 1.5


def _points(display, size):
    display.SetRepresentationType("Points")
    display.PointSize = size
    display.RenderPointsAsSpheres = 1


def _style(bar, corner):
    bar.TitleColor = bar.LabelColor = [0.1, 0.1, 0.1]
    bar.WindowLocation = corner
    bar.ScalarBarLength = 0.3
    bar.AutomaticLabelFormat = 0
    bar.LabelFormat = bar.RangeLabelFormat = "%.2g"


def render(reader, view: View, times, annotate=True):
    """One RGB image (H, W, 3) of uint8 per time, all with the same camera and colour scales."""
    times = _snap(reader, times)
    (lo, hi), walls, has_excitation, scales = _measure(reader, times)
    has_excitation = has_excitation and view.excitation
    speed_max = view.speed_max or scales["speed"]
    excitation_max = scales["excitation"]
    w, h = view.panel
    rv = pv.CreateView("RenderView")
    rv.ViewSize = [w, h]
    rv.OrientationAxesVisibility = 0
    rv.UseColorPaletteForBackground = 0
    rv.Background = list(BACKGROUND)
    rv.EnableRenderOnInteraction = 0

    centre = (lo + hi) / 2
    d = np.array(view.direction, float)
    d /= np.linalg.norm(d)
    # Camera: looks along -direction at the centre of every particle of every panel, as
    # close as it can with the box around them inside the view (5 % margin), then `zoom`.
    angle = 30.0
    tan = math.tan(math.radians(angle / 2))
    right = np.cross(-d, view.up)
    right /= np.linalg.norm(right)
    up = np.cross(right, -d)
    corners = np.array([[x, y, z] for x in (lo[0], hi[0]) for y in (lo[1], hi[1])
                        for z in (lo[2], hi[2])]) - centre
    half_w, half_h = np.abs(corners @ right).max(), np.abs(corners @ up).max()
    near = float((corners @ d).max())
    distance = near + 1.05 * max(half_h / tan, half_w / (tan * w / h))
    distance /= view.zoom
    rv.CameraFocalPoint = list(centre)
    rv.CameraPosition = list(centre + d * distance)
    rv.CameraViewUp = list(view.up)
    rv.CameraViewAngle = angle
    rv.CameraParallelProjection = 0
    pixels_per_metre = h / (2 * distance * tan)

    def size(phase, factor):
        if view.point_size:
            return view.point_size * factor
        spacing = scales["spacing"].get(phase) or scales["spacing"].get(FLUID) or 0.0
        return float(np.clip(spacing * pixels_per_metre, 2.0, 12.0))

    fluid = _phase(reader, FLUID)
    if view.cut_fluid:
        fluid = pv.Clip(Input=fluid, ClipType="Plane", Invert=1, Crinkleclip=1)
        # A vertical plane through the centre, facing the camera: solids in the middle of
        # the tank show in section, the water behind them stays. Invert keeps the far side.
        up_axis = np.array(view.up, float) / np.linalg.norm(view.up)
        normal = d - (d @ up_axis) * up_axis
        fluid.ClipType.Origin = list(centre)
        fluid.ClipType.Normal = list(normal if np.linalg.norm(normal) > 1e-6 else d)
    shown = pv.Show(fluid, rv)
    _points(shown, size(FLUID, 1.0))
    pv.ColorBy(shown, ("POINTS", "velocity", "Magnitude"))
    speed_lut = pv.GetColorTransferFunction("velocity")
    speed_lut.VectorMode = "Magnitude"
    speed_lut.RGBPoints = [0.0, *SPEED_COLOURS[0], speed_max, *SPEED_COLOURS[1]]
    speed_lut.ColorSpace = "Lab"
    speed_lut.AutomaticRescaleRangeMode = "Never"

    solid = pv.Show(_phase(reader, SOLID), rv)
    _points(solid, size(SOLID, 1.2))
    if has_excitation:
        pv.ColorBy(solid, ("POINTS", "excitation"))
        e_lut = pv.GetColorTransferFunction("excitation")
        e_lut.RGBPoints = [0.0, *EXCITATION_COLOURS[0], excitation_max, *EXCITATION_COLOURS[1]]
        e_lut.ColorSpace = "Lab"
        e_lut.AutomaticRescaleRangeMode = "Never"
    else:
        solid.ColorArrayName = ["POINTS", ""]
        solid.AmbientColor = solid.DiffuseColor = SOLID_COLOUR

    bubbles = pv.Show(_phase(reader, BUBBLE), rv)  # nothing where the run has none
    _points(bubbles, size(FLUID, 0.8))
    bubbles.ColorArrayName = ["POINTS", ""]
    bubbles.AmbientColor = bubbles.DiffuseColor = BUBBLE_COLOUR

    grains = pv.Show(_phase(reader, SEDIMENT), rv)  # nothing where the run has none
    _points(grains, size(SOLID, 1.2))
    grains.ColorArrayName = ["POINTS", ""]
    grains.AmbientColor = grains.DiffuseColor = SEDIMENT_COLOUR

    if view.eroded:
        # The analysis package's "dissolved": fluid particles with dissolved_at >= 0.
        eroded = pv.Threshold(Input=_phase(reader, FLUID))
        eroded.Scalars = ["POINTS", "dissolved_at"]
        eroded.ThresholdMethod = "Between"
        eroded.LowerThreshold, eroded.UpperThreshold = 0.0, 1e30
        shown_eroded = pv.Show(eroded, rv)
        _points(shown_eroded, size(SOLID, 1.2))
        shown_eroded.ColorArrayName = ["POINTS", ""]
        shown_eroded.AmbientColor = shown_eroded.DiffuseColor = SEDIMENT_COLOUR

    if view.outline:
        _outline(*(walls if walls else (lo, hi)), rv)


    images = []
    with tempfile.TemporaryDirectory() as tmp:
        for i, t in enumerate(times):
            labels = []
            if annotate:
                text = pv.Text(Text=f"t = {t:.2f} s")
                label = pv.Show(text, rv)
                label.WindowLocation = "Upper Left Corner"
                label.FontSize = 14
                label.Color = [0.1, 0.1, 0.1]
                labels.append(text)
                last = i == len(times) - 1
                bar = pv.GetScalarBar(speed_lut, rv)
                bar.Visibility = int(last)
                bar.Title, bar.ComponentTitle = "speed", "(m/s)"
                _style(bar, "Upper Right Corner")
                if has_excitation:
                    ebar = pv.GetScalarBar(pv.GetColorTransferFunction("excitation"), rv)
                    ebar.Visibility = int(last)
                    ebar.Title, ebar.ComponentTitle = "E_s", "(J)"
                    _style(ebar, "Lower Right Corner")
            rv.ViewTime = t
            path = os.path.join(tmp, f"{i}.png")
            pv.SaveScreenshot(path, rv, ImageResolution=[w, h], TransparentBackground=0)
            images.append(read_png(path))
            for text in labels:
                pv.Hide(text, rv)
                pv.Delete(text)
    pv.Delete(rv)
    return images, times


def read_png(path):
    """An (H, W, 3) uint8 array, row 0 at the top."""
    r = vtkPNGReader()
    r.SetFileName(path)
    r.Update()
    img = r.GetOutput()
    w, h, _ = img.GetDimensions()
    a = numpy_support.vtk_to_numpy(img.GetPointData().GetScalars()).reshape(h, w, -1)
    return a[::-1, :, :3].copy()


def write_png(array, path):
    h, w, c = array.shape
    img = vtkImageData()
    img.SetDimensions(w, h, 1)
    flat = np.ascontiguousarray(array[::-1]).reshape(-1, c)
    img.GetPointData().SetScalars(numpy_support.numpy_to_vtk(flat, deep=True))
    writer = vtkPNGWriter()
    writer.SetCompressionLevel(9)
    writer.SetFileName(path)
    writer.SetInputData(img)
    writer.Write()


def montage(images, columns):
    """Panels left to right, top to bottom; a missing panel stays background."""
    h, w, _ = images[0].shape
    rows = -(-len(images) // columns)
    out = np.empty((rows * h, columns * w, 3), np.uint8)
    out[:] = (np.array(BACKGROUND) * 255).astype(np.uint8)
    for i, img in enumerate(images):
        r, c = divmod(i, columns)
        out[r * h:(r + 1) * h, c * w:(c + 1) * w] = img
    return out


def drawn_pixels(image):
    """How many pixels differ from the background colour."""
    background = (np.array(BACKGROUND) * 255).astype(np.uint8)
    return int(np.any(image != background, axis=2).sum())


def main(view: View, argv=None):
    p = argparse.ArgumentParser(description=f"Renders a run of {view.name} (paraview/views).")
    p.add_argument("run", help="the --out folder of a solvo run")
    p.add_argument("--out", help=f"PNG to write (default RUN/{view.name}.png)")
    p.add_argument("--source", choices=["xdmf", "pvd"], help="which output to read "
                   "(default: particles.xdmf if present, else particles.pvd)")
    p.add_argument("--times", type=float, nargs="+", help=f"s (default {view.times})")
    p.add_argument("--size", type=int, nargs=2, metavar=("W", "H"),
                   help=f"pixels of one panel (default {view.panel[0]} {view.panel[1]})")
    p.add_argument("--no-annotations", action="store_true", help="no time labels, no colour bars")
    a = p.parse_args(argv)
    if a.size:
        view.panel = tuple(a.size)
    reader, path = open_run(a.run, a.source)
    images, times = render(reader, view, a.times or view.times, annotate=not a.no_annotations)
    out = a.out or os.path.join(a.run, f"{view.name}.png")
    write_png(montage(images, view.columns), out)
    print(f"{out}: {view.name} from {path} at t = " + ", ".join(f"{t:g}" for t in times) + " s")
