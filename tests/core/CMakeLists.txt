solvo_add_backend_test(test_core_backend
  SOURCES test_primitives.cpp test_particle_set.cpp test_neighbour_grid.cpp
    test_connected_components.cpp
  KERNELS test.kernels.inl)
target_include_directories(test_core_backend PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
solvo_add_test(test_core_host SOURCES test_parameters.cpp test_registry.cpp test_simulation.cpp)
target_link_libraries(test_core_host PRIVATE solvo_plugins)
