# solvo_geometry: shapes as signed distance functions, SDF grids for kernels on every
# backend, the sampler interface, sampling metrics and the volume mass (Eq. 4).
# With SOLVO_WITH_MESHES (default) it also reads meshes (assimp) and measures samples with
# CGAL's kd-tree; without, only the analytic shapes remain (the header-only GPU build).
add_library(solvo_geometry SHARED
  src/primitives.cpp
  src/csg.cpp
  src/shape_catalog.cpp
  src/sdf_grid.cpp
  src/cache.cpp
  src/sampler.cpp
  src/uniform_points.cpp
)
add_library(solvo::geometry ALIAS solvo_geometry)
target_include_directories(solvo_geometry PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(solvo_geometry PUBLIC solvo_core PRIVATE solvo_sph)
if(SOLVO_WITH_MESHES)
  target_sources(solvo_geometry PRIVATE
    src/mesh.cpp
    src/mesh_io.cpp
    src/mesh_precheck.cpp
    src/mesh_check.cpp
    src/mesh_shape.cpp
    src/sampling_metrics.cpp
    src/volume_mass.cpp
    src/solid_sampling.cpp
    src/surface_area.cpp)
  target_link_libraries(solvo_geometry PRIVATE CGAL::CGAL assimp::assimp)
  target_compile_definitions(solvo_geometry PUBLIC SOLVO_WITH_MESHES)
endif()
# Terrain (the heightfield shape): grayscale PNG through libpng, .npy through xtensor,
# fractal noise through libnoise (Debian: libpng-dev libxtensor-dev libnoise-dev).
if(SOLVO_WITH_TERRAIN)
  find_package(PNG REQUIRED)
  find_package(xtensor REQUIRED)
  find_path(NOISE_INCLUDE_DIR libnoise/noise.h REQUIRED)
  find_library(NOISE_LIBRARY noise REQUIRED)
  target_sources(solvo_geometry PRIVATE src/heightfield.cpp)
  target_include_directories(solvo_geometry SYSTEM PRIVATE ${NOISE_INCLUDE_DIR})
  target_link_libraries(solvo_geometry PRIVATE PNG::PNG xtensor ${NOISE_LIBRARY})
  target_compile_definitions(solvo_geometry PUBLIC SOLVO_WITH_TERRAIN)
endif()
solvo_target_settings(solvo_geometry)
