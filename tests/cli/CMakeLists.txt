evocpg_add_test(cli_tests SOURCES cli_test.cpp LIBS nlohmann_json::nlohmann_json evocpg_store_test_support
                HEAVY Cli.ExperimentTable1ReusesItsFinishedRuns)
add_dependencies(cli_tests evocpg)
