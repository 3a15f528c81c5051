find_package(benchmark REQUIRED)

add_executable(bench_acrobot bench_acrobot.cpp)
target_link_libraries(bench_acrobot PRIVATE neuroevo::framework benchmark::benchmark neuroevo_warnings)
neuroevo_link_builtins(bench_acrobot)

add_executable(bench_evaluator bench_evaluator.cpp)
target_link_libraries(bench_evaluator PRIVATE neuroevo::framework benchmark::benchmark neuroevo_warnings)
neuroevo_link_builtins(bench_evaluator)
