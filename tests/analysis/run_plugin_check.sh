#!/usr/bin/env bash
# run_plugin_check.sh SOLVO BUILD_DIR OUT_DIR: installs the plugin and its package
# (`cmake --install BUILD_DIR --component analysis`) into OUT_DIR/prefix, writes the runs
# check_plugin.py needs (a tiny dam break that dissolves a block, a run without solids, a
# folder with only the vtk writer's files), then runs it in pvpython on the installed plugin.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
solvo=$1 build=$2 out=$3
rm -rf "$out"
mkdir -p "$out/vtk_only"
cmake --install "$build" --component analysis --prefix "$out/prefix" >/dev/null
# One thread: the runs are small, and 2 threads on a busy 2-core machine are slower.
"$solvo" run "$here/tiny_dam_solid.yaml" --out "$out/dam_solid" --quiet --threads 1
"$solvo" run "$root/tests/output/small_scene.yaml" --out "$out/no_solid" --quiet --threads 1
cp "$out/dam_solid/particles.pvd" "$out"/dam_solid/particles_*.vtp "$out/vtk_only/"
"$root/scripts/pvpython" "$here/check_plugin.py" "$out/prefix/share/solvo/paraview/solvo_filters.py" \
  "$out/dam_solid" "$out/no_solid" "$out/vtk_only"
