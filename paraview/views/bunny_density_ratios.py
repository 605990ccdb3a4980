"""Density ratio (paper Fig. 11; data/scenes/bunny_density_ratios.yaml): three spinning
bunnies of 500, 1000 and 2000 kg/m^3 dissolve side by side. The water's near half is cut
away; the bunnies are coloured by their excitation."""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import solvo_view  # noqa: E402

VIEW = solvo_view.View(
    "bunny_density_ratios", times=[0.0, 0.3, 0.6, 1.0],
    direction=(0.0, 0.5, 1.0), cut_fluid=True,
)

if __name__ == "__main__":
    solvo_view.main(VIEW)
