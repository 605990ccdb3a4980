solvo_add_plugin(surface_tension_akinci SOURCES akinci2013.cpp KERNELS akinci2013.kernels.inl
  REGISTERS akinci2013)
target_link_libraries(surface_tension_akinci PUBLIC solvo_sph)
