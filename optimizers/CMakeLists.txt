# The optimisers as plug-ins of one registry (optimizer.kind): QEA (qea/) with an optional
# polish, the NLopt algorithms, random search and pagmo2's algorithms, each declaring its own
# config keys; and the dispatch from a config to the registered type.
add_library(evocpg_optimizers
  builtin_optimizers.cpp
  nlopt_handle.cpp
  nlopt_optimizer.cpp
  nlopt_settings.cpp
  optimizer_registry.cpp
  pagmo_algorithms.cpp
  pagmo_optimizer.cpp
  pagmo_optimizer_type.cpp
  point_request_thread.cpp
  polished_qea.cpp
  random_search.cpp
)
target_link_libraries(evocpg_optimizers
  PUBLIC evocpg_optimize evocpg_qea evocpg_config NLopt::nlopt Threads::Threads
  PRIVATE Pagmo::pagmo evocpg_json evocpg_warnings evocpg_fp)
