"""A hand-made run folder in solvo's particles.h5 layout (docs/output.md), with answers known
by construction, for the analysis tests.

Three outputs (t = 0, 0.5, 1 s) of 26 particles, rows shuffled differently at every step:
- fluid: a 5 x 3 lattice of spacing d = 0.1 m in z = 0.05, its first column at x = d/2 (so the
  package's spacing rule gives d), shifted by +0.2 m per output, plus spray that the front rule
  ignores: one lone particle 0.55 m ahead and a pair 0.35 m ahead (one neighbour each).
  The lattice's last column has 3 neighbours at d and 2 at d sqrt 2, so its x is the toe:
  toe = 0.45, 0.65, 0.85 m and front = toe + d/2 = 0.5, 0.7, 0.9 m;
- two walls (phase 1 boundary);
- solid 'crystal' (origin 1, body 0): ids 100-103, solid 'pebble' (origin 2, body 1): ids
  200-201, at y = 2 m, far from the fluid. 101 and 200 dissolve by t = 0.5 s, 100 and 102 by
  t = 1 s: remaining crystal 4, 3, 1 (1, 0.75, 0.25), pebble 2, 1, 1 (1, 0.5, 0.5);
- excitation E_s of the solid particles against E0 = 2 J: at t = 1 s particle 103 has
  E_s = 1 J, ratio 0.5 (the others are fluid then); at t = 0, ratios 0.25, 0.5, 1.5, 0 for
  100-103 and 0.1, 0.2 for 200-201.
"""
import os

import h5py
import numpy as np

PHASE_VALUES = "0 fluid, 1 boundary, 2 solid, 3 bubble"
SCENE = """time: {end: 1.0, output_interval: 0.5}
solids:
  - name: crystal
    shape: {type: box, size: [0.1, 0.1, 0.1]}
  - name: pebble
    shape: {type: sphere, radius: 0.05}
"""
D = 0.1
TIMES = [0.0, 0.5, 1.0]
TOE = [0.45, 0.65, 0.85]
FRONT = [0.5, 0.7, 0.9]
REMAINING = {"crystal": [4, 3, 1], "pebble": [2, 1, 1]}
FRACTION = {"crystal": [1.0, 0.75, 0.25], "pebble": [1.0, 0.5, 0.5]}
DISSOLVED = {0: set(), 1: {101, 200}, 2: {100, 101, 102, 200}}
EXCITATION0 = {100: 0.5, 101: 1.0, 102: 3.0, 103: 0.0, 200: 0.2, 201: 0.4}
E0 = 2.0


def particles(k):
    """Columns of output K (unshuffled), as dict of numpy arrays."""
    rows = []  # (id, phase, body, origin, x, excitation, e0, dissolved_at)
    i = 0
    for ix in range(5):
        for iy in range(3):
            rows.append((i, 0, -1, 0, [D / 2 + ix * D + 0.2 * k, D / 2 + iy * D, 0.05], 0, np.inf, -1))
            i += 1
    rows.append((i, 0, -1, 0, [TOE[k] + 0.55, 0.05, 0.05], 0, np.inf, -1))
    rows.append((i + 1, 0, -1, 0, [TOE[k] + 0.35, 0.05, 0.05], 0, np.inf, -1))
    rows.append((i + 2, 0, -1, 0, [TOE[k] + 0.35, 0.15, 0.05], 0, np.inf, -1))
    rows.append((50, 1, -1, 0, [-0.05, 0.05, 0.05], 0, np.inf, -1))
    rows.append((51, 1, -1, 0, [-0.05, 0.15, 0.05], 0, np.inf, -1))
    for pid, body, x in [(100, 0, 0.1), (101, 0, 0.2), (102, 0, 0.3), (103, 0, 0.4),
                         (200, 1, 0.6), (201, 1, 0.7)]:
        gone = pid in DISSOLVED[k]
        e = EXCITATION0[pid] if k == 0 else (1.0 if pid == 103 else EXCITATION0[pid])
        rows.append((pid, 0 if gone else 2, -1 if gone else body, body + 1, [x, 2.0, 0.05], e,
                     np.inf if gone else E0, TIMES[k] if gone else -1))
    cols = list(zip(*rows))
    return {
        "id": np.array(cols[0], np.int32), "phase": np.array(cols[1], np.int32),
        "body": np.array(cols[2], np.int32), "origin": np.array(cols[3], np.int32),
        "position": np.array(cols[4], np.float32), "velocity": np.zeros((len(rows), 3), np.float32),
        "excitation": np.array(cols[5], np.float32), "activation_energy": np.array(cols[6], np.float32),
        "dissolved_at": np.array(cols[7], np.float32),
    }


