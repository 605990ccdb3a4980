solvo_add_plugin(bubbles SOURCES bubbles.cpp KERNELS bubbles.kernels.inl)
target_link_libraries(bubbles PUBLIC solvo_sph)
