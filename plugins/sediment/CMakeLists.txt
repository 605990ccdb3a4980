solvo_add_plugin(sediment SOURCES sediment.cpp sediment_log.cpp KERNELS sediment.kernels.inl)
target_link_libraries(sediment PUBLIC solvo_geometry solvo_sph)
