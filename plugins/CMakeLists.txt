# One folder per plugin; each calls solvo_add_plugin().
add_subdirectory(gravity_box)
