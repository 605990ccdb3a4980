#!/usr/bin/env bash
# Installs what is missing, builds the cpu preset and runs the whole test suite.
# Extra arguments go to ctest (e.g. -L backend, -R neighbour). Safe to run again.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
# ccache: hash paths relative to the checkout, so clones in other folders share the cache.
export CCACHE_BASEDIR="$root" CCACHE_NOHASHDIR=1
bash scripts/install-deps.sh
cmake --preset cpu >/dev/null
cmake --build --preset cpu
ctest --preset cpu -j "$(nproc)" "$@"
