# tests of experiments/compare that need no run: the comparison's statistics
evocpg_add_test(compare_unit_tests SOURCES anytime_statistics_test.cpp LIBS evocpg_experiments)
