solvo_add_plugin(forcing SOURCES forcing.cpp KERNELS forcing.kernels.inl)
target_link_libraries(forcing PUBLIC solvo_geometry solvo_sph)
