# tests of run/ that need no run of evocpg: the ETA
evocpg_add_test(run_unit_tests SOURCES eta_test.cpp LIBS evocpg_run)
