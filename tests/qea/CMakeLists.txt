# tests of qea/ are added here
evocpg_add_test(qea_settings_test SOURCES qea_settings_test.cpp LIBS evocpg_qea)
evocpg_add_test(qea_rotation_gate_test SOURCES rotation_gate_test.cpp LIBS evocpg_qea)
evocpg_add_test(qea_update_test SOURCES qea_update_test.cpp LIBS evocpg_qea)
evocpg_add_test(qea_migration_test SOURCES qea_migration_test.cpp LIBS evocpg_qea)
evocpg_add_test(qea_termination_test SOURCES qea_termination_test.cpp LIBS evocpg_qea)
evocpg_add_test(qea_h_epsilon_test SOURCES qea_h_epsilon_test.cpp LIBS evocpg_qea)
evocpg_add_test(qea_determinism_test SOURCES qea_determinism_test.cpp LIBS evocpg_qea evocpg_objectives)
evocpg_add_test(qea_dejong_f2_benchmark_test SOURCES dejong_f2_benchmark_test.cpp
                LIBS evocpg_qea evocpg_objectives LABEL slow)
