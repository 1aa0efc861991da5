# tests of the baselines in qea/: NLopt behind ask/tell, random search, QEA with a polish
evocpg_add_test(qea_point_request_thread_test SOURCES point_request_thread_test.cpp
                LIBS evocpg_objectives THREADED)
evocpg_add_test(qea_nlopt_optimizer_test SOURCES nlopt_optimizer_test.cpp LIBS evocpg_objectives)
evocpg_add_test(qea_random_search_test SOURCES random_search_test.cpp LIBS evocpg_objectives)
evocpg_add_test(qea_polished_qea_test SOURCES polished_qea_test.cpp LIBS evocpg_objectives)
