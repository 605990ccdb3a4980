# solvo_add_kernels(<target> <file.kernels.inl>...)
#
# Physics is written once. A kernel file defines its entry points between
# SOLVO_KERNELS_BEGIN and SOLVO_KERNELS_END using parallel_for / reduce / ...; this helper
# compiles that one file into an OpenMP translation unit (namespace solvo::openmp) and,
# when SOLVO_WITH_CUDA is on, into a CUDA one (namespace solvo::cuda). The plugin's own
# code declares the entry points with SOLVO_DECLARE_KERNEL and calls them through
# SOLVO_RUN_KERNEL, which picks the backend at run time.
set(_solvo_kernels_template_dir ${CMAKE_CURRENT_LIST_DIR})

# The backend's exec header target: solvo_exec_<backend> in the tree, solvo::exec_<backend>
# for a plugin built against an installed solvo.
function(_solvo_link_exec target backend)
  if(TARGET solvo_exec_${backend})
    target_link_libraries(${target} PRIVATE solvo_exec_${backend})
  else()
    target_link_libraries(${target} PRIVATE solvo::exec_${backend})
  endif()
endfunction()

function(solvo_add_kernels target)
  foreach(kernel_file IN LISTS ARGN)
    get_filename_component(abs ${kernel_file} ABSOLUTE)
    get_filename_component(stem ${kernel_file} NAME_WE)
    set(SOLVO_KERNEL_FILE ${abs})
    set(out_dir ${CMAKE_CURRENT_BINARY_DIR}/kernels)
    set(SOLVO_KERNEL_BACKEND openmp)
    set(SOLVO_KERNEL_EXEC_HEADER "solvo/backends/openmp/exec.hpp")
    configure_file(${_solvo_kernels_template_dir}/kernel_tu.in ${out_dir}/${stem}.openmp.cpp @ONLY)
    target_sources(${target} PRIVATE ${out_dir}/${stem}.openmp.cpp)
    _solvo_link_exec(${target} openmp)
    if(SOLVO_WITH_CUDA)
      get_property(languages GLOBAL PROPERTY ENABLED_LANGUAGES)
      if(NOT CUDA IN_LIST languages)
        message(FATAL_ERROR "solvo was built with CUDA: enable the CUDA language "
                            "(project(... LANGUAGES CXX CUDA)) to compile ${kernel_file}")
      endif()
      set(SOLVO_KERNEL_BACKEND cuda)
      set(SOLVO_KERNEL_EXEC_HEADER "solvo/backends/cuda/exec.cuh")
      configure_file(${_solvo_kernels_template_dir}/kernel_tu.in ${out_dir}/${stem}.cuda.cu @ONLY)
      target_sources(${target} PRIVATE ${out_dir}/${stem}.cuda.cu)
      _solvo_link_exec(${target} cuda)
    endif()
  endforeach()
endfunction()
