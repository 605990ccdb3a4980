"""Archimedes (data/scenes/archimedes_floating.yaml, archimedes_sinking.yaml): a cube of 500
or 1500 kg/m^3 dropped onto water floats half submerged or sinks. The water's near half is
cut away; the cube (no dissolution) is drawn in one colour."""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import solvo_view  # noqa: E402

VIEW = solvo_view.View(
    "archimedes", times=[0.0, 0.2, 0.6, 2.0],
    direction=(0.4, 0.3, 1.0), cut_fluid=True,
)

if __name__ == "__main__":
    solvo_view.main(VIEW)
