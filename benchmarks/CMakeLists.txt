# Every benchmark of evocpg. They report numbers and assert nothing, so none is a ctest case;
# speed targets live here, never in timed tests. The checking builds leave them out.
if(NOT TARGET benchmark::benchmark)
  message(STATUS "Google Benchmark not found: the benchmarks are not built")
  return()
endif()

# f1 and the optimiser around it, an f2 candidate's cost outside the physics, the walk's
# real time per CPU second at each physics setting, a generation's commit to the store.
add_executable(evocpg_bench bench_candidate.cpp bench_f1.cpp bench_store.cpp bench_walk.cpp)
target_link_libraries(evocpg_bench PRIVATE evocpg_experiments benchmark::benchmark
                                           evocpg_warnings evocpg_fp)
target_compile_definitions(evocpg_bench PRIVATE EVOCPG_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Physics steps per second of the robot standing and walking.
add_executable(evocpg_sim_bench bench_physics.cpp)
target_link_libraries(evocpg_sim_bench PRIVATE evocpg_sim benchmark::benchmark evocpg_warnings
                                               evocpg_fp)
target_compile_definitions(evocpg_sim_bench PRIVATE EVOCPG_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# DDS: tasks per second of a null objective, and two workers' efficiency on f2 walks. They
# start workers as the DDS tests do, so they need the tests' support library. At scale (64
# workers on loopback or in network namespaces, the sleep objective), scale_bench.py drives
# the built evocpg itself and needs no target here.
if(TARGET evocpg_dds_test_support)
  add_executable(dds_bench dds_bench.cpp)
  target_link_libraries(dds_bench PRIVATE evocpg_dds_test_support evocpg_warnings evocpg_fp)
  target_compile_definitions(dds_bench PRIVATE EVOCPG_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                EVOCPG_BINARY_DIR="${PROJECT_BINARY_DIR}")
  add_executable(dds_efficiency_bench dds_efficiency_bench.cpp)
  target_link_libraries(dds_efficiency_bench PRIVATE evocpg_dds_test_support
                                                      benchmark::benchmark evocpg_warnings
                                                      evocpg_fp)
  target_compile_definitions(dds_efficiency_bench PRIVATE
    EVOCPG_SOURCE_DIR="${PROJECT_SOURCE_DIR}" EVOCPG_BINARY_DIR="${PROJECT_BINARY_DIR}")
  add_dependencies(dds_efficiency_bench evocpg)
endif()

# The run store at scale: De Jong F1 runs of any length and sweeps of many points, built as
# the tests build an interrupted run, and what `evocpg` costs on them (see its header).
if(TARGET evocpg_store_test_support)
  add_executable(store_scale_bench bench_store_scale.cpp)
  target_link_libraries(store_scale_bench PRIVATE evocpg_store_test_support fmt::fmt
                                                  evocpg_warnings evocpg_fp)
  target_compile_definitions(store_scale_bench PRIVATE EVOCPG_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(store_scale_bench evocpg)
endif()
