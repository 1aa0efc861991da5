# The optimisers as plug-ins of one registry (optimizer.kind): QEA (qea/) with an optional
# polish, the NLopt algorithms, random search and pagmo2's algorithms, each declaring its own
# config keys; and the dispatch from a config to the registered type.
add_library(evocpg_optimizers
  builtin_optimizers.cpp
  nlopt_handle.cpp
  nlopt_optimizer.cpp
  nlopt_settings.cpp
  optimizer_registry.cpp
  pagmo_algorithms.cpp
  pagmo_module_loader.cpp
  pagmo_optimizer_type.cpp
  point_request_thread.cpp
  polished_qea.cpp
  random_search.cpp
)
target_link_libraries(evocpg_optimizers
  PUBLIC evocpg_optimize evocpg_qea evocpg_config NLopt::nlopt Threads::Threads
  PRIVATE evocpg_data evocpg_json evocpg_warnings evocpg_fp ${CMAKE_DL_LIBS})
target_compile_definitions(evocpg_optimizers PRIVATE
                           EVOCPG_PACKAGE_VERSION="${EVOCPG_PACKAGE_VERSION}")
# A program linking the optimisers finds the pagmo module built beside it.
add_dependencies(evocpg_optimizers evocpg_pagmo)

# The part of the pagmo family that needs libpagmo: the algorithms made from their settings and
# driven behind ask/tell. The program opens it as the module evocpg_pagmo.so on first use
# (pagmo_module.hpp); tests of the search link it directly.
add_library(evocpg_pagmo_search STATIC pagmo_algorithm_makers.cpp pagmo_optimizer.cpp)
set_target_properties(evocpg_pagmo_search PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_link_libraries(evocpg_pagmo_search
  PUBLIC evocpg_optimize evocpg_config Pagmo::pagmo
  PRIVATE evocpg_json evocpg_warnings evocpg_fp)

add_library(evocpg_pagmo MODULE pagmo_module_entry.cpp)
target_link_libraries(evocpg_pagmo PRIVATE evocpg_pagmo_search evocpg_warnings)
target_compile_definitions(evocpg_pagmo PRIVATE EVOCPG_PACKAGE_VERSION="${EVOCPG_PACKAGE_VERSION}")
# Only its entry is exported: the copies of evocpg's libraries inside it stay its own.
set_target_properties(evocpg_pagmo PROPERTIES
  PREFIX ""
  CXX_VISIBILITY_PRESET hidden
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/${EVOCPG_MODULE_SUBDIR})
target_link_options(evocpg_pagmo PRIVATE LINKER:--exclude-libs,ALL)
