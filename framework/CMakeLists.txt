# The framework library: the SDK a plug-in builds against (public headers in include/neuroevo) and the runtime the
# executable, the built-in plug-ins and run-time plug-ins share. It is a shared library so that the registry is one
# object for the executable and every plug-in loaded at run time.
add_library(neuroevo_framework SHARED
  src/config.cpp
  src/evaluator.cpp
  src/io.cpp
  src/params.cpp
  src/plugin.cpp
  src/point_population.cpp
  src/policy.cpp
  src/progress.cpp
  src/random.cpp
  src/registry.cpp
  src/runner.cpp
  src/task.cpp
  src/trajectory.cpp
)
add_library(neuroevo::framework ALIAS neuroevo_framework)
set_target_properties(neuroevo_framework PROPERTIES OUTPUT_NAME neuroevo VERSION ${PROJECT_VERSION} SOVERSION 0)
target_include_directories(neuroevo_framework PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(neuroevo_framework
  PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json
  PRIVATE neuroevo_warnings TBB::tbb yaml-cpp fmt::fmt ${CMAKE_DL_LIBS})
