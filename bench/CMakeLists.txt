# nlohmann/json from Debian; on a machine with only a compiler, give the header's folder
# with -DSOLVO_JSON_INCLUDE_DIR=<dir holding nlohmann/json.hpp>.
set(SOLVO_JSON_INCLUDE_DIR "" CACHE PATH "Folder with nlohmann/json.hpp, if not installed")
if(SOLVO_JSON_INCLUDE_DIR)
  add_library(nlohmann_json::nlohmann_json INTERFACE IMPORTED)
  target_include_directories(nlohmann_json::nlohmann_json INTERFACE ${SOLVO_JSON_INCLUDE_DIR})
else()
  find_package(nlohmann_json 3 REQUIRED)
endif()
add_library(solvo_bench STATIC neighbour_bench.cpp)
target_link_libraries(solvo_bench PUBLIC solvo_core nlohmann_json::nlohmann_json)
target_include_directories(solvo_bench PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
solvo_target_settings(solvo_bench)
solvo_add_kernels(solvo_bench neighbour_bench.kernels.inl)

add_executable(bench_neighbours bench_neighbours_main.cpp)
target_link_libraries(bench_neighbours PRIVATE solvo_bench)
solvo_target_settings(bench_neighbours)
