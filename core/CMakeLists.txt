# The layers everything else stands on, each its own target so that a part links only what
# it uses: the evaluation interfaces (no third-party dependency), the JSON encoding of
# numbers, the config and its schema type, the run store, and the DDS transport.
add_library(evocpg_eval
  eval/evaluation.cpp
  eval/evaluation_threads.cpp
  eval/local_evaluator.cpp
  eval/objective.cpp
  eval/part_evaluator.cpp
  eval/parallel_for.cpp
  eval/search_space.cpp
)
target_include_directories(evocpg_eval PUBLIC ${EVOCPG_INCLUDE_ROOT})
target_link_libraries(evocpg_eval PUBLIC Threads::Threads PRIVATE evocpg_warnings evocpg_fp)

# Where the robot model, configs and scripts are, in a build tree and installed.
add_library(evocpg_data data/data_directory.cpp data/module_file.cpp data/program_location.cpp)
target_include_directories(evocpg_data PUBLIC ${EVOCPG_INCLUDE_ROOT})
target_link_libraries(evocpg_data PRIVATE evocpg_warnings)
target_compile_definitions(evocpg_data PRIVATE
  EVOCPG_SOURCE_DIR="${PROJECT_SOURCE_DIR}" EVOCPG_BINARY_DIR="${PROJECT_BINARY_DIR}"
  EVOCPG_INSTALLED_DATA_DIR="${CMAKE_INSTALL_FULL_DATADIR}/evocpg"
  EVOCPG_PACKAGE_DATA_DIR="${EVOCPG_PACKAGE_PREFIX}/${CMAKE_INSTALL_DATADIR}/evocpg"
  EVOCPG_MODULE_SUBDIR="${EVOCPG_MODULE_SUBDIR}"
  EVOCPG_BUILD_MODULE_DIR="${PROJECT_BINARY_DIR}/${EVOCPG_MODULE_SUBDIR}"
  EVOCPG_INSTALLED_MODULE_DIR="${CMAKE_INSTALL_PREFIX}/${EVOCPG_MODULE_SUBDIR}"
  EVOCPG_PACKAGE_MODULE_DIR="${EVOCPG_PACKAGE_PREFIX}/${EVOCPG_MODULE_SUBDIR}")

add_library(evocpg_json json/json_number.cpp)
target_link_libraries(evocpg_json PUBLIC evocpg_eval nlohmann_json::nlohmann_json
                                  PRIVATE evocpg_warnings evocpg_fp)

# The optimiser contracts: ask/tell, the incumbent every optimiser keeps, and the layout of the
# saved state they share.
add_library(evocpg_optimize optimize/incumbent.cpp optimize/saved_state.cpp)
target_link_libraries(evocpg_optimize PUBLIC evocpg_eval evocpg_json nlohmann_json::nlohmann_json
                                      PRIVATE evocpg_warnings evocpg_fp)

add_library(evocpg_config
  config/command_line_sweep.cpp
  config/config.cpp
  config/config_difference.cpp
  config/config_error.cpp
  config/count_limit.cpp
  config/field_values.cpp
  config/parameters.cpp
  config/schema.cpp
  config/schema_reference.cpp
  config/sweep_expansion.cpp
  config/sweep_section.cpp
  config/unknown_key.cpp
  config/value.cpp
  config/written_keys.cpp
  config/yaml_documents.cpp
  config/yaml_key_path.cpp
  config/yaml_nodes.cpp
)
target_include_directories(evocpg_config PUBLIC ${EVOCPG_INCLUDE_ROOT})
target_link_libraries(evocpg_config PUBLIC evocpg_eval yaml-cpp PRIVATE fmt::fmt nlohmann_json::nlohmann_json
                                                           evocpg_warnings evocpg_fp)

add_library(evocpg_store
  store/read_only_store.cpp
  store/run_lock.cpp
  store/run_reader.cpp
  store/run_store.cpp
  store/sqlite_database.cpp
  store/sqlite_run_store.cpp
  store/sqlite_statement.cpp
  store/sqlite_transaction.cpp
  store/store_checksums.cpp
  store/quarantine_records.cpp
  store/store_contents.cpp
  store/store_schema.cpp
)
target_link_libraries(evocpg_store
  PUBLIC evocpg_config evocpg_eval evocpg_json nlohmann_json::nlohmann_json SQLite::SQLite3
  PRIVATE evocpg_warnings evocpg_fp)

file(GLOB evocpg_readers CONFIGURE_DEPENDS config/*.cpp store/*.cpp)
evocpg_fuzz_coverage(${evocpg_readers})
add_subdirectory(dds)

# The pagmo module (optimizers/) carries its own copy of these.
set_target_properties(evocpg_eval evocpg_json evocpg_optimize evocpg_config
                      PROPERTIES POSITION_INDEPENDENT_CODE ON)
