add_library(evocpg_experiments
  atomic_file.cpp
  csv_reader.cpp
  csv_writer.cpp
  evocpg_schema.cpp
  history_tables.cpp
  key_use.cpp
  compare/anytime_statistics.cpp
  compare/compared_run.cpp
  compare/comparison.cpp
  compare/comparison_plan.cpp
  compare/comparison_report.cpp
  run/eta.cpp
  run/evaluator_provider.cpp
  run/generation_loop.cpp
  run/optimization_run.cpp
  run/progress.cpp
  run/concurrent_runs.cpp
  run/run_execution.cpp
  run/run_status.cpp
  run/stop_signal.cpp
  run/stored_candidate.cpp
  run/sweep.cpp
  script_process.cpp
  walk_trace_files.cpp
)
target_link_libraries(evocpg_experiments
  PUBLIC evocpg_config evocpg_store evocpg_eval evocpg_objectives evocpg_optimizers spdlog::spdlog fmt::fmt
  PRIVATE evocpg_warnings evocpg_fp)
if(TARGET evocpg_dist)
  target_link_libraries(evocpg_experiments PRIVATE evocpg_dist)
  target_compile_definitions(evocpg_experiments PRIVATE EVOCPG_WITH_DDS)
endif()

# The paper's experiments and the command line, as a library so that a program with
# objectives of its own (examples/sphere_objective) is evocpg with one more registration.
add_library(evocpg_cli STATIC
  cli/aligned_table.cpp
  cli/command_line.cpp
  cli/config_arguments.cpp
  cli/eval_command.cpp
  cli/experiment_command.cpp
  cli/check_command.cpp
  cli/completion.cpp
  cli/config_command.cpp
  cli/export_command.cpp
  cli/report_command.cpp
  cli/report_data.cpp
  cli/resume_command.cpp
  cli/run_command.cpp
  cli/show_command.cpp
  cli/status_command.cpp
  cli/sweep_command.cpp
  cli/trace_command.cpp
  cli/paper_experiment_command.cpp
  paper/animation.cpp
  paper/engines.cpp
  paper/fig8.cpp
  paper/paper_experiment.cpp
  paper/robust.cpp
  paper/robustness.cpp
  paper/table1.cpp
  paper/walk_figures.cpp
  paper/walk_summary.cpp
)
target_link_libraries(evocpg_cli PUBLIC evocpg_experiments PRIVATE evocpg_data CLI11::CLI11 evocpg_warnings
                                                                   evocpg_fp)
if(TARGET evocpg_dist)
  target_sources(evocpg_cli PRIVATE cli/worker_command.cpp cli/security_command.cpp)
  target_link_libraries(evocpg_cli PRIVATE evocpg_dist)
  target_compile_definitions(evocpg_cli PRIVATE EVOCPG_WITH_DDS)
endif()

target_compile_definitions(evocpg_cli PRIVATE EVOCPG_PACKAGE_VERSION="${EVOCPG_PACKAGE_VERSION}")

add_executable(evocpg cli/main.cpp)
target_link_libraries(evocpg PRIVATE evocpg_cli evocpg_warnings evocpg_fp)
