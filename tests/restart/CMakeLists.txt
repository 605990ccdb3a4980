# Checkpoints and restarts (docs/checkpoints.md): bit-exact continuation on OpenMP with one
# thread and with all, a changed scene refused, runs killed with SIGKILL at random moments
# resumed to the uninterrupted run's state, and a full disk (a small tmpfs) stopping cleanly.
set(check ${CMAKE_CURRENT_SOURCE_DIR}/restart_check.py)
set(work ${CMAKE_CURRENT_BINARY_DIR})
foreach(threads 1 0)
  add_test(NAME restart.bit_exact_threads_${threads}
    COMMAND /usr/bin/python3 ${check} $<TARGET_FILE:solvo> ${work}/bit_exact_${threads} bit_exact ${threads})
endforeach()
# Bubbles: particles born and removed, random streams, the grid of the step before.
add_test(NAME restart.bit_exact_bubbles
  COMMAND /usr/bin/python3 ${check} $<TARGET_FILE:solvo> ${work}/bit_exact_bubbles bit_exact 0
          ${CMAKE_SOURCE_DIR}/data/scenes/antacid_pills_small.yaml)
# Sediment: grains converted and deposited, its mass log and initial quanta in the state.
add_test(NAME restart.bit_exact_sediment
  COMMAND /usr/bin/python3 ${check} $<TARGET_FILE:solvo> ${work}/bit_exact_sediment bit_exact 0
          ${CMAKE_SOURCE_DIR}/tests/plugins/scenes/sediment_erosion.yaml)
# dfsph: its warm-start stiffness (columns), solver counters, with rigid bodies and dissolution.
add_test(NAME restart.bit_exact_dfsph
  COMMAND /usr/bin/python3 ${check} $<TARGET_FILE:solvo> ${work}/bit_exact_dfsph bit_exact 0
          ${CMAKE_CURRENT_SOURCE_DIR}/restart_dfsph.yaml)
# A skin: the grid reused across the checkpoint for as long as the uninterrupted run reuses it.
add_test(NAME restart.bit_exact_skin
  COMMAND /usr/bin/python3 ${check} $<TARGET_FILE:solvo> ${work}/bit_exact_skin bit_exact 0
          ${CMAKE_CURRENT_SOURCE_DIR}/restart.yaml fluid.neighbour_skin=0.5)
add_test(NAME restart.scene_changed_refused
  COMMAND /usr/bin/python3 ${check} $<TARGET_FILE:solvo> ${work}/scene_changed scene_changed)
add_test(NAME restart.no_checkpoint
  COMMAND /usr/bin/python3 ${check} $<TARGET_FILE:solvo> ${work}/no_checkpoint no_checkpoint)
add_test(NAME restart.sigkill_then_resume
  COMMAND /usr/bin/python3 ${check} $<TARGET_FILE:solvo> ${work}/kill kill)
add_test(NAME restart.disk_full
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/disk_full.sh $<TARGET_FILE:solvo> ${work}/disk_full)
set_tests_properties(restart.disk_full PROPERTIES SKIP_RETURN_CODE 77)
set_tests_properties(restart.bit_exact_threads_1 restart.bit_exact_threads_0
  restart.bit_exact_bubbles restart.bit_exact_sediment restart.bit_exact_dfsph
  restart.bit_exact_skin
  restart.scene_changed_refused restart.no_checkpoint restart.sigkill_then_resume
  restart.disk_full PROPERTIES LABELS "restart")
# Each kills or fills a run of its own folder; the kill test's timing wants a quiet machine.
set_tests_properties(restart.sigkill_then_resume PROPERTIES RUN_SERIAL TRUE TIMEOUT 600)
solvo_add_test(test_state SOURCES test_state.cpp LIBS solvo_app LABELS restart)
# The melting plugin's state (its melt log) and columns across a restart.
add_test(NAME restart.melting
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/melting_restart.sh $<TARGET_FILE:solvo>
  ${CMAKE_SOURCE_DIR}/tests/plugins/scenes/melting.yaml ${work}/melting)
set_tests_properties(restart.melting PROPERTIES LABELS "restart"
  ENVIRONMENT SOLVO_PYTHON=${CMAKE_SOURCE_DIR}/python)
