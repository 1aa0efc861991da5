add_library(evocpg_core
  config/config.cpp
  config/config_error.cpp
  config/count_limit.cpp
  config/schema.cpp
  config/sweep_expansion.cpp
  config/value.cpp
  config/yaml_documents.cpp
  config/yaml_key_path.cpp
  eval/evaluation.cpp
  eval/json_number.cpp
  eval/local_evaluator.cpp
  eval/parallel_for.cpp
  store/read_only_store.cpp
  store/run_lock.cpp
  store/run_reader.cpp
  store/run_store.cpp
  store/sqlite_database.cpp
  store/sqlite_run_store.cpp
  store/sqlite_statement.cpp
  store/sqlite_transaction.cpp
  store/store_checksums.cpp
  store/store_contents.cpp
  store/store_schema.cpp
  cpg/matsuoka.cpp
  cpg/free_running_half.cpp
  cpg/oscillation_analysis.cpp
  cpg/limit_cycle.cpp
  cpg/f1.cpp
  cpg/gait.cpp
  cpg/feedback.cpp
  cpg/cpg_controller.cpp
  cpg/cpg_trace.cpp
)
target_include_directories(evocpg_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(evocpg_core
  PUBLIC Eigen3::Eigen yaml-cpp nlohmann_json::nlohmann_json fmt::fmt spdlog::spdlog Threads::Threads
  SQLite::SQLite3
  PRIVATE evocpg_warnings evocpg_fp)
file(GLOB evocpg_core_readers CONFIGURE_DEPENDS config/*.cpp store/*.cpp)
evocpg_fuzz_coverage(${evocpg_core_readers})
add_subdirectory(dist)
