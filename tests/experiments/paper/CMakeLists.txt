# tests of experiments/paper/ that need no experiment run: what decides the reuse of kept walks
evocpg_add_test(paper_walk_cache_tests SOURCES walk_cache_test.cpp
                LIBS evocpg_cli evocpg_store_test_support)
