"""Sampling methods (paper Fig. 7; data/scenes/sphere_samplers.yaml, run with each
sampler): the reduced sphere pour on a sphere of 8 000 particles; near half of the fluid cut
away, the sphere coloured by its excitation."""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import solvo_view  # noqa: E402

VIEW = solvo_view.View(
    "sphere_samplers", times=[0.0, 0.15, 0.3, 1.0],
    direction=(0.6, 0.5, 1.0), cut_fluid=True,
)

if __name__ == "__main__":
    solvo_view.main(VIEW)
