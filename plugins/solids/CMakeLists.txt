# The scene's `solids:`: sampled at setup by the Solids plugin, which the scene loader makes
# (it is not chosen by name, so it is a library rather than a registered plugin).
add_library(solvo_solids STATIC solids.cpp)
target_include_directories(solvo_solids PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(solvo_solids PUBLIC solvo_geometry solvo_sph)
solvo_target_settings(solvo_solids)
