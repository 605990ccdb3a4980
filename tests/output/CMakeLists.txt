# Outputs as users meet them: opened in ParaView (pvpython) and with h5py, also after a
# run was stopped with Ctrl-C or killed, and rendered headless by the views of
# paraview/views/ (the pictures must show particles, from the .xdmf and from the .pvd).
set(out ${CMAKE_CURRENT_BINARY_DIR})
add_test(NAME output.paraview_and_h5py_open_a_run
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_and_open.sh $<TARGET_FILE:solvo> ${out}/opened)
add_test(NAME output.ctrl_c_stops_cleanly
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/stop_run.sh $<TARGET_FILE:solvo> ${out}/interrupted INT 130)
add_test(NAME output.sigkill_leaves_readable_steps
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/stop_run.sh $<TARGET_FILE:solvo> ${out}/killed KILL 137)
add_test(NAME output.views_show_the_particles
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_and_render.sh $<TARGET_FILE:solvo> ${out}/rendered)
set_tests_properties(output.paraview_and_h5py_open_a_run output.ctrl_c_stops_cleanly
  output.sigkill_leaves_readable_steps output.views_show_the_particles PROPERTIES LABELS "output")
