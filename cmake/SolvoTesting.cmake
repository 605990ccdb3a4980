# solvo's test harness, the same in this source tree and for a plugin built out of tree
# against an installed solvo (find_package(solvo) includes this file).
#
# solvo_add_backend_test(<name> SOURCES <src>... [KERNELS <file.kernels.inl>...] [LIBS <lib>...]
#                        [LABELS <label>...])
#
# builds one Catch2 v2 executable and registers it once per backend: <name>[openmp1] (OpenMP
# with one thread: the reference), <name>[openmp] (all threads) and, when solvo was built
# with CUDA, <name>[cuda], which reports itself skipped (exit code 77) where there is no GPU.
# The executable's main() (testing/main.cpp) creates the backend the run names; a test case
# takes it from solvo::test::backend() and the reference from solvo::test::reference()
# (testing/backend_fixture.hpp).
set(_solvo_testing_dir ${CMAKE_CURRENT_LIST_DIR})

# solvo_uses_every_core(<test>...): the tests run OpenMP on every core, so ctest -j gives each
# all of the machine's processors instead of running another test beside it. Two such runs
# side by side on 2 cores spin in each other's barriers: the hydrostatic tank took 276 s in
# ctest -j 2 against 56 s alone.
cmake_host_system_information(RESULT _solvo_cores QUERY NUMBER_OF_LOGICAL_CORES)
function(solvo_uses_every_core)
  set_tests_properties(${ARGN} PROPERTIES PROCESSORS ${_solvo_cores})
endfunction()

# The harness's main() as an object library: in this tree tests/CMakeLists.txt defines it
# from tests/support; out of tree it comes from the copy installed beside this file
# (<prefix>/lib/cmake/solvo/testing: main.cpp and backend_fixture.hpp).
function(_solvo_test_main)
  if(TARGET solvo_test_main)
    return()
  endif()
  if(NOT TARGET Catch2::Catch2)
    find_package(Catch2 2 REQUIRED)
  endif()
  add_library(solvo_test_main OBJECT ${_solvo_testing_dir}/testing/main.cpp)
  target_link_libraries(solvo_test_main PUBLIC solvo::solvo Catch2::Catch2)
  target_include_directories(solvo_test_main PUBLIC ${_solvo_testing_dir}/testing)
endfunction()

function(solvo_add_backend_test name)
  cmake_parse_arguments(arg "" "" "SOURCES;KERNELS;LIBS;LABELS" ${ARGN})
  _solvo_test_main()
  add_executable(${name} ${arg_SOURCES})
  target_link_libraries(${name} PRIVATE solvo_test_main ${arg_LIBS})
  solvo_target_settings(${name})
  if(arg_KERNELS)
    solvo_add_kernels(${name} ${arg_KERNELS})
  endif()
  set(backends openmp1 openmp)
  if(SOLVO_WITH_CUDA)
    list(APPEND backends cuda)
  endif()
  foreach(backend IN LISTS backends)
    set(env "")
    if(backend STREQUAL "openmp1")
      set(env SOLVO_TEST_BACKEND=openmp SOLVO_TEST_THREADS=1)
    elseif(backend STREQUAL "openmp")
      set(env SOLVO_TEST_BACKEND=openmp SOLVO_TEST_THREADS=0)
    else()
      set(env SOLVO_TEST_BACKEND=${backend})
    endif()
    # SOLVO_TEST_SPEC: a Catch2 test spec for every backend test (the asan preset's "~[long]"
    # leaves out the long physics cases, which the plain suite runs).
    add_test(NAME "${name}[${backend}]" COMMAND ${name} ${SOLVO_TEST_SPEC})
    set_tests_properties("${name}[${backend}]" PROPERTIES
      ENVIRONMENT "${env}" SKIP_RETURN_CODE 77 LABELS "backend;${backend};${arg_LABELS}")
    if(NOT backend STREQUAL "openmp1")
      solvo_uses_every_core("${name}[${backend}]")
    endif()
  endforeach()
endfunction()
