evocpg_add_test(config_tests SOURCES config_test.cpp LIBS evocpg_core)
