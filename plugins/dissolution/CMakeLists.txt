solvo_add_plugin(dissolution SOURCES dissolution.cpp dissolution_log.cpp KERNELS dissolution.kernels.inl)
target_link_libraries(dissolution PUBLIC solvo_geometry solvo_sph)
