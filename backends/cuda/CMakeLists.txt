target_sources(solvo_core PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/cuda_backend.cu)
target_include_directories(solvo_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(solvo_core PUBLIC CUDA::cudart_static)
set_target_properties(solvo_core PROPERTIES CUDA_SEPARABLE_COMPILATION OFF
  CUDA_RUNTIME_LIBRARY Static)
