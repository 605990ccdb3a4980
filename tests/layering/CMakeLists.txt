# The include graph keeps the layers (docs/design.md, "Layers"); and the check is shown to
# fail on a bad include: core including a backend, geometry a plugin, a plugin another
# plugin's private header.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
set(check ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.py)
add_test(NAME layering.include_graph COMMAND Python3::Interpreter ${check} ${PROJECT_SOURCE_DIR})
foreach(bad IN ITEMS
    "core/src/backend.cpp:solvo/backends/openmp/openmp_backend.hpp"
    "core/geometry/src/csg.cpp:solvo/solids/solids.hpp"
    "plugins/dissolution/dissolution.cpp:../fluid_wcsph/wcsph_views.hpp")
  string(REGEX REPLACE "[:/.]" "_" name "${bad}")
  add_test(NAME layering.fails_on_${name}
    COMMAND Python3::Interpreter ${check} ${PROJECT_SOURCE_DIR} --inject ${bad})
  set_tests_properties(layering.fails_on_${name} PROPERTIES WILL_FAIL TRUE)
endforeach()
set_tests_properties(layering.include_graph PROPERTIES LABELS layering)
