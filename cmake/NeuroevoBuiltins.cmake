# Built-in tasks and algorithms are OBJECT libraries: their objects (and so their self-registering static objects)
# are linked whole into every executable that needs the registry, so the linker never drops a registrar.
set_property(GLOBAL PROPERTY NEUROEVO_BUILTINS "")

function(neuroevo_add_builtin name)
  cmake_parse_arguments(ARG "" "" "SOURCES" ${ARGN})
  add_library(${name} OBJECT ${ARG_SOURCES})
  target_link_libraries(${name} PUBLIC neuroevo::framework fmt::fmt PRIVATE neuroevo_warnings)
  target_include_directories(${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  set_property(GLOBAL APPEND PROPERTY NEUROEVO_BUILTINS ${name})
endfunction()

# Links every built-in plug-in into `target`. Call after all builtins are declared.
function(neuroevo_link_builtins target)
  get_property(builtins GLOBAL PROPERTY NEUROEVO_BUILTINS)
  foreach(b IN LISTS builtins)
    target_link_libraries(${target} PRIVATE ${b})
  endforeach()
endfunction()
