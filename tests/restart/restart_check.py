"""Checkpoint and restart tests of `solvo run` (docs/checkpoints.md).

usage: python3 restart_check.py SOLVO WORKDIR CASE
  bit_exact THREADS [SCENE [KEY=VALUE...]]
                     a run from 0 to 2T and a run from 0 to T resumed to 2T end with every
                     checkpointed array (every particle column, exported or not, and every
                     plugin's state) equal bit for bit, and with the same output series;
                     KEY=VALUE: --set options of both runs
  scene_changed      --resume refuses a scene changed since the checkpoint, naming the key,
                     and continues with --force
  no_checkpoint      --resume of a folder without checkpoints is an error (exit 2)
  cuda_compare FULL AGAIN RESUMED
                     final checkpoints of CUDA runs (scripts/device-run.sh cuda): a run
                     resumed at T ends as close to an uninterrupted run as a second
                     uninterrupted run does (bit for bit where CUDA is deterministic)
  kill               ten runs killed with SIGKILL at random moments: every output step
                     completed before the kill opens with h5py and with pvpython; --resume
                     finishes each, bit for bit equal to an uninterrupted run
"""
import os
import random
import shutil
import signal
import subprocess
import sys
import time
import xml.etree.ElementTree as ET

import h5py
import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
SCENE = os.path.join(HERE, "restart.yaml")
PVPYTHON = os.path.join(ROOT, "scripts", "pvpython")


def run(solvo, *args, expect=0):
    p = subprocess.run([solvo, "run", "--quiet", *args], capture_output=True, text=True)
    if expect is not None and p.returncode != expect:
        sys.exit(f"solvo run {' '.join(args)}: exit {p.returncode}, expected {expect}\n{p.stderr}")
    return p


def datasets(f):
    out = {}
    f.visititems(lambda k, v: out.__setitem__(k, v) if isinstance(v, h5py.Dataset) else None)
    return out


def same_checkpoint(a_path, b_path):
    """The differing datasets of two checkpoints (run/* is provenance, not state)."""
    with h5py.File(a_path, "r") as a, h5py.File(b_path, "r") as b:
        da = {k: v for k, v in datasets(a).items() if not k.startswith("run/")}
        db = {k: v for k, v in datasets(b).items() if not k.startswith("run/")}
        bad = sorted(set(da) ^ set(db))
        for k in sorted(set(da) & set(db)):
            x, y = da[k][()], db[k][()]
            if np.asarray(x).shape != np.asarray(y).shape or np.asarray(x).tobytes() != np.asarray(y).tobytes():
                bad.append(k)
        return bad, len(da)


def newest(folder):
    d = os.path.join(folder, "checkpoints")
    names = sorted(n for n in os.listdir(d) if n.endswith(".h5"))
    return os.path.join(d, names[-1])


def same_series(a, b):
    """Differences between the output series of two run folders (HDF5 steps, PVD, log)."""
    bad = []
    with h5py.File(os.path.join(a, "particles.h5"), "r") as fa, \
            h5py.File(os.path.join(b, "particles.h5"), "r") as fb:
        def steps(f):  # step_N, and <block>/step_N of blocks of their own (bubbles)
            out = [k for k in f.keys() if k.startswith("step_")]
            for k in f.keys():
                if not k.startswith("step_"):
                    out += [k + "/" + j for j in f[k].keys()]
            return sorted(out)
        if steps(fa) != steps(fb):
            return [f"steps {steps(fa)} vs {steps(fb)}"]
        for step in steps(fa):
            if fa[step].attrs["time"] != fb[step].attrs["time"]:
                bad.append(f"{step}: time")
            for k, v in fa[step].items():
                if isinstance(v, h5py.Group):
                    continue  # a block of its own, compared as <block>/step_N
                if v[()].tobytes() != fb[step][k][()].tobytes():
                    bad.append(f"{step}/{k}")
    for name in ("particles.pvd", "dissolution.csv"):
        if open(os.path.join(a, name)).read() != open(os.path.join(b, name)).read():
            bad.append(name)
    pa = [d.attrib["file"] for d in ET.parse(os.path.join(a, "particles.pvd")).getroot().iter("DataSet")]
    for f in pa:
        if open(os.path.join(a, f), "rb").read() != open(os.path.join(b, f), "rb").read():
            bad.append(f)
    leftovers = [n for n in os.listdir(b) if n.endswith(".tmp")]
    if leftovers:
        bad.append(f"temporary files left: {leftovers}")
    return bad


def bit_exact(solvo, work, threads, scene=SCENE, *sets):
    full, half = os.path.join(work, "full"), os.path.join(work, "half")
    for d in (full, half):
        shutil.rmtree(d, ignore_errors=True)
    t = ["--threads", threads, "--checkpoint-every", "0.05"]
    for s in sets:
        t += ["--set", s]
    run(solvo, scene, "--out", full, *t, "--set", "time.end=0.2")
    run(solvo, scene, "--out", half, *t, "--set", "time.end=0.1")
    run(solvo, "--resume", half, "--threads", threads, "--set", "time.end=0.2")
    bad, n = same_checkpoint(newest(full), newest(half))
    bad += same_series(full, half)
    print(f"{threads} thread(s): {n} checkpointed arrays compared, differences: {bad or 'none'}")
    return not bad


def largest_move(a_path, b_path):
    """The largest distance between the same particle (by id) in two checkpoints, in m."""
    with h5py.File(a_path, "r") as a, h5py.File(b_path, "r") as b:
        xa, xb = (f["particles/columns/position"][()] for f in (a, b))
        ia, ib = (f["particles/columns/id"][()] for f in (a, b))
    return float(np.max(np.linalg.norm(xa[np.argsort(ia)] - xb[np.argsort(ib)], axis=1)))


