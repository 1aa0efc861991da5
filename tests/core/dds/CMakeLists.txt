if(NOT TARGET evocpg_dds)
  return()
endif()

# Starting workers, running DDS evaluations and comparing them with local ones, for the
# tests here and the DDS benchmarks (benchmarks/).
add_library(evocpg_dds_test_support STATIC dds_test_support.cpp)
target_link_libraries(evocpg_dds_test_support
  PUBLIC evocpg_dds evocpg_run evocpg_store_test_support nlohmann_json::nlohmann_json GTest::gtest
  PRIVATE evocpg_warnings evocpg_fp)
target_compile_definitions(evocpg_dds_test_support PRIVATE
  EVOCPG_SOURCE_DIR="${PROJECT_SOURCE_DIR}" EVOCPG_BINARY_DIR="${PROJECT_BINARY_DIR}")

evocpg_add_test(dds_unit_tests SOURCES protocol_test.cpp task_losses_test.cpp task_scheduler_test.cpp
                                        verification_test.cpp
                LIBS evocpg_dds evocpg_run LABEL unit THREADED)

# A worker whose objective kills its own process on a marked candidate, like an objective
# that segfaults would: the only way to make a task fail on every worker that takes it.
add_executable(dds_crashing_worker crashing_worker.cpp)
target_link_libraries(dds_crashing_worker PRIVATE evocpg_dds evocpg_run evocpg_warnings
                                                   evocpg_fp)

# A participant outside the pool that reads every topic of the protocol (what an eavesdropper
# on the network receives) and, with a worker's certificate, answers in other workers' names.
add_executable(dds_eavesdropper eavesdropper.cpp)
target_link_libraries(dds_eavesdropper PRIVATE evocpg_dds evocpg_warnings evocpg_fp)

evocpg_add_test(dds_integration_tests
                SOURCES failure_policy_test.cpp isolation_test.cpp cli_dds_test.cpp
                        across_hosts_test.cpp stop_signal_test.cpp churn_test.cpp churn.cpp
                        dds_diagnostics_test.cpp
                LIBS evocpg_dds_test_support evocpg_store_test_support
                     nlohmann_json::nlohmann_json
                LABEL integration THREADED
                HEAVY DdsExperiment.Table1EqualsTheLocalOne
                      StopSignal.SigtermEndsADdsRunWhoseWorkersAreAllGoneWithinASecond
                      StopSignal.SigtermAbandonsAGenerationOfLongWalksWithinTwoSeconds
                      StopSignal.AWorkerAbandonsTheTaskOfARunThatEnded
                      DdsRun.ScenarioWalksAsTasksGiveTheRunOfWholeCandidates
                      DdsRun.TwoMastersShareOnePoolFairly
                      WorkerChurn.KillsAndAStopDuringAnF1RunLeaveItsHistoryUnchanged)
add_dependencies(dds_integration_tests evocpg dds_crashing_worker dds_eavesdropper)

# DDS Security and evaluator.verify with real workers: label `dds`.
evocpg_add_test(dds_security_tests SOURCES security_test.cpp verify_test.cpp
                LIBS evocpg_dds_test_support evocpg_store_test_support
                     nlohmann_json::nlohmann_json
                LABEL dds THREADED)
add_dependencies(dds_security_tests evocpg dds_crashing_worker dds_eavesdropper)

# The soak test: EVOCPG_SOAK_SECONDS (1200) of worker churn and master kills, then the local
# reference; past ctest's default 1500 s limit.
evocpg_add_test(dds_soak_tests SOURCES soak_test.cpp churn.cpp
                LIBS evocpg_dds_test_support evocpg_store_test_support
                     nlohmann_json::nlohmann_json
                LABEL slow TIMEOUT 3600)
add_dependencies(dds_soak_tests evocpg)
