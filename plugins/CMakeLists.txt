# Plug-ins built exactly as an outside user builds them: each folder's CMakeLists.txt also works on its own against
# the installed SDK (find_package(neuroevo)); here they build in-tree against the same target.
add_subdirectory(line_walk)
add_subdirectory(truck_reversal)
add_subdirectory(pinball)
if(NEUROEVO_HAVE_PYTHON)
  add_subdirectory(python)
endif()
