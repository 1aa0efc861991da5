// evocpg: the command line of the framework. Each subcommand lives in its own file; this one
// declares them and maps failures to exit codes (2: bad input, 1: anything else).
#include "experiments/cli/command_line.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <iostream>

#include "core/config/config_error.hpp"
#ifdef EVOCPG_WITH_DDS
#include "core/dist/cyclone_log.hpp"
#include "core/dist/protocol.hpp"
#include "core/dist/security_error.hpp"
#endif
#include "core/store/bad_store_error.hpp"
#include "experiments/cli/commands.hpp"

namespace evocpg::cli {

int run_command_line(int argc, char** argv) {
  CLI::App app{"evocpg: evolve Central Pattern Generator walking controllers (Park, Hong & Kim)"};
  app.require_subcommand(1);
  app.set_help_all_flag("--help-all", "Help of every subcommand");
  // The package version; the build id is what a worker announces, and only hosts of one build
  // share a run.
#ifdef EVOCPG_WITH_DDS
  app.set_version_flag(
      "--version", fmt::format("evocpg {}\nbuild {}", EVOCPG_PACKAGE_VERSION, dist::build_id()));
#else
  app.set_version_flag("--version", fmt::format("evocpg {}", EVOCPG_PACKAGE_VERSION));
#endif

  RunArgs run;
  EvalArgs eval;
  TraceArgs trace;
  ShowArgs show;
  CheckArgs check;
  StatusArgs status;
  WorkerArgs worker;
  SecurityArgs security;
  ResumeArgs resume;
  ExportArgs export_args;
  ReportArgs report;
  SweepArgs sweep;
  ExperimentArgs experiment;
  PaperExperimentArgs paper_experiment;
  ConfigCommandArgs config_args;
  CompleteArgs complete;
  add_run(app, run);
  add_eval(app, eval);
  add_trace(app, trace);
  add_show(app, show);
  add_check(app, check);
  add_status(app, status);
  add_resume(app, resume);
  add_export(app, export_args);
  add_report(app, report);
  add_sweep(app, sweep);
  add_experiment(app, experiment, paper_experiment);
  add_config(app, config_args);
  add_complete(app, complete);
#ifdef EVOCPG_WITH_DDS
  add_worker(app, worker);
  add_security(app, security);
#endif

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  spdlog::set_pattern("%^%l%$: %v");
#ifdef EVOCPG_WITH_DDS
  // Cyclone's warnings in the same lines as ours, for as long as any command can use DDS.
  const dist::CycloneLog cyclone_log;
#endif
  try {
    const CLI::App* chosen = app.get_subcommands().front();
    const std::string name = chosen->get_name();
    if (name == "run") return run_command(run);
    if (name == "eval") return eval_command(eval);
    if (name == "trace") return trace_command(trace);
    if (name == "show") return show_command(show);
    if (name == "check") return check_command(check);
    if (name == "status") return status_command(status);
    if (name == "resume") return resume_command(resume);
    if (name == "export") return export_command(export_args);
    if (name == "report") return report_command(report);
    if (name == "config") return config_command(config_args);
    if (name == "complete") return complete_command(app, complete);
    if (name == "sweep") return sweep_command(sweep);
    if (name == "experiment") {
      return paper_experiment.name.empty() ? experiment_command(experiment)
                                           : paper_experiment_command(paper_experiment);
    }
#ifdef EVOCPG_WITH_DDS
    if (name == "worker") return worker_command(worker);
    if (name == "security") return security_command(security);
#endif
  } catch (const config::ConfigError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  } catch (const UsageError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  } catch (const store::BadStoreError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
#ifdef EVOCPG_WITH_DDS
  } catch (const dist::SecurityError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
#endif
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
  return 1;
}

}  // namespace evocpg::cli
