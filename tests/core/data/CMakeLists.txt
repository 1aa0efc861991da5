# tests of core/data: where the robot model, configs and scripts are found
evocpg_add_test(data_directory_tests SOURCES data_directory_test.cpp LIBS evocpg_data)
evocpg_add_test(module_file_tests SOURCES module_file_test.cpp LIBS evocpg_data)
