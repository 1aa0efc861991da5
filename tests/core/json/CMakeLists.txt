# tests of core/json: the JSON encoding of numbers
evocpg_add_test(json_unit_tests SOURCES json_number_test.cpp LIBS evocpg_json)
