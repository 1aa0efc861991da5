cmake_minimum_required(VERSION 3.25)
project(evocpg VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

# Every project target links this to get the warning policy; third-party headers are
# included as SYSTEM by their imported targets, so they do not trip -Werror.
add_library(evocpg_warnings INTERFACE)
target_compile_options(evocpg_warnings INTERFACE -Wall -Wextra -Wpedantic -Werror)

# Bit-identical results across processes and machines need IEEE arithmetic without
# contraction into FMA (whose use would depend on the target CPU).
add_library(evocpg_fp INTERFACE)
target_compile_options(evocpg_fp INTERFACE -ffp-contract=off -fno-fast-math)

# Checking builds (scripts/test --sanitize, --tsan): every target, tests included, is built
# with the sanitizers, so a finding anywhere stops the process that made it. Undefined
# behaviour is not recovered from, or it would only be logged and the test would pass.
set(EVOCPG_SANITIZE "" CACHE STRING "Sanitizers to build with: empty, address,undefined or thread")
option(EVOCPG_FUZZ "Build the libFuzzer harnesses of tests/fuzz (needs clang)" OFF)
# Benchmarks assert nothing; the checking builds leave them out to build faster.
option(EVOCPG_BENCHMARKS "Build the benchmarks" ON)
# examples/: programs built on evocpg's libraries as a user builds them (and their tests).
option(EVOCPG_EXAMPLES "Build the examples" ON)
if(EVOCPG_SANITIZE)
  add_compile_options(-fsanitize=${EVOCPG_SANITIZE} -fno-sanitize-recover=all
                      -fno-omit-frame-pointer -gline-tables-only)
  add_link_options(-fsanitize=${EVOCPG_SANITIZE})
endif()
if(EVOCPG_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "EVOCPG_FUZZ needs clang (libFuzzer): configure with CMAKE_CXX_COMPILER=clang++")
  endif()
endif()
# evocpg_fuzz_coverage(SOURCES...): coverage feedback for the fuzz harnesses in the readers they
# fuzz (config, run store, URDF, knapsack instance, optimiser state), in a fuzz build only. The
# numerics (CPG, physics) stay uninstrumented, so the sanitizer suite built in the same tree
# runs at ASan speed rather than an order of magnitude slower.
function(evocpg_fuzz_coverage)
  if(EVOCPG_FUZZ)
    set_source_files_properties(${ARGN} PROPERTIES COMPILE_OPTIONS -fsanitize=fuzzer-no-link)
  endif()
endfunction()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(spdlog REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)
find_package(NLopt 2.7 REQUIRED)
find_package(SQLite3 REQUIRED)
find_package(PkgConfig REQUIRED)
find_package(benchmark QUIET)

include(CTest)

add_subdirectory(core)
add_subdirectory(cpg)
add_subdirectory(sim)
add_subdirectory(objectives)
add_subdirectory(qea)
add_subdirectory(optimizers)
add_subdirectory(experiments)
if(EVOCPG_EXAMPLES)
  add_subdirectory(examples/sphere_objective)
endif()
if(BUILD_TESTING)
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(EVOCPG_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
