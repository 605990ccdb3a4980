"""Dam break (data/scenes/dam_break.yaml): the water column collapses, runs along the
floor, climbs the far wall (t = 0.44 s) and falls back; seen from the front, above."""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import solvo_view  # noqa: E402

VIEW = solvo_view.View("dam_break", times=[0.0, 0.3, 0.6, 1.5], direction=(0.25, 0.5, 1.0))

if __name__ == "__main__":
    solvo_view.main(VIEW)
