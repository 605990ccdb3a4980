#!/usr/bin/env bash
# Installs what is missing, builds the cpu preset and runs the default scene.
# Extra arguments go to `solvo run` (e.g. --threads 1). Safe to run again.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
# ccache: hash paths relative to the checkout, so clones in other folders share the cache.
export CCACHE_BASEDIR="$root" CCACHE_NOHASHDIR=1
bash scripts/install-deps.sh
cmake --preset cpu >/dev/null
cmake --build --preset cpu --target solvo
exec build/cpu/apps/solvo/solvo run data/scenes/bouncing_block.yaml "$@"
