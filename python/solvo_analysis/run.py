"""A solvo run folder: its particles.h5 (the hdf5 writer, docs/output.md), read step by step.

Layout (docs/output.md):

    /                 attributes: scene, scene_path, solvo_version, git_revision, phase_values
    /step_000000      attributes: time (s), step, particles (an external link to the root of
                      particles_000000.h5, which h5py follows)
        /id, /phase, /body, /position, /velocity, ...  every exported column, each with the
                                                      attributes unit and doc
"""
import os
import re

import h5py
import numpy as np

from .errors import LayoutError, NotARunError, UnknownPhaseError

PARTICLES = "particles.h5"

# Other names of a phase in `phase_values` (the docs call the boundary the wall).
ALIASES = {"wall": "boundary"}

# Selections derived from columns rather than from `phase` alone: name -> (doc, columns).
DERIVED = {
    "dissolved": "fluid particles that were solid (dissolved_at >= 0; column dissolved_at)",
}


def parse_phase_values(text, path="particles.h5"):
    """The phase names and values of a `phase_values` attribute.

    >>> parse_phase_values("0 fluid, 1 boundary, 2 solid, 3 bubble")
    {'fluid': 0, 'boundary': 1, 'solid': 2, 'bubble': 3}

    Raises LayoutError naming PATH where the text is not a list of "VALUE NAME".
    """
    if isinstance(text, bytes):
        text = text.decode()
    phases = {}
    for item in str(text).split(","):
        m = re.fullmatch(r"\s*(-?\d+)\s+(\w+)\s*", item)
        if not m:
            raise LayoutError(f"{path}: root attribute phase_values is {text!r}, "
                              f"not a list 'VALUE NAME, ...' (item {item.strip()!r})")
        phases[m.group(2)] = int(m.group(1))
    return phases


def _text(value):
    return value.decode() if isinstance(value, bytes) else str(value)


class Step:
    """One output of a run: its time, step number and columns.

    `step["position"]` reads a column (a numpy array, cached); `step.columns` lists them;
    `step.units` maps each to its unit; `step.select("solid")` is a mask of the rows of a phase.
    Rows are reordered between steps: follow particles by `id` (Run.follow).
    """

    def __init__(self, run, name):
        self.run = run
        self.name = name
        self._group = run.file[name]
        attrs = self._group.attrs
        for key in ("time", "step"):
            if key not in attrs:
                raise LayoutError(f"{run.path}: group {name} has no attribute '{key}' "
                                  f"(an older layout?); it has {sorted(attrs)}")
        self.time = float(attrs["time"])
        self.step = int(attrs["step"])
        self._cache = {}

    @property
    def columns(self):
        """Names of the columns this step holds."""
        return sorted(self._group)

    @property
    def units(self):
        """Column name -> unit (the datasets' `unit` attribute; '' where none)."""
        return {k: _text(self._group[k].attrs.get("unit", "")) for k in self._group}

    def __contains__(self, column):
        return column in self._group

    def __getitem__(self, column):
        """The column COLUMN as a numpy array (float32 or float64 as written, int32 ids)."""
        if column not in self._cache:
            if column not in self._group:
                raise LayoutError(
                    f"{self.run.path}: {self.name} has no column '{column}' (it has "
                    f"{', '.join(self.columns)}); write it: leave the writer's `fields` out "
                    f"or add '{column}' to it")
            self._cache[column] = self._group[column][()]
        return self._cache[column]

    def __len__(self):
        return int(self._group.attrs.get("particles", len(self["position"])))

    def select(self, phase):
        """Boolean mask of the rows in PHASE, a name of the run's `phase_values` (fluid,
        boundary or its alias wall, solid, bubble) or a derived selection (dissolved)."""
        if phase in DERIVED:
            if phase == "dissolved":
                return (self["phase"] == self.run.phase_value("fluid")) & (self["dissolved_at"] >= 0)
        return self["phase"] == self.run.phase_value(phase)

    def __repr__(self):
        return f"<solvo step {self.name}: t = {self.time} s, {len(self)} particles>"


