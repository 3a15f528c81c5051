# The framework library: the SDK a plug-in builds against (public headers in include/neuroevo, installed) and the
# runtime the executable, the built-in plug-ins and run-time plug-ins share. It is a shared library so that a plug-in
# loaded at run time and the host use one copy of the framework's code.
add_library(neuroevo_framework SHARED
  src/champion.cpp
  src/evaluator.cpp
  src/params.cpp
  src/point_population.cpp
  src/policy.cpp
  src/random.cpp
  src/registry.cpp
  src/task.cpp
  src/trajectory.cpp
)
add_library(neuroevo::framework ALIAS neuroevo_framework)
set_target_properties(neuroevo_framework PROPERTIES OUTPUT_NAME neuroevo EXPORT_NAME framework
                                                    VERSION ${PROJECT_VERSION} SOVERSION 0)
target_include_directories(neuroevo_framework PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(neuroevo_framework
  PUBLIC Eigen3::Eigen xsimd nlohmann_json::nlohmann_json
  PRIVATE neuroevo_warnings TBB::tbb yaml-cpp fmt::fmt spdlog::spdlog ${CMAKE_DL_LIBS})
# Everything built against the SDK, plug-ins included, compiles without floating-point contraction, so that a
# plug-in using neuroevo/simd.hpp and vmath.hpp gets the same bits on its scalar and vector paths.
target_compile_options(neuroevo_framework PUBLIC -ffp-contract=off)

# The host side: configs, the experiment runner, file helpers, the discretization adapter. Used by the executable,
# the tests and the benchmarks; not part of the SDK (its headers are not installed).
add_library(neuroevo_host STATIC
  host/src/action_file.cpp
  host/src/cluster.cpp
  host/src/config.cpp
  host/src/discretize.cpp
  host/src/io.cpp
  host/src/islands.cpp
  host/src/runner.cpp
  host/src/study.cpp
)
add_library(neuroevo::host ALIAS neuroevo_host)
target_include_directories(neuroevo_host PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/host/include)
target_link_libraries(neuroevo_host PUBLIC neuroevo::framework PRIVATE neuroevo_warnings yaml-cpp fmt::fmt
                                                                       spdlog::spdlog)
# A built-in task's picture scripts (pictures.json) are found here when neuroevo is not installed.
target_compile_definitions(neuroevo_host PRIVATE NEUROEVO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# The Cluster's transport: MPI when the build has it, else the one-process stand-in.
if(NEUROEVO_HAVE_MPI)
  target_sources(neuroevo_host PRIVATE host/src/mpi_cluster.cpp)
  target_link_libraries(neuroevo_host PRIVATE MPI::MPI_CXX)
else()
  target_sources(neuroevo_host PRIVATE host/src/no_cluster.cpp)
endif()

# The SDK as an installed CMake package: find_package(neuroevo) gives neuroevo::framework (plugins/README.md).
include(CMakePackageConfigHelpers)
install(TARGETS neuroevo_framework EXPORT neuroevoTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY include/neuroevo DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT neuroevoTargets NAMESPACE neuroevo:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/neuroevo)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/neuroevoConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/neuroevoConfig.cmake INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/neuroevo)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/neuroevoConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/neuroevoConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/neuroevoConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/neuroevo)
