# Helpers for tests that run evocpg and compare what its run stores hold.
add_library(evocpg_store_test_support STATIC command.cpp committed_run.cpp interrupted_run.cpp
                                             run_history.cpp store_files.cpp)
target_link_libraries(evocpg_store_test_support PUBLIC evocpg_run SQLite::SQLite3 GTest::gtest
                      PRIVATE evocpg_warnings evocpg_fp)
target_compile_definitions(evocpg_store_test_support PRIVATE
  EVOCPG_SOURCE_DIR="${PROJECT_SOURCE_DIR}" EVOCPG_BINARY_DIR="${PROJECT_BINARY_DIR}")

evocpg_add_test(store_tests SOURCES sqlite_run_store_test.cpp store_contents_test.cpp
                                     read_only_store_test.cpp run_lock_test.cpp
                                     quarantine_records_test.cpp
                LIBS evocpg_store_test_support SQLite::SQLite3)

evocpg_add_test(store_cli_tests SOURCES kill_resume_test.cpp store_cli_test.cpp sweep_test.cpp
                                         run_lock_cli_test.cpp
                LIBS evocpg_store_test_support LABEL integration THREADED
                HEAVY KillAndResume.* Pagmo/PagmoKillAndResume.* RunLockCli.*
                      SweepCli.RunsEveryPointAndSummarisesThem
                      SweepCli.AKilledSweepContinuesWithoutRedoingFinishedRuns
                      SweepCli.ConcurrentPointsEqualThePointsRunOneAfterAnother
                      SweepCli.AKilledConcurrentSweepContinuesToTheSameSummary
                      SweepCli.ACommandLineSweepEqualsTheSameGridInYaml)
add_dependencies(store_cli_tests evocpg)

# Damaged stores, read-only readers and consistent snapshots, through the command line.
evocpg_add_test(store_integrity_tests SOURCES store_integrity_test.cpp
                LIBS evocpg_store_test_support LABEL integration)
add_dependencies(store_integrity_tests evocpg)

# show's timing per generation and status of runs and sweeps, finished and live.
evocpg_add_test(run_status_cli_tests SOURCES run_status_cli_test.cpp
                LIBS evocpg_store_test_support LABEL integration)
add_dependencies(run_status_cli_tests evocpg)

# Long runs: what status, show and resume read, a long run resumed, a store of schema 3.
evocpg_add_test(store_scale_tests SOURCES bounded_reads_test.cpp recorded_store_test.cpp
                LIBS evocpg_store_test_support SQLite::SQLite3 LABEL integration)
add_dependencies(store_scale_tests evocpg)

# The CI smoke optimisation: f2 over DDS with spawned workers, kill-and-resume included.
evocpg_add_test(smoke_tests SOURCES smoke_test.cpp LIBS evocpg_store_test_support LABEL smoke)
add_dependencies(smoke_tests evocpg)

# resume with a larger budget, and what a refused resume says.
evocpg_add_test(extend_run_tests SOURCES extend_run_test.cpp
                LIBS evocpg_store_test_support LABEL integration)
add_dependencies(extend_run_tests evocpg)
