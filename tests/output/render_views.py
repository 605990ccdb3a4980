"""Renders a run of the small scene with the views of paraview/views/ and checks that the
pictures show particles, not a blank view.

usage: scripts/pvpython render_views.py FOLDER

1. The small scene from its .xdmf and from its .pvd (solvo_view.render, no time labels, no
   colour bars, no outline: the particles are then all that is drawn), at its first and last
   output. Each image must have at least MIN_PIXELS pixels that are not the background, and
   the two files' images must agree (the same float32 positions and speeds, the same camera).
2. Every per-scene view of paraview/views/ on the same run, at its last time (snapped to
   the run's last output), each image again with at least MIN_PIXELS drawn pixels.
The images are written into FOLDER/views/ to look at.
"""
import glob
import os
import runpy
import sys

here = os.path.dirname(os.path.abspath(__file__))
views = os.path.join(here, "..", "..", "paraview", "views")
sys.path.insert(0, views)
import solvo_view  # noqa: E402

folder = sys.argv[1]
out = os.path.join(folder, "views")
os.makedirs(out, exist_ok=True)
failures = []

# The small scene is a 7 x 9 x 7 block; from any direction at least one face of 7 x 7 = 49
# particles is in front, each drawn as a sphere at least 2 pixels across (the helper's
# smallest point size), so a picture of it has at least 49 * pi * 1^2 = 154 pixels that are
# not the background. A blank view has none (the background is one flat colour).
MIN_PIXELS = 150
# The .xdmf and the .pvd hold the same float32 data and are drawn with the same camera and
# colours: their images may differ only by rasterisation noise, here 1 % of the drawn pixels.
MAX_DIFFERENT = 0.01

images = {}
for source in ("xdmf", "pvd"):
    reader, path = solvo_view.open_run(folder, source)
    view = solvo_view.View("small_scene", times=[0.0, 1e9], outline=False)
    frames, times = solvo_view.render(reader, view, view.times, annotate=False)
    images[source] = frames
    for frame, t in zip(frames, times):
        solvo_view.write_png(frame, os.path.join(out, f"small_scene_{source}_t{t:g}.png"))
        drawn = solvo_view.drawn_pixels(frame)
        print(f"{path} at t = {t:g} s: {drawn} drawn pixels of {frame.shape[0] * frame.shape[1]}")
        if drawn < MIN_PIXELS:
            failures.append(f"{path} at t = {t:g} s: {drawn} pixels drawn, expected at least "
                            f"{MIN_PIXELS} (a blank view?)")
for a, b in zip(images["xdmf"], images["pvd"]):
    different = int((a != b).any(axis=2).sum())
    drawn = max(solvo_view.drawn_pixels(a), solvo_view.drawn_pixels(b), 1)
    print(f"xdmf and pvd images: {different} of {drawn} drawn pixels differ")
    if different > MAX_DIFFERENT * drawn:
        failures.append(f"the .xdmf and .pvd images differ in {different} of {drawn} pixels")

# Each per-scene view at its last time (the run's last output here), small and again with
# only the particles drawn (no labels, bars or outline), so that MIN_PIXELS means the same.
for script in sorted(glob.glob(os.path.join(views, "*.py"))):
    name = os.path.splitext(os.path.basename(script))[0]
    if name == "solvo_view":
        continue
    view = runpy.run_path(script, run_name="view")["VIEW"]
    view.outline, view.panel = False, (200, 150)
    reader, _ = solvo_view.open_run(folder)
    frames, times = solvo_view.render(reader, view, view.times[-1:], annotate=False)
    solvo_view.write_png(frames[0], os.path.join(out, f"{name}.png"))
    drawn = [solvo_view.drawn_pixels(frame) for frame in frames]
    for d, t in zip(drawn, times):
        if d < MIN_PIXELS:
            failures.append(f"paraview/views/{name}.py at t = {t:g} s: {d} pixels drawn, "
                            f"expected at least {MIN_PIXELS} (a blank view?)")
    print(f"paraview/views/{name}.py: " +
          ", ".join(f"{d} pixels drawn at t = {t:g} s" for d, t in zip(drawn, times)))

if failures:
    print("\n".join("FAIL: " + f for f in failures))
    sys.exit(1)
print("the views draw the particles from the .xdmf and the .pvd: OK")