UNITS = {"id": "1", "phase": "1", "body": "1", "origin": "1", "position": "m", "velocity": "m/s",
         "excitation": "J", "activation_energy": "J", "dissolved_at": "s"}


def write(folder, drop=(), phase_values=PHASE_VALUES, solid=True, log=False):
    """Writes FOLDER/particles.h5 (and FOLDER/dissolution.csv if LOG). DROP: columns to leave
    out (an older layout or a writer's `fields`); phase_values None: leave the attribute out;
    SOLID False: every solid particle made fluid (a run without solids)."""
    os.makedirs(folder, exist_ok=True)
    rng = np.random.default_rng(7)
    with h5py.File(os.path.join(folder, "particles.h5"), "w") as f:
        f.attrs["scene"] = SCENE
        f.attrs["scene_path"] = "handmade.yaml"
        f.attrs["solvo_version"] = "0.0-test"
        f.attrs["git_revision"] = "none"
        if phase_values is not None:
            f.attrs["phase_values"] = phase_values
        for k, t in enumerate(TIMES):
            cols = particles(k)
            if not solid:
                cols["phase"][cols["phase"] == 2] = 0
            order = rng.permutation(len(cols["id"]))
            g = f.create_group(f"step_{k:06d}")
            g.attrs["time"] = np.float64(t)
            g.attrs["step"] = np.int64(500 * k)
            g.attrs["particles"] = np.int64(len(order))
            for name, values in cols.items():
                if name in drop:
                    continue
                d = g.create_dataset(name, data=values[order])
                d.attrs["unit"] = UNITS[name]
                d.attrs["doc"] = name
    if log:
        with open(os.path.join(folder, "dissolution.csv"), "w") as f:
            f.write("time_s,crystal_particles,crystal_fraction,pebble_particles,pebble_fraction\n")
            for k, t in enumerate(TIMES):
                f.write(f"{t:.9g},{REMAINING['crystal'][k]},{FRACTION['crystal'][k]:.6f},"
                        f"{REMAINING['pebble'][k]},{FRACTION['pebble'][k]:.6f}\n")


def write_xdmf(folder):
    """FOLDER/particles.xdmf indexing FOLDER/particles.h5, as solvo's hdf5 writer writes it."""
    out = ['<?xml version="1.0" ?>\n<Xdmf Version="3.0">\n <Domain>\n'
           '  <Grid Name="particles" GridType="Collection" CollectionType="Temporal">\n']
    with h5py.File(os.path.join(folder, "particles.h5"), "r") as f:
        for name in sorted(k for k in f if k.startswith("step_")):
            g = f[name]
            n = int(g.attrs["particles"])

            def item(c):
                d = g[c]
                dims = f"{n} 3" if d.ndim == 2 else f"{n}"
                kind = "Int" if d.dtype.kind == "i" else "Float"
                return (f'<DataItem Dimensions="{dims}" NumberType="{kind}" Precision="'
                        f'{d.dtype.itemsize}" Format="HDF">particles.h5:/{name}/{c}</DataItem>')

            out.append(f'   <Grid Name="{name}" GridType="Uniform">\n'
                       f'    <Time Value="{float(g.attrs["time"])!r}"/>\n'
                       f'    <Topology TopologyType="Polyvertex" NumberOfElements="{n}" NodesPerElement="1"/>\n'
                       f'    <Geometry GeometryType="XYZ">{item("position")}</Geometry>\n')
            for c in g:
                if c != "position":
                    kind = "Vector" if g[c].ndim == 2 else "Scalar"
                    out.append(f'    <Attribute Name="{c}" AttributeType="{kind}" Center="Node">{item(c)}</Attribute>\n')
            out.append("   </Grid>\n")
    out.append("  </Grid>\n </Domain>\n</Xdmf>\n")
    with open(os.path.join(folder, "particles.xdmf"), "w") as f:
        f.write("".join(out))
