"""Spinning bunny (paper Fig. 4; data/scenes/spinning_bunny.yaml and
spinning_bunny_no_spin.yaml): a bunny of solute turns at 4 rad/s in still water and
dissolves. The water's near half is cut away; the bunny is coloured by its excitation."""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import solvo_view  # noqa: E402

VIEW = solvo_view.View(
    "spinning_bunny", times=[0.0, 0.3, 0.6, 1.0],
    direction=(0.3, 0.6, 1.0), cut_fluid=True,
)

if __name__ == "__main__":
    solvo_view.main(VIEW)
