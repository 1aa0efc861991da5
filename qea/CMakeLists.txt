add_library(evocpg_qea
  search_space.cpp
  qea_settings.cpp
  rotation_gate.cpp
  qea.cpp
  point_request_thread.cpp
  nlopt_handle.cpp
  nlopt_settings.cpp
  nlopt_optimizer.cpp
  random_search.cpp
  polished_qea.cpp
)
evocpg_fuzz_coverage(qea.cpp)
target_link_libraries(evocpg_qea
  PUBLIC evocpg_core NLopt::nlopt Threads::Threads
  PRIVATE evocpg_warnings evocpg_fp)
