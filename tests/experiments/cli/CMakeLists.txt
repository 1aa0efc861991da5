evocpg_add_test(cli_tests SOURCES cli_test.cpp LIBS nlohmann_json::nlohmann_json evocpg_store_test_support
                HEAVY Cli.ExperimentTable1ReusesItsFinishedRuns)
add_dependencies(cli_tests evocpg)

# Results recorded before the code computing them changed shape, to show they did not move.
evocpg_add_test(recorded_results_tests SOURCES recorded_results_test.cpp
                LIBS nlohmann_json::nlohmann_json evocpg_store_test_support
                LABEL integration HEAVY RecordedResults.*)
add_dependencies(recorded_results_tests evocpg)

evocpg_add_test(config_command_tests SOURCES config_command_test.cpp
                LIBS evocpg_store_test_support)
add_dependencies(config_command_tests evocpg)

evocpg_add_test(completion_tests SOURCES completion_test.cpp LIBS evocpg_store_test_support)
add_dependencies(completion_tests evocpg)

# A run directory in place of a config: eval, trace and config show of a run's evaluation.
evocpg_add_test(run_directory_tests SOURCES run_directory_test.cpp
                LIBS nlohmann_json::nlohmann_json evocpg_store_test_support LABEL integration
                HEAVY RunDirectory.EvalAndTraceOfAnF2RunWithScenarios)
add_dependencies(run_directory_tests evocpg)

# report's pages opened in a headless browser, the export of a sweep, and the Python scripts
# under a python3 without matplotlib. The browser is looked for here, and its absence fails
# the report tests rather than skipping them (scripts/setup installs Debian's chromium).
find_program(EVOCPG_CHROMIUM NAMES chromium chromium-browser
             DOC "The headless browser that opens evocpg report's pages in the tests")
find_program(EVOCPG_PYTHON3 NAMES python3 DOC "A python3 to run scripts/*.py with in the tests")
evocpg_add_test(report_tests SOURCES report_test.cpp sweep_export_test.cpp scripts_test.cpp
                LIBS nlohmann_json::nlohmann_json evocpg_store_test_support LABEL integration)
target_compile_definitions(report_tests PRIVATE EVOCPG_CHROMIUM="${EVOCPG_CHROMIUM}"
                                                EVOCPG_PYTHON3="${EVOCPG_PYTHON3}")
add_dependencies(report_tests evocpg)
