"""Sampling resolution (paper Fig. 5; data/scenes/bunny_resolutions.yaml): four spinning
bunnies sampled at 6 mm, 4 mm and non-homogeneously dissolve in one tank. The water's near
half is cut away; the bunnies are coloured by their excitation."""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import solvo_view  # noqa: E402

VIEW = solvo_view.View(
    "bunny_resolutions", times=[0.0, 0.3, 0.6, 1.0],
    direction=(0.0, 1.0, 0.6), cut_fluid=True,
)

if __name__ == "__main__":
    solvo_view.main(VIEW)
