solvo_add_plugin(gravity_box SOURCES gravity_box.cpp KERNELS gravity_box.kernels.inl)
