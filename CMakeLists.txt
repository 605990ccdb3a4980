cmake_minimum_required(VERSION 3.25)

# CUDA 13 dropped the architecture CMake 3.25 probes with by default, so the architectures
# must be known before CUDA is enabled.
option(SOLVO_WITH_CUDA "Build the CUDA backend" OFF)
option(SOLVO_CUDA_FAST_MATH "CUDA kernels with --use_fast_math (cmake/SolvoCompilerSettings.cmake)" ON)
if(SOLVO_WITH_CUDA AND NOT DEFINED CMAKE_CUDA_ARCHITECTURES)
  set(CMAKE_CUDA_ARCHITECTURES 90 CACHE STRING "CUDA architectures")
endif()

project(solvo VERSION 0.1.0 LANGUAGES C CXX)

option(SOLVO_DOUBLE "Double precision for particle state (default: single)" OFF)
option(SOLVO_BUILD_TESTS "Build the tests" ON)
option(SOLVO_WITH_IO "Build the HDF5 and VTK writers (needs HDF5, VTK)" ON)
option(SOLVO_WITH_MESHES "Mesh import and sampling metrics (needs CGAL, assimp)" ON)
option(SOLVO_WITH_TERRAIN "Heightfield terrain shapes (needs libpng, xtensor, libnoise)"
  ${SOLVO_WITH_MESHES})
option(SOLVO_BUILD_APPS "Build the solvo command (needs CLI11, spdlog, yaml-cpp, the writers)" ON)
option(SOLVO_BUILD_BENCH "Build the benchmarks" ON)
set(SOLVO_TEST_SPEC "" CACHE STRING
    "Catch2 test spec for every backend test, e.g. ~[long] (the asan preset's)")
option(SOLVO_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

include(GNUInstallDirs)
list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(SolvoCompilerSettings)
include(SolvoDependencies)
include(SolvoKernels)
include(SolvoPlugin)
include(SolvoBackend)

find_package(OpenMP REQUIRED COMPONENTS CXX)
solvo_header_only_dependency(nlohmann_json::nlohmann_json SOLVO_JSON_INCLUDE_DIR nlohmann/json.hpp
  nlohmann_json 3)
if(SOLVO_WITH_MESHES)
  find_package(CGAL REQUIRED)
  find_package(assimp REQUIRED)
endif()
if(SOLVO_WITH_CUDA)
  enable_language(CUDA)
  set(CMAKE_CUDA_STANDARD 17)
  set(CMAKE_CUDA_STANDARD_REQUIRED ON)
  set(CMAKE_CUDA_RUNTIME_LIBRARY Static)
  find_package(CUDAToolkit REQUIRED)
endif()

# Layers, each depending only on those before it: backends (their exec headers come first
# because core's own kernels are compiled against them) and core -> sph -> geometry ->
# plugins -> apps. tests/layering checks the include graph against this order.
add_subdirectory(backends)
add_subdirectory(core)
solvo_generate_builtin_backends()
add_subdirectory(plugins)
solvo_generate_builtin_plugins()

# solvo::solvo, what an application or an out-of-tree plugin links: the core, the backends
# (registered as the program starts), the SPH building blocks and the geometry.
add_library(solvo_sdk INTERFACE)
set_target_properties(solvo_sdk PROPERTIES EXPORT_NAME solvo)
target_link_libraries(solvo_sdk INTERFACE solvo_core solvo_backends solvo_sph solvo_geometry)
add_library(solvo::solvo ALIAS solvo_sdk)
if(SOLVO_WITH_MESHES)
  add_subdirectory(data)
endif()

if(SOLVO_BUILD_APPS)
  add_subdirectory(apps/solvo)
endif()
if(SOLVO_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(SOLVO_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

# The SDK: `cmake --install` puts libsolvo, its headers, the solvo command and a CMake
# package in the prefix, so that find_package(solvo) + solvo_add_plugin() build a plugin
# out of tree (see examples/plugin_template and docs/plugins.md).
include(CMakePackageConfigHelpers)
set(sdk_targets solvo_core solvo_sph solvo_geometry solvo_backends solvo_backend_openmp
  solvo_exec_openmp solvo_sdk)
if(SOLVO_WITH_CUDA)
  list(APPEND sdk_targets solvo_backend_cuda solvo_exec_cuda)
endif()
install(TARGETS ${sdk_targets} EXPORT solvoTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY core/include/ core/sph/include/ core/geometry/include/
  backends/openmp/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
if(SOLVO_WITH_CUDA)
  install(DIRECTORY backends/cuda/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endif()
install(EXPORT solvoTargets NAMESPACE solvo:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/solvo)
configure_package_config_file(cmake/solvoConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/solvoConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/solvo)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/solvoConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/solvoConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/solvoConfigVersion.cmake
  cmake/SolvoPlugin.cmake cmake/SolvoKernels.cmake cmake/SolvoBackend.cmake
  cmake/SolvoCompilerSettings.cmake cmake/SolvoTesting.cmake cmake/kernel_tu.in
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/solvo)
# The test harness (solvo_add_backend_test, cmake/SolvoTesting.cmake): its main() and
# fixture header, so that an out-of-tree plugin's tests run on every backend.
install(FILES tests/support/main.cpp tests/support/backend_fixture.hpp
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/solvo/testing)

# The analysis tools (docs/analysis.md): the ParaView plugin in share/solvo/paraview and the
# solvo_analysis package it imports in share/solvo/python (the plugin looks there, beside
# itself). `cmake --install build/cpu --component analysis` installs only these.
install(FILES paraview/solvo_filters.py DESTINATION ${CMAKE_INSTALL_DATADIR}/solvo/paraview
  COMPONENT analysis)
install(DIRECTORY python/solvo_analysis DESTINATION ${CMAKE_INSTALL_DATADIR}/solvo/python
  COMPONENT analysis FILES_MATCHING PATTERN "*.py")
