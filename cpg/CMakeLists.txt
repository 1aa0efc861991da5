# The paper's equations: Matsuoka oscillators (eqs 1-3), the gait (eqs 4-16), the feedback
# (eqs 17-22) and f1 (eq 23). Plain maths on Eigen; no config, no physics.
add_library(evocpg_cpg
  matsuoka.cpp
  free_running_half.cpp
  oscillation_analysis.cpp
  limit_cycle.cpp
  f1.cpp
  gait.cpp
  feedback.cpp
  cpg_controller.cpp
  cpg_trace.cpp
)
target_link_libraries(evocpg_cpg
  PUBLIC evocpg_eval Eigen3::Eigen
  PRIVATE fmt::fmt evocpg_warnings evocpg_fp)
