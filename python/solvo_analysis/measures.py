"""The measures of the paper's figures, from a run's particles.h5: remaining solid over time,
the dam-break surge front and the excitation ratio E_s / E0."""
from dataclasses import dataclass

import numpy as np

from .errors import LayoutError, NoSolidError


@dataclass
class RemainingSolid:
    """Remaining solid over time, one column per solid (or body).

    times (T,) s; names (S,); particles (T, S) solid particles left; fraction (T, S) the
    remaining volume fraction: each solid particle stands for V / N of its solid, so it is
    the share of its particles still solid. source: the file it came from.
    """

    times: np.ndarray
    names: list
    particles: np.ndarray
    fraction: np.ndarray
    source: str = ""

    def of(self, name):
        """(particles, fraction) of the solid NAME over time."""
        if name not in self.names:
            raise KeyError(f"{self.source}: no solid '{name}'; the run has {', '.join(self.names)}")
        k = self.names.index(name)
        return self.particles[:, k], self.fraction[:, k]


def remaining_solid(run, by="solid"):
    """Remaining solid of RUN (a Run) at every output, computed by particle id.

    The solid particles of the first output are grouped by the scene solid they were sampled
    in (`origin`, by="solid": what dissolution.csv counts) or by rigid body (`body`,
    by="body"); at each output a group's particles still solid (phase `solid` of the file's
    phase_values) are counted by id, whatever their rows. Raises NoSolidError where the
    first output has no solid particle, LayoutError where id or phase is not written.
    """
    first = run.step(0)
    solid_value = run.phase_value("solid")
    solid = first["phase"] == solid_value
    if not solid.any():
        raise NoSolidError(f"{run.path}: no solid particles at t = {first.time} s (no phase "
                           f"{solid_value}, 'solid' in phase_values): the scene has no solids")
    ids = first["id"]
    if by == "solid" and "origin" in first:
        key = first["origin"][solid].astype(np.int64) - 1
        scene = run.solid_names()
        label = lambda k: scene[k] if 0 <= k < len(scene) else f"solid_{k}"
    elif by in ("solid", "body") and "body" in first:
        key = first["body"][solid].astype(np.int64)
        label = lambda k: f"body_{k}"
    elif by in ("solid", "body"):
        key = np.zeros(int(solid.sum()), np.int64)
        label = lambda k: "solid"
    else:
        raise ValueError(f"remaining_solid: by is 'solid' or 'body', not {by!r}")
    groups = sorted(set(key.tolist()))
    members = [np.sort(ids[solid][key == k]) for k in groups]
    times, counts = [], []
    for step in run:
        now = step["id"][step["phase"] == solid_value]
        times.append(step.time)
        counts.append([int(np.count_nonzero(np.isin(m, now, assume_unique=True))) for m in members])
    counts = np.array(counts, dtype=np.int64)
    start = np.array([len(m) for m in members], dtype=np.int64)
    return RemainingSolid(times=np.array(times), names=[label(k) for k in groups],
                          particles=counts, fraction=counts / start, source=run.path)


@dataclass
class SurgeFront:
    """The surge front of a dam break over time: times (s); toe, the rule's particle (m);
    front = toe + spacing / 2 (m); spacing, the fluid spacing used (m; a numpy scalar of the
    positions' precision where it comes from the run)."""

    times: np.ndarray
    toe: np.ndarray
    front: np.ndarray
    spacing: float
    source: str = ""


def toe(x, spacing, neighbours=4, axis=0):
    """Largest coordinate AXIS of a particle of X (N, 3) with at least NEIGHBOURS others within
    two SPACINGs (so isolated spray is ignored and the toe of the surge followed); NaN where
    no particle has as many."""
    reach2 = (2 * spacing) ** 2
    for i in np.argsort(-x[:, axis]):
        if np.count_nonzero(np.sum((x - x[i]) ** 2, axis=1) < reach2) - 1 >= neighbours:
            return x[i, axis]
    return np.nan


def surge_front(run, spacing=None, neighbours=4, axis=0):
    """The dam-break surge front of RUN at every output, by the validation report's rule
    (scripts/validate-martin-moyce.py, docs/validation.md): the largest x of a fluid
    particle with at least 4 fluid neighbours within two spacings, plus half a spacing (a
    particle stands for the cube of fluid around its centre, so the initial column's front
    is at x = a, not a - d/2).

    SPACING: the fluid's particle spacing d; by default 2 min(x) of the fluid at the first
    output (the column's lattice starts d/2 from the wall at x = 0, as in the shipped dam
    breaks). AXIS: the direction the surge runs (0: x).
    """
    fluid_value = run.phase_value("fluid")
    times, toes = [], []
    for step in run:
        x = step["position"][step["phase"] == fluid_value]
        if spacing is None:
            if len(x) == 0:
                raise LayoutError(f"{run.path}: no fluid particles at t = {step.time} s, so no "
                                  f"spacing to find the front by; give spacing=")
            spacing = 2 * x[:, axis].min()
        times.append(step.time)
        toes.append(toe(x, spacing, neighbours, axis) if len(x) else np.nan)
    toes = np.array(toes, dtype=np.float64)  # the toe as stored, in double from here on
    return SurgeFront(times=np.array(times), toe=toes, front=toes + spacing / 2,
                      spacing=spacing, source=run.path)


def excitation_ratio(step):
    """E_s / E0 of every row of STEP (a Step): the excitation over the activation energy of
    each solid particle (columns `excitation` and `activation_energy` of the dissolution
    plugin); 1 is where a surface particle detaches. NaN outside the solids. Raises
    LayoutError where a column is missing (activation_energy is exported since it was added
    to the output; older runs do not have it)."""
    for column in ("excitation", "activation_energy"):
        if column not in step:
            raise LayoutError(f"{step.run.path}: {step.name} has no column '{column}' (a run "
                              f"with the dissolution plugin writes it; an older run or the "
                              f"writer's `fields` may leave it out)")
    solid = step["phase"] == step.run.phase_value("solid")
    e = step["excitation"].astype(np.float64)
    e0 = step["activation_energy"].astype(np.float64)
    ratio = np.full(len(e), np.nan)
    ok = solid & (e0 > 0) & np.isfinite(e0)
    ratio[ok] = e[ok] / e0[ok]
    return ratio
