find_package(CLI11 REQUIRED)
find_package(spdlog REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Boost REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C)  # checkpoints

# Everything of the command but main(), so that tests can load scenes as the command does.
add_library(solvo_app STATIC scene.cpp yaml_source.cpp shape_yaml.cpp run.cpp sample.cpp progress.cpp
  reference.cpp calibrate.cpp checkpoint.cpp scene_diff.cpp sweep.cpp sweep_study.cpp
  sweep_member.cpp sweep_pool.cpp sweep_results.cpp sweep_slurm.cpp)
target_link_libraries(solvo_app PUBLIC solvo_sdk solvo_plugins solvo_solids Eigen3::Eigen Boost::headers yaml-cpp
  spdlog::spdlog nlohmann_json::nlohmann_json ${HDF5_C_LIBRARIES})
target_include_directories(solvo_app PRIVATE ${HDF5_INCLUDE_DIRS})
target_compile_definitions(solvo_app PRIVATE ${HDF5_DEFINITIONS})
target_include_directories(solvo_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
solvo_target_settings(solvo_app)
# GCC 12 reports false dangling-pointer warnings inside yaml-cpp's inline node code.
target_compile_options(solvo_app PRIVATE -Wno-dangling-pointer)

add_executable(solvo main.cpp bench_fluid.cpp)
target_link_libraries(solvo PRIVATE solvo_app solvo_bench CLI11::CLI11)
solvo_target_settings(solvo)
set_target_properties(solvo PROPERTIES INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
install(TARGETS solvo RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
