add_library(solvo_bench STATIC neighbour_bench.cpp)
target_link_libraries(solvo_bench PUBLIC solvo_core solvo_backends nlohmann_json::nlohmann_json)
target_include_directories(solvo_bench PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
solvo_target_settings(solvo_bench)
solvo_add_kernels(solvo_bench neighbour_bench.kernels.inl)

add_executable(bench_neighbours bench_neighbours_main.cpp)
target_link_libraries(bench_neighbours PRIVATE solvo_bench)
solvo_target_settings(bench_neighbours)

if(SOLVO_WITH_MESHES)
  add_executable(bench_sdf bench_sdf.cpp)
  target_link_libraries(bench_sdf PRIVATE solvo_geometry solvo_backends nlohmann_json::nlohmann_json)
  solvo_target_settings(bench_sdf)
endif()

add_executable(bench_components bench_components.cpp)
target_link_libraries(bench_components PRIVATE solvo_core solvo_backends nlohmann_json::nlohmann_json)
solvo_target_settings(bench_components)

find_package(CLI11 QUIET)
if(TARGET rigid_bodies AND CLI11_FOUND)
  add_executable(bench_rigid_bodies bench_rigid_bodies.cpp)
  target_link_libraries(bench_rigid_bodies PRIVATE solvo_plugins solvo_solids solvo_backends solvo_geometry
    CLI11::CLI11 nlohmann_json::nlohmann_json)
  solvo_target_settings(bench_rigid_bodies)
endif()

if(TARGET bubbles AND SOLVO_BUILD_APPS)
  find_package(CLI11 REQUIRED)
  add_executable(bench_bubbles bench_bubbles.cpp)
  target_link_libraries(bench_bubbles PRIVATE solvo_plugins solvo_sph solvo_backends
    CLI11::CLI11 nlohmann_json::nlohmann_json)
  solvo_target_settings(bench_bubbles)
endif()

# The melting plugin's cost per step (scenes loaded as `solvo run` loads them).
if(SOLVO_BUILD_APPS AND TARGET solvo_app)
  find_package(CLI11 REQUIRED)
  add_executable(bench_melting bench_melting.cpp)
  target_link_libraries(bench_melting PRIVATE solvo_app CLI11::CLI11 nlohmann_json::nlohmann_json)
  solvo_target_settings(bench_melting)
endif()
