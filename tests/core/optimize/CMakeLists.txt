# tests of core/optimize: the incumbent and the layout of a saved state
evocpg_add_test(optimize_unit_tests SOURCES incumbent_test.cpp saved_state_test.cpp
                LIBS evocpg_optimize)
