# Tests. Backend-generic tests are built once and registered once per backend:
#   <name>[openmp1] (the reference, one thread), <name>[openmp] (all threads) and, when
#   CUDA is compiled in, <name>[cuda], which reports itself skipped where there is no GPU.
# Catch2 from Debian; where only a compiler is at hand (the GPU machine), the single
# header can be given with -DSOLVO_CATCH2_INCLUDE_DIR=<dir holding catch2/catch.hpp>.
set(SOLVO_CATCH2_INCLUDE_DIR "" CACHE PATH "Folder with catch2/catch.hpp, if Catch2 is not installed")
if(SOLVO_CATCH2_INCLUDE_DIR)
  add_library(Catch2::Catch2 INTERFACE IMPORTED)
  target_include_directories(Catch2::Catch2 INTERFACE ${SOLVO_CATCH2_INCLUDE_DIR})
else()
  find_package(Catch2 2 REQUIRED)
endif()

add_library(solvo_test_main OBJECT support/main.cpp)
target_link_libraries(solvo_test_main PUBLIC solvo_core Catch2::Catch2)
target_include_directories(solvo_test_main PUBLIC support)

set(SOLVO_TEST_BACKENDS openmp1 openmp)
if(SOLVO_WITH_CUDA)
  list(APPEND SOLVO_TEST_BACKENDS cuda)
endif()

# solvo_add_backend_test(<name> SOURCES ... [KERNELS ...] [LIBS ...] [LABELS ...])
function(solvo_add_backend_test name)
  cmake_parse_arguments(arg "" "" "SOURCES;KERNELS;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${arg_SOURCES})
  target_link_libraries(${name} PRIVATE solvo_test_main ${arg_LIBS})
  solvo_target_settings(${name})
  if(arg_KERNELS)
    solvo_add_kernels(${name} ${arg_KERNELS})
  endif()
  foreach(backend IN LISTS SOLVO_TEST_BACKENDS)
    set(env "")
    if(backend STREQUAL "openmp1")
      set(env SOLVO_TEST_BACKEND=openmp SOLVO_TEST_THREADS=1)
    elseif(backend STREQUAL "openmp")
      set(env SOLVO_TEST_BACKEND=openmp SOLVO_TEST_THREADS=0)
    else()
      set(env SOLVO_TEST_BACKEND=${backend})
    endif()
    add_test(NAME "${name}[${backend}]" COMMAND ${name})
    set_tests_properties("${name}[${backend}]" PROPERTIES
      ENVIRONMENT "${env}" SKIP_RETURN_CODE 77 LABELS "backend;${backend};${arg_LABELS}")
  endforeach()
endfunction()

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
if(SOLVO_BUILD_APPS)
  add_subdirectory(apps)
  add_subdirectory(scenes)
  add_subdirectory(output)
  add_subdirectory(sdk)
endif()
