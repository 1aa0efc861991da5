cmake_minimum_required(VERSION 3.25)
project(evocpg VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
include(GNUInstallDirs)

# The version a build announces and a package carries: the release and the source revision, so
# that hosts running the same build (or the same .deb) agree, and two builds never pass for one.
find_package(Git QUIET)
set(EVOCPG_SOURCE_REVISION "")
if(GIT_FOUND)
  execute_process(COMMAND ${GIT_EXECUTABLE} -C ${PROJECT_SOURCE_DIR} rev-parse --short=12 HEAD
                  OUTPUT_VARIABLE EVOCPG_SOURCE_REVISION OUTPUT_STRIP_TRAILING_WHITESPACE
                  RESULT_VARIABLE git_status ERROR_QUIET)
  if(NOT git_status EQUAL 0)
    set(EVOCPG_SOURCE_REVISION "")
  endif()
endif()
if(EVOCPG_SOURCE_REVISION)
  set(EVOCPG_PACKAGE_VERSION "${PROJECT_VERSION}+git${EVOCPG_SOURCE_REVISION}")
else()
  set(EVOCPG_PACKAGE_VERSION "${PROJECT_VERSION}")
endif()
# Where the Debian package installs (cmake/package.cmake); its libraries look there for the
# robot model and configs when the program using them is not evocpg itself.
set(EVOCPG_PACKAGE_PREFIX /usr)
# evocpg's modules (opened with dlopen when first needed), below the build tree as installed.
set(EVOCPG_MODULE_SUBDIR ${CMAKE_INSTALL_LIBDIR}/evocpg)

# Headers are included by their path in the repository ("core/config/config.hpp"), from the
# source tree when building and from include/evocpg when installed.
set(EVOCPG_INCLUDE_ROOT $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
                        $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/evocpg>)

# Every project target links this to get the warning policy; third-party headers are
# included as SYSTEM by their imported targets, so they do not trip -Werror.
add_library(evocpg_warnings INTERFACE)
set_target_properties(evocpg_warnings PROPERTIES EXPORT_NAME warnings)
target_compile_options(evocpg_warnings INTERFACE -Wall -Wextra -Wpedantic -Werror)

# Bit-identical results across processes and machines need IEEE arithmetic without
# contraction into FMA (whose use would depend on the target CPU).
add_library(evocpg_fp INTERFACE)
set_target_properties(evocpg_fp PROPERTIES EXPORT_NAME fp)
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
find_package(Pagmo 2.18 REQUIRED)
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
add_subdirectory(run)
add_subdirectory(experiments)
include(cmake/evocpg_link_graph.cmake)
evocpg_write_link_graph("${PROJECT_BINARY_DIR}/evocpg_link_graph.txt")
include(cmake/install.cmake)
include(cmake/package.cmake)
if(EVOCPG_EXAMPLES)
  add_subdirectory(examples/sphere_objective)
  add_subdirectory(examples/one_plus_lambda_es)
endif()
if(BUILD_TESTING)
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(EVOCPG_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
