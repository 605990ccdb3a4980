solvo_add_plugin(fluid_dfsph SOURCES dfsph.cpp KERNELS dfsph.kernels.inl REGISTERS dfsph)
target_link_libraries(fluid_dfsph PUBLIC solvo_sph)
