# tests of objectives/: the walk spec, De Jong F1-F4, the knapsack, the sleep benchmark and the
# disturbance scenarios of f2
evocpg_add_test(objectives_tests SOURCES walk_spec_test.cpp dejong_test.cpp knapsack_test.cpp
                sleep_objective_test.cpp
                LIBS evocpg_run)
evocpg_add_test(objectives_scenarios_test SOURCES scenarios_test.cpp LIBS evocpg_run
                LABEL integration)
# The registry of objective types: a binary of its own, since its test registers an objective
# before the schema is built, which every other test of the binary would see.
evocpg_add_test(objectives_registry_test SOURCES objective_registry_test.cpp LIBS evocpg_run)
