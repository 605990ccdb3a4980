# The primitives kernel files are compiled with (parallel_for, reduce, scan, sort ...).
add_library(solvo_exec_openmp INTERFACE)
set_target_properties(solvo_exec_openmp PROPERTIES EXPORT_NAME exec_openmp)
target_include_directories(solvo_exec_openmp INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(solvo_exec_openmp INTERFACE OpenMP::OpenMP_CXX)

solvo_add_backend(openmp SOURCES openmp_backend.cpp)
target_link_libraries(solvo_backend_openmp PRIVATE solvo_exec_openmp)