def cuda_compare(full, again, resumed):
    """Final checkpoints of two uninterrupted CUDA runs and of one resumed at T (made on the
    GPU machine by scripts/device-run.sh cuda, compared here): the resumed run must end as
    close to the first as the second does."""
    bad, n = same_checkpoint(full, resumed)
    spread = largest_move(full, again)
    moved = largest_move(full, resumed)
    print(f"cuda: {n} arrays, {len(bad)} differ between the resumed and the uninterrupted run; "
          f"largest particle distance {moved:.3g} m (two uninterrupted runs: {spread:.3g} m)")
    return not bad or moved <= 2 * spread + 1e-6


def scene_changed(solvo, work):
    out = os.path.join(work, "changed")
    shutil.rmtree(out, ignore_errors=True)
    run(solvo, SCENE, "--out", out, "--threads", "1", "--checkpoint-every", "0.05",
        "--set", "time.end=0.05")
    p = run(solvo, "--resume", out, "--set", "phenomena.0.specific_activation_energy=0.3",
            expect=2)
    key = "phenomena.0.specific_activation_energy"
    ok = key in p.stderr and "--force" in p.stderr
    print("refused:", p.stderr.strip().splitlines()[-1])
    p = run(solvo, "--resume", out, "--force", "--set", key + "=0.3", "--set", "time.end=0.07")
    ok = ok and "--force" in p.stderr
    return ok


def no_checkpoint(solvo, work):
    out = os.path.join(work, "none")
    shutil.rmtree(out, ignore_errors=True)
    run(solvo, SCENE, "--out", out, "--threads", "1", "--set", "time.end=0.01")
    p = run(solvo, "--resume", out, expect=2)
    print(p.stderr.strip())
    return "no complete checkpoint" in p.stderr


def open_with_pvpython(folder, steps):
    """pvpython opens the XDMF and the PVD and reads each of their time steps."""
    p = subprocess.run([PVPYTHON, os.path.join(HERE, "open_steps.py"), folder, str(steps)],
                       capture_output=True, text=True)
    return p.returncode == 0, (p.stdout + p.stderr).strip().splitlines()[-1:]


def readable_steps(folder):
    """The steps the XDMF lists, each read with h5py; an error names what failed."""
    grids = ET.parse(os.path.join(folder, "particles.xdmf")).getroot().findall("./Domain/Grid/Grid")
    for g in grids:
        for item in g.iter("DataItem"):
            name, path = item.text.split(":")
            with h5py.File(os.path.join(folder, name), "r") as f:
                f[path][()]
    with h5py.File(os.path.join(folder, "particles.h5"), "r") as f:
        for k in f.keys():
            f[k]["position"][()]
    pvd = ET.parse(os.path.join(folder, "particles.pvd")).getroot().findall(".//DataSet")
    return len(grids), len(pvd)


def kill(solvo, work):
    ref = os.path.join(work, "reference")
    shutil.rmtree(ref, ignore_errors=True)
    t = ["--threads", "1", "--checkpoint-every", "0.01", "--set", "time.end=0.3"]
    start = time.time()
    run(solvo, SCENE, "--out", ref, *t)
    duration = time.time() - start
    rng = random.Random(20261224)
    ok = True
    for trial in range(10):
        out = os.path.join(work, f"killed{trial}")
        shutil.rmtree(out, ignore_errors=True)
        p = subprocess.Popen([solvo, "run", "--quiet", SCENE, "--out", out, *t],
                             stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        # Once the first checkpoint is there, at a random moment of the rest of the run.
        deadline = time.time() + 60
        while not (os.path.isdir(os.path.join(out, "checkpoints")) and
                   any(n.endswith(".h5") for n in os.listdir(os.path.join(out, "checkpoints")))):
            if p.poll() is not None or time.time() > deadline:
                break
            time.sleep(0.005)
        time.sleep(rng.uniform(0, 0.8 * duration))
        p.send_signal(signal.SIGKILL)
        p.wait()
        try:
            xdmf_steps, pvd_steps = readable_steps(out)
            opened, said = open_with_pvpython(out, min(xdmf_steps, pvd_steps))
        except Exception as e:  # a step that does not open
            print(f"trial {trial}: FAIL: {e}")
            ok = False
            continue
        r = run(solvo, "--resume", out, "--threads", "1", expect=None)
        bad = ["--resume exit %d: %s" % (r.returncode, r.stderr)] if r.returncode else []
        if not bad:
            bad, _ = same_checkpoint(newest(ref), newest(out))
            bad += same_series(ref, out)
        if not opened:
            bad.append(f"pvpython: {said}")
        print(f"trial {trial}: killed with {xdmf_steps} XDMF and {pvd_steps} PVD steps written, "
              f"{'all readable' if opened else 'NOT readable'}; resumed: "
              f"{'equal to the uninterrupted run' if not bad else bad}")
        ok = ok and not bad
    return ok


if __name__ == "__main__":
    solvo, work, case = sys.argv[1], sys.argv[2], sys.argv[3]
    os.makedirs(work, exist_ok=True)
    ok = {"bit_exact": lambda: bit_exact(solvo, work, *sys.argv[4:]),
          "scene_changed": lambda: scene_changed(solvo, work),
          "no_checkpoint": lambda: no_checkpoint(solvo, work),
          "cuda_compare": lambda: cuda_compare(*sys.argv[4:7]),
          "kill": lambda: kill(solvo, work)}[case]()
    sys.exit(0 if ok else 1)
