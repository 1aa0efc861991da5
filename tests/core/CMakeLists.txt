# tests of core/eval, core/json and core/optimize (config/ and store/ have folders of their own)
evocpg_add_test(eval_unit_tests SOURCES evaluation_threads_test.cpp parallel_for_test.cpp
                                        search_space_test.cpp
                                        json_number_test.cpp
                LIBS evocpg_eval evocpg_json LABEL unit THREADED)
evocpg_add_test(data_directory_tests SOURCES data_directory_test.cpp LIBS evocpg_data)
evocpg_add_test(optimize_unit_tests SOURCES incumbent_test.cpp saved_state_test.cpp
                LIBS evocpg_optimize)
