"""Two antacid pills (paper Fig. 14; data/scenes/antacid_pills.yaml) drop into a glass of
water, sink, land on each other and dissolve. The water's near half is cut away; the pills
are coloured by their excitation."""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import solvo_view  # noqa: E402

VIEW = solvo_view.View(
    "antacid_pills", times=[0.0, 0.15, 0.6, 2.0],
    direction=(0.4, 0.4, 1.0), cut_fluid=True,
)

if __name__ == "__main__":
    solvo_view.main(VIEW)
