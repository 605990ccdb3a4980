# Tests. Backend-generic tests are built once and registered once per backend:
#   <name>[openmp1] (the reference, one thread), <name>[openmp] (all threads) and, when
#   CUDA is compiled in, <name>[cuda], which reports itself skipped where there is no GPU.
solvo_header_only_dependency(Catch2::Catch2 SOLVO_CATCH2_INCLUDE_DIR catch2/catch.hpp Catch2 2)

add_library(solvo_test_main OBJECT support/main.cpp)
target_link_libraries(solvo_test_main PUBLIC solvo_sdk Catch2::Catch2)
target_include_directories(solvo_test_main PUBLIC support)

# solvo_add_backend_test(<name> SOURCES ... [KERNELS ...] [LIBS ...] [LABELS ...]): the
# harness an out-of-tree plugin gets too (installed with the SDK, cmake/SolvoTesting.cmake).
include(SolvoTesting)

# solvo_add_test(<name> SOURCES ... [LIBS ...]): a test that does not depend on a backend.
function(solvo_add_test name)
  cmake_parse_arguments(arg "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${arg_SOURCES})
  target_link_libraries(${name} PRIVATE solvo_test_main ${arg_LIBS})
  solvo_target_settings(${name})
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES LABELS "${arg_LABELS}")
endfunction()

add_subdirectory(core)
add_subdirectory(plugins)
add_subdirectory(geometry)
add_subdirectory(layering)
if(SOLVO_BUILD_APPS)
  add_subdirectory(apps)
  add_subdirectory(scenes)
  add_subdirectory(output)
  add_subdirectory(restart)
  add_subdirectory(sdk)
  add_subdirectory(analysis)
  add_subdirectory(fuzz)
endif()