class Run:
    """A solvo run. PATH: its folder (particles.h5 there, or the folder's only .h5 file when
    the writer's `file` named it otherwise), its .h5 file, or the .xdmf/.pvd/.vtp ParaView
    opens (the .h5 of the same name for an .xdmf; the folder's for the others). Notes the
    folder's dissolution.csv.

        with Run("out/sphere_pour") as run:
            for step in run:                       # in the order written (time increasing)
                solid = step.select("solid")
                print(step.time, solid.sum(), step["position"][solid].mean(axis=0))

    Raises NotARunError where FOLDER is missing or has no particles.h5, LayoutError where
    the file lacks the root attribute phase_values or has no step groups.
    """

    def __init__(self, path):
        path = os.fspath(path)
        self.path = self._h5_path(path)
        self.folder = os.path.dirname(self.path)
        try:
            self.file = h5py.File(self.path, "r")
        except OSError as e:
            raise NotARunError(f"{self.path}: not an HDF5 file ({e})") from None
        attrs = self.file.attrs
        if "phase_values" not in attrs:
            present = sorted(attrs)
            self.file.close()
            raise LayoutError(f"{self.path}: no root attribute 'phase_values' (an older layout, "
                              f"or not written by solvo's hdf5 writer); it has {present}")
        self.phases = parse_phase_values(attrs["phase_values"], self.path)
        self.scene = _text(attrs.get("scene", ""))
        self.scene_path = _text(attrs.get("scene_path", ""))
        self.version = _text(attrs.get("solvo_version", ""))
        self.names = [k for k in self.file if k.startswith("step_")]
        self.names.sort()
        if not self.names:
            self.file.close()
            raise LayoutError(f"{self.path}: no step groups (step_NNNNNN): the run wrote no output")
        log = os.path.join(self.folder, "dissolution.csv")
        self.log_path = log if os.path.isfile(log) else None

    @staticmethod
    def _h5_path(path):
        """The particles file of PATH (see the class); NotARunError where there is none."""
        if os.path.isfile(path):
            base, ext = os.path.splitext(os.path.abspath(path))
            if ext == ".h5":
                return base + ext
            if ext == ".xdmf":
                if not os.path.isfile(base + ".h5"):
                    raise NotARunError(f"{base}.h5: missing (the data of {path})")
                return base + ".h5"
            path = os.path.dirname(base)
        if not os.path.isdir(path):
            raise NotARunError(f"{path}: no such folder")
        default = os.path.join(path, PARTICLES)
        if os.path.isfile(default):
            return default
        found = sorted(os.listdir(path))
        # The index file, not the step files (NAME_000000.h5, ...) it links.
        h5 = [f for f in found if f.endswith(".h5") and not re.search(r"_\d{6}\.h5$", f)]
        if len(h5) == 1:
            return os.path.join(path, h5[0])
        raise NotARunError(f"{default}: missing: {path} is not a solvo run folder with the hdf5 "
                           f"writer's output (it holds {found[:8] or 'nothing'}"
                           f"{' ...' if len(found) > 8 else ''}); the measures read particles.h5")

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    def close(self):
        """Closes particles.h5."""
        self.file.close()

    def __len__(self):
        return len(self.names)

    def __iter__(self):
        """The steps, in the order written."""
        return (Step(self, n) for n in self.names)

    def step(self, i):
        """The i-th output (negative: from the end)."""
        return Step(self, self.names[i])

    @property
    def times(self):
        """Time of each output (s)."""
        return np.array([float(self.file[n].attrs["time"]) for n in self.names])

    @property
    def units(self):
        """Column name -> unit, as the first step lists them."""
        return self.step(0).units

    def phase_names(self):
        """Every name `select` takes: the phases of phase_values, their aliases and the
        derived selections."""
        return list(self.phases) + [a for a, p in ALIASES.items() if p in self.phases] + list(DERIVED)

    def phase_value(self, name):
        """The `phase` value of NAME (fluid, boundary/wall, solid, bubble: from the file's
        phase_values). Raises UnknownPhaseError listing the known names."""
        key = ALIASES.get(name, name)
        if key not in self.phases:
            raise UnknownPhaseError(f"{self.path}: no phase '{name}'; known: "
                                    f"{', '.join(self.phase_names())} (phase_values: "
                                    f"{', '.join(f'{v} {k}' for k, v in self.phases.items())})")
        return self.phases[key]

    def follow(self, ids, column="position"):
        """COLUMN of the particles IDS over time: (times, values) with values of shape
        (steps, len(ids), ...) and NaN where a step lacks a particle."""
        ids = np.atleast_1d(np.asarray(ids))
        rows = []
        for s in self:
            order = np.argsort(s["id"], kind="stable")
            where = np.searchsorted(s["id"], ids, sorter=order).clip(0, len(order) - 1)
            idx = order[where]
            found = s["id"][idx] == ids
            data = s[column]
            out = np.full((len(ids),) + data.shape[1:], np.nan)
            out[found] = data[idx[found]]
            rows.append(out)
        return self.times, np.array(rows)

    def solid_names(self):
        """Names of the scene's solids, in the scene's order (the `origin` column is 1 + this
        index): from dissolution.csv's header when present, else from the scene text."""
        if self.log_path:
            from .log import read_dissolution_log
            return read_dissolution_log(self.log_path).names
        return solid_names_from_scene(self.scene)

    def __repr__(self):
        return f"<solvo run {self.folder}: {len(self)} steps>"


def solid_names_from_scene(scene):
    """The `name` of each entry of the scene's `solids:` list (PyYAML when present, else a
    scan of block-style YAML); [] where there is none."""
    try:
        import yaml
    except ImportError:
        yaml = None
    if yaml is not None:
        try:
            solids = (yaml.safe_load(scene) or {}).get("solids") or []
            return [str(s.get("name", f"solid_{i}")) for i, s in enumerate(solids)]
        except Exception:
            pass
    names, inside, indent, key_depth = [], False, None, None
    for line in scene.splitlines():
        stripped = line.split("#", 1)[0].rstrip()
        if not stripped.strip():
            continue
        depth = len(stripped) - len(stripped.lstrip())
        body = stripped.lstrip()
        if re.match(r"solids\s*:\s*$", stripped):
            inside, indent = True, depth
            continue
        if not inside:
            continue
        if depth <= indent and not body.startswith("-"):
            break
        if body.startswith("-"):
            key_depth = depth + 2
            body = body[1:].lstrip()
        elif depth != key_depth:
            continue
        m = re.match(r"name\s*:\s*(\S+)", body)
        if m:
            names.append(m.group(1).strip("'\""))
    return names


def open_run(path):
    """Opens the run at PATH (its folder, .h5, .xdmf or .pvd): a Run."""
    return Run(path)
