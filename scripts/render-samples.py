"""Renders `solvo sample` outputs as a user would see them in ParaView: the samples of the
half of the shape behind a cut plane, as small spheres coloured by depth below the surface.

usage: scripts/pvpython render-samples.py OUT.png SAMPLES.pvd [SAMPLES.pvd ...]
Several inputs are drawn in a grid, each with its own view.
"""
import sys

from paraview.simple import (ColorBy, CreateRenderView, GetColorTransferFunction, OpenDataFile,
                             Render, SaveScreenshot, Show, Text, AssignViewToLayout,
                             CreateLayout, Clip)

out, inputs = sys.argv[1], sys.argv[2:]
layout = CreateLayout("samples")
views = []
for i, path in enumerate(inputs):
    reader = OpenDataFile(path)
    reader.UpdatePipeline(0.0)
    bounds = reader.GetDataInformation().GetBounds()
    centre = [(bounds[0] + bounds[1]) / 2, (bounds[2] + bounds[3]) / 2, (bounds[4] + bounds[5]) / 2]
    clip = Clip(Input=reader)
    clip.ClipType = "Plane"
    clip.ClipType.Origin = centre
    clip.ClipType.Normal = [0, 0, 1]
    clip.Crinkleclip = 1
    view = CreateRenderView()
    view.OrientationAxesVisibility = 0
    view.Background = [1, 1, 1]
    try:
        view.UseColorPaletteForBackground = 0
    except AttributeError:
        pass
    display = Show(clip, view)
    display.SetRepresentationType("Points")
    display.PointSize = 3
    display.RenderPointsAsSpheres = 1
    ColorBy(display, ("POINTS", "signed_distance"))
    lut = GetColorTransferFunction("signed_distance")
    lut.ApplyPreset("Viridis (matplotlib)", True)
    name = path.rsplit("/", 1)[-1].rsplit(".", 1)[0]
    label = Text(Text=name)
    label_display = Show(label, view)
    label_display.Color = [0, 0, 0]
    label_display.FontSize = 14
    view.CameraPosition = [centre[0], centre[1], centre[2] + 3 * (bounds[5] - bounds[4])]
    view.CameraFocalPoint = centre
    view.CameraViewUp = [0, 1, 0]
    view.CameraParallelProjection = 1
    view.CameraParallelScale = 0.55 * max(bounds[1] - bounds[0], bounds[3] - bounds[2])
    AssignViewToLayout(view=view, layout=layout, hint=i)
    views.append(view)
for v in views:
    Render(v)
# The layout splits into a grid: two columns, as many rows as needed.
rows = (len(inputs) + 1) // 2
SaveScreenshot(out, layout, ImageResolution=[900, 450 * rows])
print("wrote", out)
