# tests of core/ are added here
evocpg_add_test(cpg_unit_tests
  SOURCES
    matsuoka_test.cpp
    free_running_half_test.cpp
    oscillation_analysis_test.cpp
    f1_test.cpp
    gait_test.cpp
    feedback_test.cpp
    cpg_controller_test.cpp
  LIBS evocpg_core
  LABEL unit)
evocpg_add_test(eval_unit_tests SOURCES parallel_for_test.cpp json_number_test.cpp LIBS evocpg_core LABEL unit THREADED)
