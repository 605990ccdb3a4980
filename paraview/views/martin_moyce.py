"""Martin & Moyce (1952) column collapse (data/scenes/martin_moyce.yaml): the surge front
runs along the floor of a narrow tank; seen from the front."""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import solvo_view  # noqa: E402

VIEW = solvo_view.View("martin_moyce", times=[0.0, 0.05, 0.1, 0.2], direction=(0.0, 0.3, 1.0))

if __name__ == "__main__":
    solvo_view.main(VIEW)
