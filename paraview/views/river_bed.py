"""River bed (paper Fig. 15; data/scenes/river_bed*.yaml, also river_bed_sediment*.yaml): water
driven along a periodic channel over procedural terrain; the eroded particles, water that was
bed (or grains, with sediment), in red; the terrain in one colour; seen from above and
downstream, the near half of the water cut away."""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import solvo_view  # noqa: E402

VIEW = solvo_view.View("river_bed", times=[0.0, 0.75, 1.5, 3.0], direction=(0.5, 0.9, 0.8),
                       cut_fluid=True, excitation=False, eroded=True)

if __name__ == "__main__":
    solvo_view.main(VIEW)
