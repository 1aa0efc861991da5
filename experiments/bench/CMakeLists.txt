# Benchmarks are not tests: they report numbers and assert nothing. Not registered in ctest.
if(EVOCPG_BENCHMARKS AND TARGET benchmark::benchmark)
  add_executable(evocpg_bench bench_candidate.cpp bench_f1.cpp bench_store.cpp bench_walk.cpp)
  target_link_libraries(evocpg_bench PRIVATE evocpg_experiments benchmark::benchmark
                                             evocpg_warnings evocpg_fp)
  target_compile_definitions(evocpg_bench PRIVATE EVOCPG_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
