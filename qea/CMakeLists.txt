# Han & Kim's quantum-inspired evolutionary algorithm behind the ask/tell interface of
# core/optimize/optimizer.hpp.
add_library(evocpg_qea
  qea_settings.cpp
  rotation_gate.cpp
  qea.cpp
)
evocpg_fuzz_coverage(qea.cpp)
target_link_libraries(evocpg_qea
  PUBLIC evocpg_optimize
  PRIVATE evocpg_json evocpg_warnings evocpg_fp)
