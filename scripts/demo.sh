#!/usr/bin/env bash
# Installs what is missing, builds the cpu preset and runs the default scene.
# Extra arguments go to `solvo run` (e.g. --threads 1). Safe to run again.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
bash scripts/install-deps.sh
cmake --preset cpu >/dev/null
cmake --build --preset cpu --target solvo
exec build/cpu/apps/solvo/solvo run "$@"
