find_package(VTK 9 REQUIRED COMPONENTS CommonCore CommonDataModel CommonMisc IOCore IOXML)
solvo_add_plugin(writer_vtk SOURCES writer_vtk.cpp REGISTERS vtk)
target_link_libraries(writer_vtk PUBLIC VTK::CommonCore VTK::CommonDataModel VTK::CommonMisc VTK::IOCore
  VTK::IOXML)
