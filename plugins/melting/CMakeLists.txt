solvo_add_plugin(melting SOURCES melting.cpp heater_temperature.cpp melting_log.cpp KERNELS melting.kernels.inl)
target_link_libraries(melting PUBLIC solvo_geometry solvo_sph)
