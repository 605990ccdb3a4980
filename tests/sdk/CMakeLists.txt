add_test(NAME sdk.template_plugin_out_of_tree
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/build_template.sh ${CMAKE_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/template)
set_tests_properties(sdk.template_plugin_out_of_tree PROPERTIES LABELS "sdk" TIMEOUT 600)
