# tests of experiments/ that need no run: the comparison's statistics, the ETA
evocpg_add_test(experiments_unit_tests SOURCES anytime_statistics_test.cpp eta_test.cpp
                LIBS evocpg_experiments)
