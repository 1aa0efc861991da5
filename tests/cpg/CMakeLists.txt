# tests of cpg/: the paper's equations
evocpg_add_test(cpg_unit_tests
  SOURCES
    matsuoka_test.cpp
    free_running_half_test.cpp
    oscillation_analysis_test.cpp
    f1_test.cpp
    gait_test.cpp
    feedback_test.cpp
    cpg_controller_test.cpp
  LIBS evocpg_cpg
  LABEL unit)
