#!/usr/bin/env bash
# Installs what is missing, builds the cpu preset and runs the default scene.
# Extra arguments go to `solvo run` (e.g. --threads 1). Safe to run again.
source "$(dirname "$0")/prepare.sh"
cmake --build --preset cpu --target solvo
exec build/cpu/apps/solvo/solvo run data/scenes/dam_break.yaml "$@"
