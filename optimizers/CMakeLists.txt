# The ask/tell interface every optimiser implements (QEA in qea/), the NLopt algorithms,
# random search, QEA followed by a local polish, and the factory that picks one from a
# config (optimizer.kind) and declares the optimisers' config keys.
add_library(evocpg_optimizer_interface INTERFACE)
target_include_directories(evocpg_optimizer_interface INTERFACE ${EVOCPG_INCLUDE_ROOT})
target_link_libraries(evocpg_optimizer_interface INTERFACE evocpg_eval
                                                           nlohmann_json::nlohmann_json)

add_library(evocpg_optimizers
  nlopt_handle.cpp
  nlopt_optimizer.cpp
  nlopt_settings.cpp
  optimizer_factory.cpp
  point_request_thread.cpp
  polished_qea.cpp
  random_search.cpp
)
target_link_libraries(evocpg_optimizers
  PUBLIC evocpg_optimizer_interface evocpg_qea evocpg_objectives evocpg_config NLopt::nlopt
         Threads::Threads
  PRIVATE evocpg_json evocpg_warnings evocpg_fp)
