# The example's DDS half needs a build with Cyclone DDS, as every distributed test does.
if(TARGET evocpg_dds)
  evocpg_add_test(sphere_objective_tests SOURCES sphere_objective_test.cpp
                  LIBS evocpg_store_test_support LABEL integration)
  add_dependencies(sphere_objective_tests evocpg evocpg-sphere)
  evocpg_add_test(one_plus_lambda_es_tests SOURCES one_plus_lambda_es_test.cpp
                  LIBS evocpg_store_test_support LABEL integration)
  add_dependencies(one_plus_lambda_es_tests evocpg evocpg-es)
endif()
