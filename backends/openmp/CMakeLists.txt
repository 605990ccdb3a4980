target_sources(solvo_core PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/openmp_backend.cpp)
target_include_directories(solvo_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
