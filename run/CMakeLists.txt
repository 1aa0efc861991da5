# The run library: the program's schema, the generation loop and what runs it (the store,
# progress, the evaluators, the stop signal), sweeps, and the files a run and a trace write.
add_library(evocpg_run
  concurrent_runs.cpp
  csv_reader.cpp
  csv_writer.cpp
  eta.cpp
  evaluator_provider.cpp
  evaluator_settings.cpp
  evocpg_schema.cpp
  generation_loop.cpp
  key_use.cpp
  optimization_run.cpp
  progress.cpp
  run_execution.cpp
  run_status.cpp
  stop_signal.cpp
  stored_candidate.cpp
  sweep.cpp
  sweep_point_links.cpp
  walk_trace_files.cpp
)
target_link_libraries(evocpg_run
  PUBLIC evocpg_config evocpg_store evocpg_eval evocpg_objectives evocpg_optimizers spdlog::spdlog fmt::fmt
  PRIVATE evocpg_warnings evocpg_fp)
if(TARGET evocpg_dds)
  target_link_libraries(evocpg_run PRIVATE evocpg_dds)
  target_compile_definitions(evocpg_run PRIVATE EVOCPG_WITH_DDS)
endif()
