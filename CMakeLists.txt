cmake_minimum_required(VERSION 3.25)
project(neuroevo VERSION 0.2.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(NEUROEVO_WERROR "Treat compiler warnings as errors" ON)
option(NEUROEVO_BUILD_TESTS "Build the test suite" ON)
option(NEUROEVO_BUILD_BENCHMARKS "Build the benchmarks" ON)
option(NEUROEVO_BUILD_FUZZERS "Build the libFuzzer targets (clang; preset fuzz)" OFF)
# MPI (docs/cluster.md): AUTO uses it when CMake finds it, ON requires it, OFF never uses it. Without MPI everything
# builds and runs as one process.
set(NEUROEVO_MPI "AUTO" CACHE STRING "Build with MPI: AUTO, ON or OFF")
set_property(CACHE NEUROEVO_MPI PROPERTY STRINGS AUTO ON OFF)

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(xsimd 8 REQUIRED)  # the lockstep kernels' vector type (framework/include/neuroevo/simd.hpp)
# Debian's xsimd target names the header-only xtl as a link library although xsimd works without it.
set_property(TARGET xsimd PROPERTY INTERFACE_LINK_LIBRARIES "")
find_package(TBB REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(spdlog REQUIRED)  # diagnostics on stderr
if(NEUROEVO_MPI STREQUAL "ON")
  find_package(MPI REQUIRED COMPONENTS CXX)
elseif(NEUROEVO_MPI STREQUAL "AUTO")
  find_package(MPI QUIET COMPONENTS CXX)
elseif(NOT NEUROEVO_MPI STREQUAL "OFF")
  message(FATAL_ERROR "NEUROEVO_MPI must be AUTO, ON or OFF (got '${NEUROEVO_MPI}')")
endif()
set(NEUROEVO_HAVE_MPI ${MPI_CXX_FOUND})
if(NEUROEVO_HAVE_MPI)
  message(STATUS "neuroevo: MPI ${MPI_CXX_VERSION} found: mpirun runs studies and runs over ranks")
else()
  set(NEUROEVO_HAVE_MPI OFF)
  message(STATUS "neuroevo: built without MPI (one process)")
endif()

# Warnings for our own code. Floating-point contraction is off everywhere so that a scalar and a vectorised path
# (and any two compilers' schedules) give bit-identical results (SPEC §8).
add_library(neuroevo_warnings INTERFACE)
target_compile_options(neuroevo_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                                                   -Wno-sign-conversion -ffp-contract=off)
# GCC 12 reports false -Wrestrict positives inside libstdc++ for `"literal" + std::string` (GCC PR 105329).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(neuroevo_warnings INTERFACE -Wno-restrict)
endif()
if(NEUROEVO_WERROR)
  target_compile_options(neuroevo_warnings INTERFACE -Werror)
endif()

# Instruction set of the vector kernels (docs/performance.md). "native" builds for this machine's widest registers
# (AVX-512 or AVX2 where present); "" leaves the compiler's default (SSE2 on x86-64). Results are the same bits
# either way: the kernels use only correctly rounded IEEE operations and never fuse a multiply-add.
set(NEUROEVO_ARCH "native" CACHE STRING "Value for -march= (empty: the compiler's default)")
if(NEUROEVO_ARCH)
  add_compile_options(-march=${NEUROEVO_ARCH})
endif()

include(GNUInstallDirs)
include(cmake/NeuroevoBuiltins.cmake)

add_subdirectory(framework)
add_subdirectory(algorithms)
add_subdirectory(tasks)
neuroevo_generate_builtins()
add_subdirectory(apps)
add_subdirectory(plugins)

if(NEUROEVO_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(NEUROEVO_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
if(NEUROEVO_BUILD_FUZZERS)
  add_subdirectory(tests/fuzz)
endif()
