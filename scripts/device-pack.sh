#!/usr/bin/env bash
# Packs what the GPU machine needs into .device/ (ignored): the cuda preset's test and
# benchmark binaries with the shared libraries ldd names, plus the header-only libraries
# and the sources for building there when the carried binaries do not run.
# Use: bash scripts/device-pack.sh, then run `bash scripts/device-run.sh` on the device.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
build=build/cuda
rm -rf .device && mkdir -p .device/bin .device/lib .device/include/catch2 .device/include/nlohmann
bins=("$build/tests/core/test_core_backend" "$build/tests/plugins/test_gravity_box"
      "$build/tests/plugins/test_wcsph" "$build/tests/geometry/test_sph_sampler"
      "$build/tests/geometry/test_samplers" "$build/tests/plugins/test_dissolution"
      "$build/tests/plugins/test_rigid_bodies" "$build/tests/plugins/test_solid_boundaries"
      "$build/tests/plugins/test_plugin_scenes" "$build/tests/plugins/test_bubbles"
      "$build/tests/plugins/test_melting" "$build/tests/plugins/test_strata"
      "$build/tests/plugins/test_sediment" "$build/tests/plugins/test_dfsph"
      "$build/bench/bench_rigid_bodies"
      "$build/bench/bench_bubbles" "$build/bench/bench_melting"
      "$build/bench/bench_neighbours" "$build/bench/bench_components" "$build/apps/solvo/solvo")
# DEVICE_BINS="test_wcsph solvo ..." packs only those (the carry limit is 64 MiB with the tree).
if [ -n "${DEVICE_BINS:-}" ]; then
  keep=()
  for b in "${bins[@]}"; do [[ " $DEVICE_BINS " == *" $(basename "$b") "* ]] && keep+=("$b"); done
  bins=("${keep[@]}")
fi
for b in "${bins[@]}"; do cp "$b" .device/bin/; done
# DEVICE_BASE_BUILD=folder packs another cuda build's solvo as bin/solvo_base with its own
# solvo libraries in lib_base/, and bin/solvo_base.sh, which runs it with those first: A/B runs
# on one card (device-run.sh memory, pour-ab).
mkdir -p .device/lib_base
if [ -n "${DEVICE_BASE_BUILD:-}" ]; then
  cp "$DEVICE_BASE_BUILD/apps/solvo/solvo" .device/bin/solvo_base
  ldd "$DEVICE_BASE_BUILD/apps/solvo/solvo" | awk '/=> \// {print $3}' | grep "libsolvo" |
    while read -r lib; do cp -L "$lib" .device/lib_base/; done
  cat >.device/bin/solvo_base.sh <<'EOS'
#!/bin/sh
d=$(cd "$(dirname "$0")" && pwd)
LD_LIBRARY_PATH="$d/../lib_base:$d/../lib${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}" exec "$d/solvo_base" "$@"
EOS
  chmod +x .device/bin/solvo_base.sh
fi
for b in "${bins[@]}"; do
  ldd "$b" | awk '/=> \// {print $3}' | grep -v -E '/(libc|libm|libdl|libpthread|librt|ld-linux)[.-]' || true
done | sort -u | while read -r lib; do cp -L "$lib" .device/lib/; done
mkdir -p .device/meshes
cp "$build/data/meshes/bunny00.off" .device/meshes/
cp /usr/include/catch2/catch.hpp .device/include/catch2/
cp -r /usr/include/nlohmann/. .device/include/nlohmann/
strip --strip-unneeded .device/bin/* .device/lib/* .device/lib_base/* 2>/dev/null || true
# The carry limit is 64 MiB: travel as one xz archive, which device-run.sh unpacks.
# The build's commit, for the stamp of the benchmark JSONs device-run.sh writes.
git -C "$(dirname "$0")/.." rev-parse --short HEAD >.device/commit 2>/dev/null || echo unknown >.device/commit
tar -C .device -cJf .device.tar.xz bin lib lib_base include meshes commit
rm -rf .device/* && mv .device.tar.xz .device/pack.tar.xz
du -sh .device
