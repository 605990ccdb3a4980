#!/usr/bin/env bash
# build_template.sh BUILD_DIR WORK_DIR: installs solvo from BUILD_DIR into a prefix, builds
# examples/plugin_template out of tree against it, runs its test, and runs its demo scene
# with the installed `solvo run --plugin`. The template's test uses the installed harness
# (solvo_add_backend_test): it must be registered once per backend.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
build=$1 work=$2
rm -rf "$work" && mkdir -p "$work"
cmake --install "$build" --prefix "$work/prefix" >/dev/null
cmake -S "$root/examples/plugin_template" -B "$work/build" -G Ninja \
  -DCMAKE_PREFIX_PATH="$work/prefix" -DCMAKE_CXX_COMPILER_LAUNCHER=ccache >/dev/null
cmake --build "$work/build"
ctest --test-dir "$work/build" --output-on-failure
registered=$(ctest --test-dir "$work/build" -N)
for backend in openmp1 openmp; do
  grep -qF "test_drag[$backend]" <<<"$registered" || { echo "test_drag[$backend] not registered"; exit 1; }
done
"$work/prefix/bin/solvo" info drag --plugin "$work/build/libdrag.so" | grep -q "relaxation_time (real, s)"
"$work/prefix/bin/solvo" run "$root/examples/plugin_template/drag_demo.yaml" \
  --plugin "$work/build/libdrag.so" --out "$work/out" --quiet
/usr/bin/python3 - "$work/out/particles.h5" <<'PY'
import sys, h5py, numpy as np
with h5py.File(sys.argv[1], "r") as f:
    last = f[sorted(k for k in f if k.startswith("step_"))[-1]]
    speed = last["speed"][()]
    assert "speed" in last and last["speed"].attrs["unit"] in (b"m/s", "m/s"), "speed not exported"
    vx = last["velocity"][:, 0]
    # x velocity decays as 2 exp(-t / 0.2) (gravity acts in y only; no wall is reached)
    assert np.allclose(vx, 2 * np.exp(-0.5 / 0.2), rtol=1e-4), vx[:3]
print("template plugin ran out of tree and exported 'speed': OK")
PY
