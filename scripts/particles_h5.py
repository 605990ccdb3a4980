"""A run's particles.h5 for the analysis scripts, through the solvo_analysis package (python/;
docs/analysis.md): the scripts import it from the source tree, no installation needed."""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "python"))
import solvo_analysis as sa  # noqa: E402


def outputs(folder):
    """Each output of FOLDER/particles.h5 in the order written (time increasing), as a
    solvo_analysis Step: step["column"], step.time, step.select("solid")."""
    with sa.open_run(folder) as run:
        yield from run


def fluid_near(g, x, xs, h):
    """Mask of the fluid particles of step G within h of the sphere around the solid xs
    (centre: its mean). A particle that turned fluid in the output's step has no SPH density
    yet (its first density pass is the next step's): left out."""
    centre = xs.mean(axis=0)
    reach = np.sqrt(((xs - centre) ** 2).sum(axis=1)).max() + h
    return g.select("fluid") & (g["density"] > 0) & (((x - centre) ** 2).sum(axis=1) < reach**2)



