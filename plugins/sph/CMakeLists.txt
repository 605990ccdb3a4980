# Header-only SPH building blocks shared by the fluid, boundary, dissolution and sampling
# plugins: smoothing kernels and equations of state.
add_library(solvo_sph INTERFACE)
target_include_directories(solvo_sph INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(solvo_sph INTERFACE solvo_core)
