include(GoogleTest)

# evocpg_add_test(NAME SOURCES... LIBS... [LABEL label] [TIMEOUT seconds] [THREADED]
#                 [HEAVY gtest-patterns...]) — one GoogleTest binary, each TEST a ctest case
# carrying the label (unit, integration or slow). THREADED marks tests of code that shares
# data between threads (the local evaluator's pool, the DDS master and worker): in a
# ThreadSanitizer build (EVOCPG_SANITIZE=thread) they are labelled `tsan` instead, and that
# build runs only them. HEAVY names the tests (GoogleTest filter patterns: Suite.Name,
# Suite.*) labelled `heavy` instead: whole optimisation runs or experiments, up to a few
# minutes in a Release build and up to a quarter of an hour under AddressSanitizer, which
# CI runs in the Release tree only (README, Tests). One label per test: GoogleTest discovery
# of CMake 3.25 flattens a list of labels.
# Every test's scratch files go below this build tree's own temporary directory, so that the
# suites of two build trees on one machine never share (or remove) each other's files.
set(EVOCPG_TEST_TMPDIR "${PROJECT_BINARY_DIR}/test-tmp")
file(MAKE_DIRECTORY "${EVOCPG_TEST_TMPDIR}")
function(evocpg_add_test name)
  cmake_parse_arguments(T "THREADED" "LABEL;TIMEOUT" "SOURCES;LIBS;HEAVY" ${ARGN})
  if(NOT T_LABEL)
    set(T_LABEL unit)
  endif()
  if(T_THREADED AND EVOCPG_SANITIZE STREQUAL "thread")
    set(T_LABEL tsan)
  endif()
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest_main GTest::gmock evocpg_warnings evocpg_fp)
  target_compile_definitions(${name} PRIVATE EVOCPG_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                             EVOCPG_BINARY_DIR="${PROJECT_BINARY_DIR}")
  set(properties ENVIRONMENT "TMPDIR=${EVOCPG_TEST_TMPDIR}")
  if(T_TIMEOUT)
    list(APPEND properties TIMEOUT ${T_TIMEOUT})
  endif()
  if(NOT T_HEAVY)
    gtest_discover_tests(${name} PROPERTIES LABELS ${T_LABEL} ${properties} DISCOVERY_TIMEOUT 60)
    return()
  endif()
  list(JOIN T_HEAVY ":" heavy)
  gtest_discover_tests(${name} TEST_FILTER "-${heavy}"
                       PROPERTIES LABELS ${T_LABEL} ${properties} DISCOVERY_TIMEOUT 60)
  gtest_discover_tests(${name} TEST_FILTER "${heavy}"
                       PROPERTIES LABELS heavy ${properties} DISCOVERY_TIMEOUT 60)
endfunction()

# The tests of each source folder in the folder of the same path (core/ has one per library);
# install/ and layering/ test the whole, fuzz/ holds the libFuzzer harnesses.
add_subdirectory(core)
add_subdirectory(cpg)
add_subdirectory(qea)
add_subdirectory(optimizers)
add_subdirectory(sim)
add_subdirectory(objectives)
add_subdirectory(run)
add_subdirectory(experiments)
add_subdirectory(install)
add_subdirectory(layering)
if(EVOCPG_EXAMPLES)
  add_subdirectory(examples)
endif()
if(EVOCPG_FUZZ)
  add_subdirectory(fuzz)
endif()
