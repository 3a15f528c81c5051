# The Python package `neuroevo` (docs/python.md): python/neuroevo/*.py and the extension module _core, assembled in
# ${CMAKE_BINARY_DIR}/python/neuroevo so that `PYTHONPATH=build/python /usr/bin/python3 -c "import neuroevo"` works
# without pip. Built for the Python that NEUROEVO_PYTHON found (/usr/bin/python3 by default).
pybind11_add_module(neuroevo_python_module MODULE NO_EXTRAS src/module.cpp)
set_target_properties(neuroevo_python_module PROPERTIES
  OUTPUT_NAME _core
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python/neuroevo
  BUILD_RPATH "$<TARGET_FILE_DIR:neuroevo_framework>")
target_compile_definitions(neuroevo_python_module PRIVATE
  NEUROEVO_PYTHON_PLUGIN="$<TARGET_FILE:neuroevo_python_tasks>")
target_link_libraries(neuroevo_python_module PRIVATE neuroevo_cli neuroevo::framework neuroevo_warnings fmt::fmt
                                                     spdlog::spdlog)
neuroevo_link_builtins(neuroevo_python_module)
add_dependencies(neuroevo_python_module neuroevo neuroevo_python_tasks)

file(GLOB_RECURSE package_sources CONFIGURE_DEPENDS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}/neuroevo
     ${CMAKE_CURRENT_SOURCE_DIR}/neuroevo/*.py)
foreach(name IN LISTS package_sources)
  configure_file(${CMAKE_CURRENT_SOURCE_DIR}/neuroevo/${name} ${CMAKE_BINARY_DIR}/python/neuroevo/${name} COPYONLY)
endforeach()
file(GENERATE OUTPUT ${CMAKE_BINARY_DIR}/python/neuroevo/_paths.py CONTENT
  "# Written by python/CMakeLists.txt: the build's own executable, which studies start their runs as.\nEXECUTABLE = \"$<TARGET_FILE:neuroevo>\"\n")
