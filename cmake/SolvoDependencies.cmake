# solvo_header_only_dependency(<target> <dir variable> <header> <find_package args>...)
#
# Header-only dependencies come from Debian's packages (find_package). On a machine with
# only a compiler (the GPU machine), -D<dir variable>=<folder holding <header>> stands in
# for the package and makes <target> an interface target over that folder.
function(solvo_header_only_dependency target dir_var header)
  set(${dir_var} "" CACHE PATH "Folder with ${header}, if its package is not installed")
  if(${dir_var})
    add_library(${target} INTERFACE IMPORTED GLOBAL)
    target_include_directories(${target} INTERFACE ${${dir_var}})
  else()
    find_package(${ARGN} REQUIRED)
  endif()
endfunction()
