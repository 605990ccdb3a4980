#!/usr/bin/env bash
# The CPU suite under AddressSanitizer and UndefinedBehaviorSanitizer (the asan preset: -O1,
# assertions on), as CI runs it after the plain suite. Any sanitizer report fails its test.
# Left out, to keep CI under 45 minutes on 2 cores: the validation runs and the long scene
# runs (they test physics, which the plain suite does; under ASan each takes 3 to 10 times
# as long), the Python analysis package and ParaView renders (no solvo code of their own),
# the out-of-tree plugin build and the SIGKILL trials (timing-based; the plain suite runs
# them), the one-thread variants of the backend tests (the same code as their [openmp]
# runs, which the sanitizers see with threads), and the test cases tagged [long] (the asan
# preset's SOLVO_TEST_SPEC, "~[long]": physics runs such as dfsph's hydrostatic tank).
# Extra arguments go to ctest.
source "$(dirname "$0")/prepare.sh"
cmake --preset asan >/dev/null
cmake --build --preset asan
# halt_on_error: the first report fails the test; assimp's known leaks are suppressed
# (tests/fuzz/lsan.supp, docs/reliability.md).
export ASAN_OPTIONS=halt_on_error=1:detect_leaks=1:abort_on_error=0
export UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
export LSAN_OPTIONS=suppressions=$PWD/tests/fuzz/lsan.supp
ctest --preset asan -j "$(nproc)" \
  -E '^(validation\.|app\.(sphere_pour_dissolves|demo_dam_break|hydrostatic_tank|scene_opens\.|explain_every_scene|forcing_momentum|calibrate_eq5|sweep_eq5_small|melting_fig17_fig18|melting_conduction_ice_block|antacid_bubbles|coastal_arch|river_bed)|analysis\.|sdk\.|output\.views|restart\.(sigkill|bit_exact_bubbles)|sample\.bunny_with_every|.*\[openmp1\]$)' \
  "$@"
