"""The remaining solid volume of one run against time (scripts/dissolution-curves.py,
scripts/pour-counts.py and scripts/resolution-ensemble.py read runs through it).

curve(FOLDER or FOLDER:NAME) -> (times, fraction left). Each solid particle stands for V / N
of its solid, so the remaining volume fraction is the fraction of its particles still solid.
The folder's dissolution.csv (the dissolution plugin's log, written even without writers) is
read when present, else particles.h5 (counted by particle id); the first solid of the scene,
or the solid NAME. Both through the solvo_analysis package (python/, docs/analysis.md).
"""
import os

from particles_h5 import sa


def curve(folder):
    folder, _, name = folder.partition(":")
    if os.path.exists(f"{folder}/dissolution.csv"):
        left = sa.read_dissolution_log(folder)
    else:
        with sa.open_run(folder) as run:
            left = sa.remaining_solid(run)
    _, fraction = left.of(name or left.names[0])
    return left.times, fraction
