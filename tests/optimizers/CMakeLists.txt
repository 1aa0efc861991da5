# tests of optimizers/: NLopt behind ask/tell, random search, QEA with a polish, pagmo2's
# algorithms, and the registry of optimiser types
evocpg_add_test(optimizers_point_request_thread_test SOURCES point_request_thread_test.cpp
                LIBS evocpg_optimizers THREADED)
evocpg_add_test(optimizers_nlopt_optimizer_test SOURCES nlopt_optimizer_test.cpp
                LIBS evocpg_optimizers evocpg_objectives)
evocpg_add_test(optimizers_random_search_test SOURCES random_search_test.cpp
                LIBS evocpg_optimizers evocpg_objectives)
evocpg_add_test(optimizers_polished_qea_test SOURCES polished_qea_test.cpp
                LIBS evocpg_optimizers evocpg_objectives)
evocpg_add_test(optimizers_pagmo_optimizer_test SOURCES pagmo_optimizer_test.cpp
                LIBS evocpg_optimizers evocpg_pagmo_search evocpg_objectives)
evocpg_add_test(optimizers_registry_test SOURCES optimizer_registry_test.cpp
                LIBS evocpg_run)
evocpg_add_test(optimizers_pagmo_module_test SOURCES pagmo_module_test.cpp
                LIBS evocpg_run evocpg_objectives)
target_compile_definitions(optimizers_pagmo_module_test PRIVATE
                           EVOCPG_PACKAGE_VERSION="${EVOCPG_PACKAGE_VERSION}")
