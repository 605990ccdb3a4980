solvo_add_plugin(boundary_akinci SOURCES akinci2012.cpp KERNELS akinci.kernels.inl REGISTERS akinci2012)
target_link_libraries(boundary_akinci PUBLIC solvo_sph)
