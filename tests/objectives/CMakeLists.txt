# tests of objectives/: the walk spec, De Jong F1-F4, the knapsack, the sleep benchmark and the
# disturbance scenarios of f2
evocpg_add_test(objectives_tests SOURCES walk_spec_test.cpp dejong_test.cpp knapsack_test.cpp
                sleep_objective_test.cpp
                LIBS evocpg_run)
evocpg_add_test(objectives_scenarios_test SOURCES scenarios_test.cpp LIBS evocpg_run
                LABEL integration)
