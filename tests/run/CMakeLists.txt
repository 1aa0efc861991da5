# tests of run/ that need no run of evocpg: the ETA, the generation loop with a scripted
# optimiser, the evaluators the provider makes and the links naming a sweep's points
evocpg_add_test(run_unit_tests SOURCES eta_test.cpp generation_loop_test.cpp
                                        evaluator_provider_test.cpp evaluator_settings_test.cpp
                                        sweep_point_links_test.cpp
                LIBS evocpg_run evocpg_store_test_support)
if(TARGET evocpg_dds)
  # The provider's refusals of DDS differ in a build without it.
  target_compile_definitions(run_unit_tests PRIVATE EVOCPG_TEST_WITH_DDS)
endif()

# Runs side by side on one pool of threads, and the driver that starts and halts them.
evocpg_add_test(run_concurrency_tests SOURCES concurrent_runs_test.cpp LIBS evocpg_run THREADED)
