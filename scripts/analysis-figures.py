"""The pictures of docs/analysis.md: each solvo ParaView filter's result on real runs.

usage: xvfb-run -a scripts/pvpython scripts/analysis-figures.py POUR_RUN DAM_BREAK_RUN FIGURES_DIR
POUR_RUN: a run of data/scenes/sphere_pour_small_coarse.yaml; DAM_BREAK_RUN: a run of
data/scenes/martin_moyce.yaml (scripts/analysis-figures.sh makes both). Writes
analysis_select_phase.png, analysis_excitation_ratio.png, analysis_remaining_solid.png and
analysis_surge_front.png, as a user gets them from the Filters > solvo menu.
"""
import os
import sys

from paraview.simple import (ColorBy, CreateView, GetColorTransferFunction, GetScalarBar,
                             LoadPlugin, OpenDataFile, Render, SaveScreenshot, Show, Text)

here = os.path.dirname(os.path.abspath(__file__))
pour, dam, figures = sys.argv[1:4]
LoadPlugin(os.path.join(here, "..", "paraview", "solvo_filters.py"), ns=globals())
os.makedirs(figures, exist_ok=True)


def render_view():
    view = CreateView("RenderView")
    view.OrientationAxesVisibility = 0
    try:
        view.UseColorPaletteForBackground = 0
    except AttributeError:
        pass
    view.Background = [1, 1, 1]
    return view


def caption(view, text):
    label = Show(Text(Text=text), view)
    label.Color = [0, 0, 0]
    label.FontSize = 13
    label.WindowLocation = "Upper Left Corner"


def camera(view, focal, distance):
    view.CameraFocalPoint = focal
    view.CameraPosition = [focal[0] + 0.55 * distance, focal[1] + 0.45 * distance,
                           focal[2] + distance]
    view.CameraViewUp = [0, 1, 0]


reader = OpenDataFile(os.path.join(pour, "particles.xdmf"))
last = reader.TimestepValues[-1]

# Select phase: the solid left and the dissolved particles at the last output.
view = render_view()
view.ViewTime = last
for name, colour, size in (("solid", [0.55, 0.55, 0.6], 5), ("dissolved", [0.95, 0.45, 0.1], 4)):
    shown = Show(SolvoSelectPhase(Input=reader, Phase=name), view)  # noqa: F821 (plugin)
    shown.SetRepresentationType("Points")
    shown.ColorArrayName = ["POINTS", ""]
    shown.AmbientColor = shown.DiffuseColor = colour
    shown.PointSize = size
    shown.RenderPointsAsSpheres = 1
camera(view, [0.1, 0.06, 0.1], 0.22)
caption(view, f"Select phase: solid (grey), dissolved (orange)\nsphere pour, t = {last:.2f} s")
SaveScreenshot(os.path.join(figures, "analysis_select_phase.png"), view, ImageResolution=[800, 600])

# Excitation ratio: E_s / E0 over the solid at the last output.
view = render_view()
view.ViewTime = last
solid = SolvoSelectPhase(Input=SolvoExcitationRatio(Input=reader), Phase="solid")  # noqa: F821
shown = Show(solid, view)
shown.SetRepresentationType("Points")
shown.PointSize = 6
shown.RenderPointsAsSpheres = 1
ColorBy(shown, ("POINTS", "excitation_ratio"))
lut = GetColorTransferFunction("excitation_ratio")
lut.ApplyPreset("Inferno (matplotlib)", True)
lut.RescaleTransferFunction(0.0, 1.0)
bar = GetScalarBar(lut, view)
bar.Title = "E_s / E0"
bar.ComponentTitle = ""
bar.TitleColor = bar.LabelColor = [0, 0, 0]
shown.SetScalarBarVisibility(view, True)
camera(view, [0.1, 0.05, 0.1], 0.14)
caption(view, f"Excitation ratio E_s / E0 of the solid\nsphere pour, t = {last:.2f} s")
SaveScreenshot(os.path.join(figures, "analysis_excitation_ratio.png"), view, ImageResolution=[800, 600])


def chart(source, x, series, title, ytitle, out):
    view = CreateView("XYChartView")
    view.ChartTitle = title
    view.ChartTitleFontSize = 16
    view.LeftAxisTitleFontSize = view.BottomAxisTitleFontSize = 14
    view.LeftAxisTitle = ytitle
    view.BottomAxisTitle = "t (s)"
    shown = Show(source, view)
    shown.UseIndexForXAxis = 0
    shown.XArrayName = x
    shown.SeriesVisibility = series
    shown.SeriesLineThickness = sum(([s, "3"] for s in series), [])
    Render(view)
    SaveScreenshot(out, view, ImageResolution=[800, 500])


# Remaining solid: the table over time, in a line chart.
chart(SolvoRemainingSolid(Input=reader), "time", ["sphere_fraction"],  # noqa: F821
      "Remaining solid: sphere pour", "remaining volume fraction",
      os.path.join(figures, "analysis_remaining_solid.png"))

# Surge front: the Martin & Moyce dam break at a/10.
dam_reader = OpenDataFile(os.path.join(dam, "particles.xdmf"))
chart(SolvoSurgeFront(Input=dam_reader), "time", ["front"],  # noqa: F821
      "Surge front: Martin & Moyce, d = a/10", "front x (m)",
      os.path.join(figures, "analysis_surge_front.png"))
print("wrote", figures)
