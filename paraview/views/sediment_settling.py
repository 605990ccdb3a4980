"""Sediment (data/scenes/sediment_settling.yaml): the water column breaks over the bed and
erodes its top; the eroded grains (red) are carried off and settle back where the water has
calmed; seen from the front."""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import solvo_view  # noqa: E402

# The solids in one colour (not by E_s), so that the red grains stand out; the near half of
# the water cut away.
VIEW = solvo_view.View("sediment_settling", times=[0.0, 0.3, 0.6, 1.0], direction=(0.0, 0.3, 1.0),
                       cut_fluid=True, excitation=False)

if __name__ == "__main__":
    solvo_view.main(VIEW)
