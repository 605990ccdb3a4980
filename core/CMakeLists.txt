# solvo_core: the particle set, registries, parameters, the simulation loop, the neighbour
# grid and the backend interface. It knows no physics and no backend's implementation: the
# backends are libraries of their own (backends/) that register themselves.
add_library(solvo_core SHARED
  src/atomic_file.cpp
  src/backend.cpp
  src/connected_components.cpp
  src/host_snapshot.cpp
  src/neighbour_grid.cpp
  src/parameters.cpp
  src/particle_set.cpp
  src/registry.cpp
  src/simulation.cpp
  src/state.cpp
  src/vec3.cpp
)
set_target_properties(solvo_core PROPERTIES OUTPUT_NAME solvo EXPORT_NAME core)
target_include_directories(solvo_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(solvo_core PUBLIC OpenMP::OpenMP_CXX ${CMAKE_DL_LIBS})
if(SOLVO_DOUBLE)
  target_compile_definitions(solvo_core PUBLIC SOLVO_USE_DOUBLE)
endif()
if(SOLVO_WITH_CUDA)
  target_compile_definitions(solvo_core PUBLIC SOLVO_WITH_CUDA)
endif()
solvo_target_settings(solvo_core)

# Version and git revision, for the provenance attributes of output files. The revision is
# read at every build (cmake/GitRevision.cmake), not only at configure time.
set(revision_header ${CMAKE_CURRENT_BINARY_DIR}/generated/solvo_git_revision.hpp)
add_custom_target(solvo_git_revision
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUTPUT=${revision_header}
          -P ${PROJECT_SOURCE_DIR}/cmake/GitRevision.cmake
  BYPRODUCTS ${revision_header}
  COMMENT "git revision")
add_dependencies(solvo_core solvo_git_revision)
target_include_directories(solvo_core PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
set_source_files_properties(src/simulation.cpp PROPERTIES COMPILE_DEFINITIONS
  "SOLVO_VERSION=\"${PROJECT_VERSION}\"")
solvo_add_kernels(solvo_core src/particle_set.kernels.inl src/neighbour_grid.kernels.inl
  src/connected_components.kernels.inl)

add_subdirectory(sph)
add_subdirectory(geometry)
