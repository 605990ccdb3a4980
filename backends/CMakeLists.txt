# Each backend is its own library that registers itself (SOLVO_REGISTER_BACKEND) and an
# interface target with its exec header, which solvo_add_kernels() compiles kernel files
# against. solvo_generate_builtin_backends() (cmake/SolvoBackend.cmake) lists them.
add_subdirectory(openmp)
if(SOLVO_WITH_CUDA)
  add_subdirectory(cuda)
endif()
