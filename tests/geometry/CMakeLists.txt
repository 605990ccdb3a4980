# Shapes, SDF grids, meshes (host) and samplers (every backend).
solvo_add_test(test_shapes SOURCES test_shapes.cpp LIBS solvo_geometry)
if(SOLVO_WITH_TERRAIN)
  find_package(PNG REQUIRED)
  find_package(xtensor REQUIRED)
  solvo_add_test(test_heightfield SOURCES test_heightfield.cpp LIBS solvo_geometry PNG::PNG xtensor)
endif()
solvo_add_backend_test(test_sph_sampler SOURCES test_sph_sampler.cpp
  LIBS solvo_geometry solvo_plugins)
if(SOLVO_WITH_MESHES)
  solvo_add_test(test_meshes SOURCES test_meshes.cpp LIBS solvo_geometry)
  solvo_add_backend_test(test_samplers SOURCES test_samplers.cpp test_metrics.cpp
    LIBS solvo_geometry solvo_plugins)
  foreach(t test_meshes test_samplers)
    if(SOLVO_HAVE_BUNNY)
      target_compile_definitions(${t} PRIVATE SOLVO_BUNNY_PATH="${SOLVO_BUNNY}")
      add_dependencies(${t} solvo_test_meshes)
    endif()
  endforeach()
endif()

# `solvo sample` as a user runs it: files ParaView opens, and clear errors for bad input.
if(SOLVO_WITH_MESHES AND SOLVO_BUILD_APPS)
  set(expect ${CMAKE_SOURCE_DIR}/tests/apps/expect.sh)
  set(meshes ${CMAKE_CURRENT_SOURCE_DIR}/meshes)
  set(out ${CMAKE_CURRENT_BINARY_DIR})
  if(SOLVO_HAVE_BUNNY)
    add_test(NAME sample.bunny_with_every_sampler_opens_in_paraview
      COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/sample_and_open.sh $<TARGET_FILE:solvo> ${SOLVO_BUNNY}
              ${out}/bunny)
    set_tests_properties(sample.bunny_with_every_sampler_opens_in_paraview PROPERTIES LABELS "output")
  endif()
  set(cache SOLVO_CACHE_DIR=${out}/cache)
  add_test(NAME sample.spacing_larger_than_shape COMMAND ${expect} 2 "larger than the shape"
    $<TARGET_FILE:solvo> sample "{type: sphere, radius: 0.01}" --spacing 0.1 --out ${out}/big)
  add_test(NAME sample.open_mesh COMMAND ${expect} 2 "open_box.off: the mesh is not closed: 3 edges"
    $<TARGET_FILE:solvo> sample ${meshes}/open_box.off --spacing 0.1 --out ${out}/open)
  add_test(NAME sample.inward_mesh_is_fixed COMMAND ${expect} 0 "faces pointed inwards; flipped"
    $<TARGET_FILE:solvo> sample ${meshes}/inward_cube.off --sampler grid --spacing 0.1 --out ${out}/inward)
  add_test(NAME sample.missing_mesh COMMAND ${expect} 2 "no such file .*nothere.stl"
    $<TARGET_FILE:solvo> sample ${meshes}/nothere.stl --spacing 0.1 --out ${out}/missing)
  add_test(NAME sample.unknown_shape COMMAND ${expect} 2 "unknown shape type 'spher' \\(did you mean 'sphere'\\?\\)"
    $<TARGET_FILE:solvo> sample spher --spacing 0.1 --out ${out}/unknown)
  add_test(NAME sample.unknown_shape_key COMMAND ${expect} 2 "SHAPE:1:.*radiu.*did you mean 'radius'"
    $<TARGET_FILE:solvo> sample "{type: sphere, radiu: 1}" --spacing 0.1 --out ${out}/key)
  add_test(NAME sample.unknown_sampler COMMAND ${expect} 2 "no sampler plugin 'sp'|unknown.*'sp'"
    $<TARGET_FILE:solvo> sample sphere --sampler sp --spacing 0.1 --out ${out}/sampler)
  add_test(NAME sample.bad_sampler_parameter COMMAND ${expect} 2 "iterations.*integer"
    $<TARGET_FILE:solvo> sample sphere --param iterations=lots --spacing 0.1 --out ${out}/param)
  add_test(NAME sample.spacing_or_count COMMAND ${expect} 2 "exactly one of --spacing and --count"
    $<TARGET_FILE:solvo> sample sphere --spacing 0.1 --count 100 --out ${out}/both)
  set_tests_properties(sample.spacing_larger_than_shape sample.open_mesh sample.inward_mesh_is_fixed
    sample.missing_mesh sample.unknown_shape sample.unknown_shape_key sample.unknown_sampler
    sample.bad_sampler_parameter sample.spacing_or_count PROPERTIES ENVIRONMENT "${cache}")
endif()
