#!/usr/bin/env bash
# melting_restart.sh SOLVO SCENE WORK: a melting run stopped at 0.06 s with a checkpoint at
# 0.04 s (the melt under way: the threshold is raised so that it spans the checkpoint) and
# resumed to 0.1 s ends as the uninterrupted run does: the same melt log
# (melting.csv, whose rows the plugin keeps as state) and the same final columns, bit for bit.
set -euo pipefail
solvo=$1 scene=$2 work=$3
rm -rf "$work"
mkdir -p "$work"
set_log=(--set phenomena.0.specific_melting_energy=0.9 --set time.output_interval=0.02 --set phenomena.0.log=melting --set 'writers=[{plugin: hdf5, fields: "id,phase,melted_at,temperature"}]')
"$solvo" run "$scene" --quiet --out "$work/whole" "${set_log[@]}"
"$solvo" run "$scene" --quiet --out "$work/split" "${set_log[@]}" --checkpoint-every 0.04 --set time.end=0.06
"$solvo" run "$scene" --quiet --resume "$work/split" --set time.end=0.1
cmp "$work/whole/melting.csv" "$work/split/melting.csv"
/usr/bin/python3 - "$work/whole" "$work/split" <<'PY'
import os, sys
import numpy as np
sys.path.insert(0, os.path.join(os.environ.get("SOLVO_PYTHON", "python")))
import solvo_analysis as sa
a, b = (sa.open_run(p) for p in sys.argv[1:3])
sa_, sb = a.step(-1), b.step(-1)
assert abs(sa_.time - sb.time) < 1e-12, (sa_.time, sb.time)
for c in ("phase", "melted_at", "temperature", "position"):
    x, y = np.asarray(sa_[c]), np.asarray(sb[c])
    ia, ib = np.argsort(np.asarray(sa_["id"])), np.argsort(np.asarray(sb["id"]))
    if not np.array_equal(x[ia], y[ib]):
        sys.exit(f"FAIL: column {c} differs after the restart")
print(f"melting restart: same melt log and final columns at t = {sa_.time:.3f} s")
PY
