# Test shapes that are not ours to commit: the Stanford bunny comes from Debian's
# libcgal-demo package (scripts/install-deps.sh installs it) and is extracted into the build
# tree as data/meshes/bunny00.off.
set(SOLVO_CGAL_DEMO_DATA /usr/share/doc/libcgal-demo/data.tar.gz CACHE FILEPATH
  "CGAL's demo data archive (package libcgal-demo), source of the Stanford bunny")
set(SOLVO_BUNNY ${CMAKE_BINARY_DIR}/data/meshes/bunny00.off)
if(EXISTS ${SOLVO_CGAL_DEMO_DATA})
  add_custom_command(OUTPUT ${SOLVO_BUNNY}
    COMMAND ${CMAKE_COMMAND} -E tar xzf ${SOLVO_CGAL_DEMO_DATA} data/meshes/bunny00.off
    WORKING_DIRECTORY ${CMAKE_BINARY_DIR}
    DEPENDS ${SOLVO_CGAL_DEMO_DATA}
    COMMENT "Extracting the Stanford bunny from libcgal-demo")
  add_custom_target(solvo_test_meshes ALL DEPENDS ${SOLVO_BUNNY})
  set(SOLVO_HAVE_BUNNY ON PARENT_SCOPE)
else()
  message(WARNING "${SOLVO_CGAL_DEMO_DATA} not found (install libcgal-demo): tests on the "
                  "Stanford bunny are left out")
  set(SOLVO_HAVE_BUNNY OFF PARENT_SCOPE)
endif()
set(SOLVO_BUNNY ${SOLVO_BUNNY} PARENT_SCOPE)
