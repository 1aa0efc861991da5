# What a candidate is evaluated on: the paper's f1 and f2 over a walk spec compiled once
# from the config, the optimiser benchmarks, and the registry that names them.
add_library(evocpg_objectives
  builtin_objectives.cpp
  dejong.cpp
  f1_objective.cpp
  f2_objective.cpp
  knapsack.cpp
  objective_registry.cpp
  problem.cpp
  scenarios.cpp
  sleep_objective.cpp
  walk_engines.cpp
  walk_key_use.cpp
  walk_spec.cpp
)
evocpg_fuzz_coverage(knapsack.cpp)
target_link_libraries(evocpg_objectives
  PUBLIC evocpg_config evocpg_eval evocpg_cpg evocpg_sim
  PRIVATE evocpg_data evocpg_warnings evocpg_fp)
