add_subdirectory(openmp)
if(SOLVO_WITH_CUDA)
  add_subdirectory(cuda)
endif()
