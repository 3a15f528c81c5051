find_package(benchmark REQUIRED)

add_executable(bench_acrobot bench_acrobot.cpp)
target_link_libraries(bench_acrobot PRIVATE neuroevo::framework benchmark::benchmark neuroevo_warnings)
neuroevo_link_builtins(bench_acrobot)

add_executable(bench_evaluator bench_evaluator.cpp)
target_link_libraries(bench_evaluator PRIVATE neuroevo::framework benchmark::benchmark neuroevo_warnings)
neuroevo_link_builtins(bench_evaluator)

add_executable(bench_programs bench_programs.cpp)
target_link_libraries(bench_programs PRIVATE neuroevo::framework benchmark::benchmark neuroevo_warnings)
neuroevo_link_builtins(bench_programs)

add_executable(bench_generations bench_generations.cpp)
target_link_libraries(bench_generations PRIVATE neuroevo::framework benchmark::benchmark neuroevo_warnings)
target_compile_definitions(bench_generations PRIVATE NEUROEVO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
neuroevo_link_builtins(bench_generations)

add_executable(bench_plugins bench_plugins.cpp)
target_link_libraries(bench_plugins PRIVATE neuroevo::framework benchmark::benchmark neuroevo_warnings)
target_include_directories(bench_plugins PRIVATE ${PROJECT_SOURCE_DIR}/plugins/truck_reversal)
target_compile_definitions(bench_plugins PRIVATE NEUROEVO_PLUGIN_DIR="${CMAKE_BINARY_DIR}/plugins")
add_dependencies(bench_plugins truck_reversal pinball)
neuroevo_link_builtins(bench_plugins)

add_executable(bench_double_pole bench_double_pole.cpp)
target_link_libraries(bench_double_pole PRIVATE neuroevo::framework benchmark::benchmark neuroevo_warnings)
neuroevo_link_builtins(bench_double_pole)
