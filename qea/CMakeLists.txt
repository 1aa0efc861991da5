add_library(evocpg_qea
  search_space.cpp
  qea_settings.cpp
  rotation_gate.cpp
  qea.cpp
  problems/dejong.cpp
  problems/knapsack.cpp
)
target_link_libraries(evocpg_qea PUBLIC evocpg_core PRIVATE evocpg_warnings evocpg_fp)
