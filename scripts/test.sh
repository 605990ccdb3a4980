#!/usr/bin/env bash
# Installs what is missing, builds the cpu preset and runs the whole test suite.
# Extra arguments go to ctest (e.g. -L backend, -R neighbour). Safe to run again.
source "$(dirname "$0")/prepare.sh"
cmake --build --preset cpu
ctest --preset cpu -j "$(nproc)" "$@"
