# One folder per plugin; each calls solvo_add_plugin().
add_subdirectory(sph)
add_subdirectory(gravity_box)
add_subdirectory(fluid_wcsph)
add_subdirectory(boundary_akinci)
if(SOLVO_WITH_IO)
  add_subdirectory(writer_hdf5)
  add_subdirectory(writer_vtk)
endif()
