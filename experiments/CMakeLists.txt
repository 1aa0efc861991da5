# The optimiser comparison and what the paper's experiments and the command line share.
add_library(evocpg_experiments
  atomic_file.cpp
  history_tables.cpp
  compare/anytime_statistics.cpp
  compare/compared_run.cpp
  compare/comparison.cpp
  compare/comparison_plan.cpp
  compare/comparison_report.cpp
  script_process.cpp
)
target_link_libraries(evocpg_experiments PUBLIC evocpg_run PRIVATE evocpg_warnings evocpg_fp)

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
  paper/walk_cache.cpp
  paper/walk_figures.cpp
  paper/walk_summary.cpp
)
target_link_libraries(evocpg_cli PUBLIC evocpg_experiments PRIVATE evocpg_data CLI11::CLI11 evocpg_warnings
                                                                   evocpg_fp)
if(TARGET evocpg_dds)
  target_sources(evocpg_cli PRIVATE cli/worker_command.cpp cli/security_command.cpp)
  target_link_libraries(evocpg_cli PRIVATE evocpg_dds)
  target_compile_definitions(evocpg_cli PRIVATE EVOCPG_WITH_DDS)
endif()

target_compile_definitions(evocpg_cli PRIVATE EVOCPG_PACKAGE_VERSION="${EVOCPG_PACKAGE_VERSION}")

add_executable(evocpg cli/main.cpp)
target_link_libraries(evocpg PRIVATE evocpg_cli evocpg_warnings evocpg_fp)
