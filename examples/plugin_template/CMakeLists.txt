# A phenomenon plugin built out of tree against an installed solvo:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<solvo prefix> && cmake --build build
#   ctest --test-dir build
#   solvo run drag_demo.yaml --plugin build/libdrag.so
cmake_minimum_required(VERSION 3.25)
project(solvo_drag_plugin LANGUAGES CXX)

find_package(solvo REQUIRED)
if(SOLVO_WITH_CUDA)
  set(CMAKE_CUDA_ARCHITECTURES 90 CACHE STRING "")
  enable_language(CUDA)
endif()

# One line per plugin: sources, and the kernel file compiled once per backend.
solvo_add_plugin(drag SOURCES drag.cpp KERNELS drag.kernels.inl)

# The plugin's test, on every backend solvo was built with (test_drag[openmp1], [openmp],
# [cuda]): solvo's own test harness, installed with it. The test loads the library as
# `solvo run --plugin` does.
enable_testing()
solvo_add_backend_test(test_drag SOURCES test_drag.cpp)
target_compile_definitions(test_drag PRIVATE DRAG_LIBRARY="$<TARGET_FILE:drag>")
add_dependencies(test_drag drag)
