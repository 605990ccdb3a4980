"""Reading a run's particles.h5 (the hdf5 writer, docs/output.md) for the analysis scripts."""
import h5py
import numpy as np

FLUID, SOLID = 0, 2


def outputs(folder):
    """Each output group step_NNNNNN of FOLDER/particles.h5, in the order of its time."""
    with h5py.File(f"{folder}/particles.h5", "r") as f:
        for name in sorted((k for k in f if k.startswith("step_")), key=lambda k: f[k].attrs["time"]):
            yield f[name]


def fluid_near(g, x, phase, xs, h):
    """Mask of the fluid particles within h of the sphere around the solid xs (centre: its
    mean). A particle that turned fluid in the output's step has no SPH density yet (its
    first density pass is the next step's): left out."""
    centre = xs.mean(axis=0)
    reach = np.sqrt(((xs - centre) ** 2).sum(axis=1)).max() + h
    return (phase == FLUID) & (g["density"][()] > 0) & (((x - centre) ** 2).sum(axis=1) < reach**2)
