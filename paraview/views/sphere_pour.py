"""Sphere pour (paper Fig. 6; data/scenes/sphere_pour*.yaml, also the reduced
sphere_pour_small_*.yaml): a column of water falls on a fixed sphere of solute and dissolves
it. The fluid's near half is cut away so that the sphere shows, coloured by its excitation."""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import solvo_view  # noqa: E402

VIEW = solvo_view.View(
    "sphere_pour", times=[0.0, 0.15, 0.3, 1.0],
    direction=(0.6, 0.5, 1.0), cut_fluid=True,
)

if __name__ == "__main__":
    solvo_view.main(VIEW)
