evocpg_add_test(config_tests SOURCES config_test.cpp parameters_test.cpp schema_bounds_test.cpp
                                      sweep_expansion_test.cpp sweep_section_test.cpp
                                      section_table_test.cpp
                LIBS evocpg_run)
