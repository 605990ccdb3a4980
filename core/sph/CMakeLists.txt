# The SPH layer (installed, solvo::sph): smoothing kernels, the lattice, the fluid's settings
# and the contracts plugins share (pair terms added to a fluid pass, the rigid bodies'
# motion) with the one phase-change path that every phenomenon detaching solid particles
# calls (solvo/sph/phase_change.hpp).
add_library(solvo_sph SHARED src/phase_change.cpp src/divergence_guard.cpp
  src/fluid_material.cpp src/neighbour_search.cpp)
set_target_properties(solvo_sph PROPERTIES EXPORT_NAME sph)
target_include_directories(solvo_sph PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(solvo_sph PUBLIC solvo_core)
solvo_target_settings(solvo_sph)
solvo_add_kernels(solvo_sph src/phase_change.kernels.inl)
