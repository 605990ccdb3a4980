solvo_add_plugin(sampler_sph SOURCES sph_sampler.cpp KERNELS sph_sampling.kernels.inl REGISTERS sph)
target_link_libraries(sampler_sph PUBLIC solvo_geometry solvo_sph)
