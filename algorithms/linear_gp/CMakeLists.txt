# Linear GP programs (the symbionts' representation, docs/design.md §4): a static library any algorithm can use.
add_library(neuroevo_linear_gp STATIC program.cpp)
add_library(neuroevo::linear_gp ALIAS neuroevo_linear_gp)
neuroevo_module_includes(neuroevo_linear_gp)
target_link_libraries(neuroevo_linear_gp PUBLIC neuroevo::framework PRIVATE neuroevo_warnings fmt::fmt)
