solvo_add_backend_test(test_gravity_box SOURCES test_gravity_box.cpp LIBS solvo_plugins)
solvo_add_backend_test(test_wcsph SOURCES test_wcsph.cpp LIBS solvo_plugins solvo_sph)
target_include_directories(test_wcsph PRIVATE ${CMAKE_SOURCE_DIR}/plugins/surface_tension_akinci
  ${CMAKE_SOURCE_DIR}/plugins/fluid_wcsph)
solvo_add_test(test_sph_kernels SOURCES test_sph_kernels.cpp LIBS solvo_sph)
solvo_add_backend_test(test_dissolution SOURCES test_dissolution.cpp
  LIBS solvo_plugins solvo_sph solvo_geometry solvo_solids)
target_include_directories(test_dissolution PRIVATE ${CMAKE_SOURCE_DIR}/plugins/dissolution
  ${CMAKE_SOURCE_DIR}/plugins/fluid_wcsph)
if(TARGET rigid_bodies)
  solvo_add_backend_test(test_rigid_bodies SOURCES test_rigid_bodies.cpp
    LIBS solvo_plugins solvo_geometry solvo_solids)
  solvo_add_backend_test(test_solid_boundaries SOURCES test_solid_boundaries.cpp
    LIBS solvo_plugins solvo_geometry solvo_solids)
endif()

# Every plugin's short scene on each backend against the one-thread reference (the scenes
# are loaded as `solvo run` loads them: the test needs the app's scene loader).
if(SOLVO_BUILD_APPS AND TARGET rigid_bodies)
  solvo_add_backend_test(test_plugin_scenes SOURCES test_plugin_scenes.cpp LIBS solvo_app)
  target_compile_definitions(test_plugin_scenes PRIVATE
    SOLVO_TEST_SCENES="${CMAKE_CURRENT_SOURCE_DIR}/scenes")
endif()
if(TARGET bubbles)
  solvo_add_backend_test(test_bubbles SOURCES test_bubbles.cpp LIBS solvo_plugins solvo_sph)
endif()
solvo_add_backend_test(test_melting SOURCES test_melting.cpp
  LIBS solvo_plugins solvo_sph)
target_include_directories(test_melting PRIVATE ${CMAKE_SOURCE_DIR}/plugins/melting)
# Strata: a solid's layers set each particle's E0 (dissolution's setup, through the scene
# loader); bad layers as scene errors (test_strata).
if(SOLVO_BUILD_APPS)
  solvo_add_backend_test(test_strata SOURCES test_strata.cpp LIBS solvo_app solvo_sph)
endif()
# sediment: settling, mass balance, density sums, deposition (scenes loaded as `solvo run` does).
if(SOLVO_BUILD_APPS AND TARGET sediment)
  solvo_add_backend_test(test_sediment SOURCES test_sediment.cpp LIBS solvo_app)
  target_compile_definitions(test_sediment PRIVATE
    SOLVO_TEST_SCENES="${CMAKE_CURRENT_SOURCE_DIR}/scenes")
endif()
solvo_add_backend_test(test_dfsph SOURCES test_dfsph.cpp LIBS solvo_plugins solvo_sph)
