include(GoogleTest)
find_package(GTest REQUIRED)

# Plug-in fixtures: built exactly as an outside plug-in (a MODULE library against the SDK target only).
# (plugins/line_walk is the example plug-in the tests load; it is built by plugins/CMakeLists.txt.)
add_library(bad_abi_plugin MODULE plugin_fixture/bad_abi.cpp)
target_link_libraries(bad_abi_plugin PRIVATE neuroevo::framework neuroevo_warnings)
add_library(not_a_plugin MODULE plugin_fixture/not_a_plugin.cpp)
target_link_libraries(not_a_plugin PRIVATE neuroevo_warnings)
set_target_properties(bad_abi_plugin not_a_plugin PROPERTIES
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/test-plugins PREFIX "")

add_library(neuroevo_test_support STATIC support/cli.cpp support/registry.cpp)
target_include_directories(neuroevo_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(neuroevo_test_support PUBLIC neuroevo::framework neuroevo::host neuroevo::builtins GTest::gtest
                                            PRIVATE neuroevo_warnings)
target_compile_definitions(neuroevo_test_support PUBLIC
  NEUROEVO_BIN="$<TARGET_FILE:neuroevo>"
  NEUROEVO_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  NEUROEVO_PLUGIN_DIR="${CMAKE_BINARY_DIR}/plugins"
  NEUROEVO_TEST_PLUGIN_DIR="${CMAKE_BINARY_DIR}/test-plugins")
add_dependencies(neuroevo_test_support neuroevo line_walk truck_reversal pinball bad_abi_plugin not_a_plugin)

# One small executable per component (pagmo2 style); each links the built-in plug-ins so the registry is complete.
function(neuroevo_test name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE neuroevo_test_support neuroevo::framework GTest::gtest_main neuroevo_warnings
                                        TBB::tbb yaml-cpp fmt::fmt)
  neuroevo_link_builtins(${name})
  # 600 s: the sanitizer build (debug preset) runs the long runner tests in minutes, release in seconds.
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

neuroevo_test(test_random)
neuroevo_test(test_vmath)
neuroevo_test(test_params_config)
neuroevo_test(test_acrobot)
neuroevo_test(test_evaluator)
neuroevo_test(test_random_search)
neuroevo_test(test_conformance)
neuroevo_test(test_cli)
neuroevo_test(test_runner)
neuroevo_test(test_plugin)
neuroevo_test(test_linear_gp)
neuroevo_test(test_sbb)
neuroevo_test(test_neat_genome)
neuroevo_test(test_neat)
neuroevo_test(test_glibc_sincos)
target_include_directories(test_glibc_sincos PRIVATE ${PROJECT_SOURCE_DIR}/tasks)
neuroevo_test(test_neat_setup)
neuroevo_test(test_settings)
neuroevo_test(test_discretize)
neuroevo_test(test_plan)
neuroevo_test(test_algorithm_state)
neuroevo_test(test_golden)
neuroevo_test(test_study)
neuroevo_test(test_code_family)
neuroevo_test(test_champion)
neuroevo_test(test_islands)
neuroevo_test(test_truck)
target_include_directories(test_truck PRIVATE ${PROJECT_SOURCE_DIR}/plugins/truck_reversal)
neuroevo_test(test_pinball)
target_include_directories(test_pinball PRIVATE ${PROJECT_SOURCE_DIR}/plugins/pinball)
neuroevo_test(test_cluster)
# Runs and studies over MPI ranks, through mpirun: only in a build with MPI (NEUROEVO_MPI).
if(NEUROEVO_HAVE_MPI)
  neuroevo_test(test_mpi)
  add_test(NAME Slurm.ScriptRunsAStudyOverRanksOutsideSlurm
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/slurm_script.sh $<TARGET_FILE:neuroevo> ${PROJECT_SOURCE_DIR})
  set_tests_properties(Slurm.ScriptRunsAStudyOverRanksOutsideSlurm PROPERTIES TIMEOUT 300)
endif()

# The Python tests, found by unittest's discovery in tests/python: neuroevo.analysis (the study statistics, the
# analysis step, a run's pictures; from the source tree, on Debian's Python with scipy) and, in a build with the
# Python package, the package and the Python-task bridge.
if(NEUROEVO_HAVE_PYTHON)
  set(python_tests "test_*.py")
else()
  set(python_tests "test_study*.py")
endif()
add_test(NAME Python.Tests COMMAND ${CMAKE_COMMAND} -E env
                                   "PYTHONPATH=${CMAKE_BINARY_DIR}/python:${CMAKE_CURRENT_SOURCE_DIR}/python"
                                   "NEUROEVO_EXECUTABLE=$<TARGET_FILE:neuroevo>"
                                   /usr/bin/python3 -m unittest discover -v -s ${CMAKE_CURRENT_SOURCE_DIR}/python
                                   -p ${python_tests})
set_tests_properties(Python.Tests PROPERTIES TIMEOUT 600)
# Under the sanitizers a whole quick run takes minutes: there the golden test compares the first generations only.
if(CMAKE_CXX_FLAGS MATCHES "-fsanitize")
  target_compile_definitions(test_golden PRIVATE NEUROEVO_SANITIZED=1)
endif()


# The SDK as an outside plug-in author gets it: install it, build every plug-in under plugins/ out of tree against the
# installed package, and load the result into the installed neuroevo.
add_test(NAME Sdk.OutOfTreePluginBuildsAndLoads
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/sdk_out_of_tree.sh ${CMAKE_BINARY_DIR} ${PROJECT_SOURCE_DIR}/plugins/line_walk
                 ${PROJECT_SOURCE_DIR}/plugins/truck_reversal ${PROJECT_SOURCE_DIR}/plugins/pinball)
set_tests_properties(Sdk.OutOfTreePluginBuildsAndLoads PROPERTIES TIMEOUT 300)
