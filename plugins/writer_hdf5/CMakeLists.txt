# Serial HDF5 (libhdf5-dev); find_package(HDF5) with the C language enabled finds it even
# though libvtk9-dev also installs the MPI build. VTK's IOXML does not link HDF5, so only
# this one is in the link.
find_package(HDF5 REQUIRED COMPONENTS C)
solvo_add_plugin(writer_hdf5 SOURCES writer_hdf5.cpp xdmf.cpp REGISTERS hdf5)
target_include_directories(writer_hdf5 PRIVATE ${HDF5_INCLUDE_DIRS})
target_compile_definitions(writer_hdf5 PRIVATE ${HDF5_DEFINITIONS})
target_link_libraries(writer_hdf5 PUBLIC ${HDF5_C_LIBRARIES})
