// evocpg: the command line of the framework. Each subcommand lives in its own file; this one
// declares them and maps failures to exit codes (2: bad input, 1: anything else).
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <iostream>

#include "core/config/config_error.hpp"
#include "core/store/bad_store_error.hpp"
#include "experiments/cli/commands.hpp"

int main(int argc, char** argv) {
  CLI::App app{"evocpg: evolve Central Pattern Generator walking controllers (Park, Hong & Kim)"};
  app.require_subcommand(1);
  app.set_help_all_flag("--help-all", "Help of every subcommand");

  evocpg::cli::RunArgs run;
  evocpg::cli::EvalArgs eval;
  evocpg::cli::TraceArgs trace;
  evocpg::cli::ShowArgs show;
  evocpg::cli::CheckArgs check;
  evocpg::cli::WorkerArgs worker;
  evocpg::cli::ResumeArgs resume;
  evocpg::cli::ExportArgs export_args;
  evocpg::cli::SweepArgs sweep;
  evocpg::cli::ExperimentArgs experiment;
  evocpg::cli::PaperExperimentArgs paper_experiment;
  evocpg::cli::add_run(app, run);
  evocpg::cli::add_eval(app, eval);
  evocpg::cli::add_trace(app, trace);
  evocpg::cli::add_show(app, show);
  evocpg::cli::add_check(app, check);
  evocpg::cli::add_resume(app, resume);
  evocpg::cli::add_export(app, export_args);
  evocpg::cli::add_sweep(app, sweep);
  evocpg::cli::add_experiment(app, experiment, paper_experiment);
#ifdef EVOCPG_WITH_DDS
  evocpg::cli::add_worker(app, worker);
#endif

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  spdlog::set_pattern("%^%l%$: %v");
  try {
    const CLI::App* chosen = app.get_subcommands().front();
    const std::string name = chosen->get_name();
    if (name == "run") return evocpg::cli::run_command(run);
    if (name == "eval") return evocpg::cli::eval_command(eval);
    if (name == "trace") return evocpg::cli::trace_command(trace);
    if (name == "show") return evocpg::cli::show_command(show);
    if (name == "check") return evocpg::cli::check_command(check);
    if (name == "resume") return evocpg::cli::resume_command(resume);
    if (name == "export") return evocpg::cli::export_command(export_args);
    if (name == "sweep") return evocpg::cli::sweep_command(sweep);
    if (name == "experiment") {
      return paper_experiment.name.empty()
                 ? evocpg::cli::experiment_command(experiment)
                 : evocpg::cli::paper_experiment_command(paper_experiment);
    }
#ifdef EVOCPG_WITH_DDS
    if (name == "worker") return evocpg::cli::worker_command(worker);
#endif
  } catch (const evocpg::config::ConfigError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  } catch (const evocpg::UsageError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  } catch (const evocpg::store::BadStoreError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
  return 1;
}
