# libFuzzer harnesses (EVOCPG_FUZZ builds, clang). Each has a seed corpus of small real
# inputs in <harness>/corpus/; every crash found is added there as a regression input.
#
# Two ctest cases per harness:
#   fuzz_<harness>_corpus  (unit)  runs every committed input once;
#   fuzz_<harness>         (fuzz)  fuzzes for 60 s from the committed corpus, failing on a
#                                  crash, a hang or an abort; new inputs go to the build tree
#                                  (the committed corpus is only read), a crashing input to
#                                  build/.../fuzz/<harness>/crash-*.
set(EVOCPG_FUZZ_SECONDS 60 CACHE STRING "How long each fuzz_<harness> case fuzzes")
# An input slower than this is a hang; the walks a store names are never run, so every
# harness input is parsing and checking only.
set(evocpg_fuzz_input_timeout_s 10)

add_library(evocpg_fuzz_support STATIC scratch_directory.cpp)
target_include_directories(evocpg_fuzz_support PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(evocpg_fuzz_support PRIVATE evocpg_warnings)

function(evocpg_add_fuzzer harness)
  cmake_parse_arguments(F "" "" "LIBS" ${ARGN})
  set(target fuzz_${harness})
  add_executable(${target} ${harness}_fuzzer.cpp)
  target_link_libraries(${target} PRIVATE ${F_LIBS} evocpg_fuzz_support evocpg_warnings evocpg_fp)
  target_compile_options(${target} PRIVATE -fsanitize=fuzzer-no-link)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)

  set(seeds ${CMAKE_CURRENT_SOURCE_DIR}/${harness}/corpus)
  set(work ${CMAKE_CURRENT_BINARY_DIR}/${harness})
  add_test(NAME ${target}_corpus COMMAND ${target} -runs=0 ${seeds})
  set_tests_properties(${target}_corpus PROPERTIES LABELS unit)

  file(MAKE_DIRECTORY ${work}/corpus)
  add_test(NAME ${target}
           COMMAND ${target} -max_total_time=${EVOCPG_FUZZ_SECONDS}
                   -timeout=${evocpg_fuzz_input_timeout_s} -print_final_stats=1
                   -artifact_prefix=${work}/ ${work}/corpus ${seeds})
  # The fuzzing time, one input that starts just before it ends and may take up to the
  # per-input timeout, and as much again for loading the corpus on a loaded machine.
  math(EXPR limit "${EVOCPG_FUZZ_SECONDS} + 4 * ${evocpg_fuzz_input_timeout_s} + 60")
  set_tests_properties(${target} PROPERTIES LABELS fuzz TIMEOUT ${limit})
endfunction()

evocpg_add_fuzzer(config LIBS evocpg_run)
evocpg_add_fuzzer(urdf LIBS evocpg_sim)
evocpg_add_fuzzer(knapsack LIBS evocpg_objectives)
evocpg_add_fuzzer(run_store LIBS evocpg_run)
