# The SPH layer (installed): smoothing kernels, the lattice, the fluid's settings and the
# contracts plugins share (pair terms added to a fluid pass, the phase-change path).
add_library(solvo_sph INTERFACE)
set_target_properties(solvo_sph PROPERTIES EXPORT_NAME sph)
target_include_directories(solvo_sph INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(solvo_sph INTERFACE solvo_core)
