solvo_add_plugin(rigid_bodies SOURCES rigid_bodies.cpp KERNELS body_contact.kernels.inl body_motion.kernels.inl)
target_link_libraries(rigid_bodies PUBLIC solvo_geometry solvo_sph Eigen3::Eigen)
