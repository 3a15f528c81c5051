# The subcommands as a library: the executable and the Python package (python/) share them.
add_library(neuroevo_cli STATIC commands.cpp progress.cpp study.cpp)
target_include_directories(neuroevo_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(neuroevo_cli PRIVATE NEUROEVO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(neuroevo_cli PUBLIC neuroevo::framework neuroevo::host PRIVATE neuroevo_warnings fmt::fmt
                                                                                 spdlog::spdlog)
add_executable(neuroevo main.cpp)
install(TARGETS neuroevo RUNTIME DESTINATION bin)
target_link_libraries(neuroevo PRIVATE neuroevo_cli neuroevo::framework neuroevo_warnings CLI11::CLI11 fmt::fmt
                                       spdlog::spdlog)
neuroevo_link_builtins(neuroevo)
set_target_properties(neuroevo PROPERTIES BUILD_RPATH "$<TARGET_FILE_DIR:neuroevo_framework>"
                                          INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
# The analysis step and the run pictures: the scripts, the pure-Python part of the package they use
# (neuroevo.analysis, which needs no compiled module) and the built-in tasks' picture scripts.
install(PROGRAMS ${PROJECT_SOURCE_DIR}/scripts/study_analyze.py ${PROJECT_SOURCE_DIR}/scripts/plot_run.py
        DESTINATION ${CMAKE_INSTALL_DATADIR}/neuroevo)
install(FILES ${PROJECT_SOURCE_DIR}/python/neuroevo/__init__.py DESTINATION ${CMAKE_INSTALL_DATADIR}/neuroevo/python/neuroevo)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/python/neuroevo/analysis DESTINATION ${CMAKE_INSTALL_DATADIR}/neuroevo/python/neuroevo
        FILES_MATCHING PATTERN "*.py")
install(DIRECTORY ${PROJECT_SOURCE_DIR}/scripts/pictures DESTINATION ${CMAKE_INSTALL_DATADIR}/neuroevo
        FILES_MATCHING PATTERN "*.py")
