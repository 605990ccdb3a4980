#!/usr/bin/env bash
# Installs what is missing, builds the cpu preset and runs the whole test suite, then the
# CPU suite again under AddressSanitizer and UBSan (scripts/test-asan.sh says which tests;
# SOLVO_SKIP_ASAN=1 skips that part). Extra arguments go to ctest (e.g. -L backend,
# -R neighbour). Safe to run again.
source "$(dirname "$0")/prepare.sh"
cmake --build --preset cpu
status=0
ctest --preset cpu -j "$(nproc)" "$@" || status=$?
if [ "${SOLVO_SKIP_ASAN:-0}" != 1 ]; then
  bash scripts/test-asan.sh "$@" || status=$?
fi
exit $status
