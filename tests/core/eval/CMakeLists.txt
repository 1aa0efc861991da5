# tests of core/eval: the evaluation threads, parallel_for and the search space
evocpg_add_test(eval_unit_tests SOURCES evaluation_threads_test.cpp parallel_for_test.cpp
                                        search_space_test.cpp
                LIBS evocpg_eval LABEL unit THREADED)
