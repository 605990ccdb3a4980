solvo_add_plugin(fluid_wcsph SOURCES wcsph.cpp KERNELS wcsph.kernels.inl REGISTERS wcsph)
target_link_libraries(fluid_wcsph PUBLIC solvo_sph)
