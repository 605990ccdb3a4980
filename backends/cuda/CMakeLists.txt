add_library(solvo_exec_cuda INTERFACE)
set_target_properties(solvo_exec_cuda PROPERTIES EXPORT_NAME exec_cuda)
target_include_directories(solvo_exec_cuda INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(solvo_exec_cuda INTERFACE CUDA::cudart_static)

solvo_add_backend(cuda SOURCES cuda_backend.cu)
target_link_libraries(solvo_backend_cuda PRIVATE solvo_exec_cuda)
set_target_properties(solvo_backend_cuda PROPERTIES CUDA_SEPARABLE_COMPILATION OFF
  CUDA_RUNTIME_LIBRARY Static)
