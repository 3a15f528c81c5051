# libFuzzer targets for every loader of user input (tests/fuzz/README.md). Built by the `fuzz` preset with clang,
# AddressSanitizer and UBSan; scripts/fuzz.sh builds and runs them.
foreach(target config checkpoint champion action_file runs_csv)
  add_executable(fuzz_${target} fuzz_${target}.cpp)
  target_link_libraries(fuzz_${target} PRIVATE neuroevo::framework)
  neuroevo_link_builtins(fuzz_${target})
  target_compile_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  set_target_properties(fuzz_${target} PROPERTIES BUILD_RPATH "$<TARGET_FILE_DIR:neuroevo_framework>")
endforeach()
