// evocpg: the command line of the framework. Each subcommand lives in its own file; this one
// declares them and maps failures to exit codes (2: bad input, 1: anything else).
#include "experiments/cli/command_line.hpp"

#include <fmt/format.h>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <iostream>
#include <memory>

#include "core/config/config_error.hpp"
#ifdef EVOCPG_WITH_DDS
#include "core/dds/cyclone_log.hpp"
#include "core/dds/protocol.hpp"
#include "core/dds/security_error.hpp"
#endif
#include "core/store/bad_store_error.hpp"
#include "experiments/cli/commands.hpp"

namespace evocpg::cli {

namespace {

// Every subcommand's arguments, as CLI11 fills them in.
struct Subcommands {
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
};

void declare(CLI::App& app, Subcommands& s) {
  app.require_subcommand(1);
  app.set_help_all_flag("--help-all", "Help of every subcommand");
  // The package version; the build id is what a worker announces, and only hosts of one build
  // share a run.
#ifdef EVOCPG_WITH_DDS
  app.set_version_flag("--version",
                       fmt::format("evocpg {}\nbuild {}", EVOCPG_PACKAGE_VERSION, dds::build_id()));
#else
  app.set_version_flag("--version", fmt::format("evocpg {}", EVOCPG_PACKAGE_VERSION));
#endif
  add_run(app, s.run);
  add_eval(app, s.eval);
  add_trace(app, s.trace);
  add_show(app, s.show);
  add_check(app, s.check);
  add_status(app, s.status);
  add_resume(app, s.resume);
  add_export(app, s.export_args);
  add_report(app, s.report);
  add_sweep(app, s.sweep);
  add_experiment(app, s.experiment, s.paper_experiment);
  add_config(app, s.config_args);
  add_complete(app, s.complete);
#ifdef EVOCPG_WITH_DDS
  add_worker(app, s.worker);
  add_security(app, s.security);
#endif
}

// The exit status of the subcommand the command line chose.
int dispatch(CLI::App& app, const Subcommands& s) {
  const std::string name = app.get_subcommands().front()->get_name();
  if (name == "run") return run_command(s.run);
  if (name == "eval") return eval_command(s.eval);
  if (name == "trace") return trace_command(s.trace);
  if (name == "show") return show_command(s.show);
  if (name == "check") return check_command(s.check);
  if (name == "status") return status_command(s.status);
  if (name == "resume") return resume_command(s.resume);
  if (name == "export") return export_command(s.export_args);
  if (name == "report") return report_command(s.report);
  if (name == "config") return config_command(s.config_args);
  if (name == "complete") return complete_command(app, s.complete);
  if (name == "sweep") return sweep_command(s.sweep);
  if (name == "experiment") {
    return s.paper_experiment.name.empty() ? experiment_command(s.experiment)
                                           : paper_experiment_command(s.paper_experiment);
  }
#ifdef EVOCPG_WITH_DDS
  if (name == "worker") return worker_command(s.worker);
  if (name == "security") return security_command(s.security);
#endif
  return 1;
}

}  // namespace

int run_command_line(int argc, char** argv) {
  CLI::App app{"evocpg: evolve Central Pattern Generator walking controllers (Park, Hong & Kim)"};
  Subcommands subcommands;
  declare(app, subcommands);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  // Diagnostics on stderr, as the progress lines are: stdout is the command's answer, which
  // `--json` makes one JSON document a warning must not precede.
  spdlog::set_default_logger(std::make_shared<spdlog::logger>(
      "", std::make_shared<spdlog::sinks::stderr_color_sink_mt>()));
  spdlog::set_pattern("%^%l%$: %v");
#ifdef EVOCPG_WITH_DDS
  // Cyclone's warnings in the same lines as ours, for as long as any command can use DDS.
  const dds::CycloneLog cyclone_log;
#endif
  try {
    return dispatch(app, subcommands);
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
  } catch (const dds::SecurityError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
#endif
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
}

}  // namespace evocpg::cli
