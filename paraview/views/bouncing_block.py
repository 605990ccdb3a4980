"""Bouncing block (data/scenes/bouncing_block.yaml): ballistic particles thrown into a box
(gravity_box), bouncing off its floor and walls; coloured by speed."""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import solvo_view  # noqa: E402

VIEW = solvo_view.View("bouncing_block", times=[0.0, 0.3, 0.6, 1.2], direction=(0.5, 0.4, 1.0))

if __name__ == "__main__":
    solvo_view.main(VIEW)
