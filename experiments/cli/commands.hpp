#pragma once

#include <CLI/CLI.hpp>
#include <cstddef>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/config/config.hpp"
#include "run/stored_candidate.hpp"
#include "run/usage_error.hpp"

namespace evocpg::cli {

// Every command that takes a config takes key=value overrides after it.
struct ConfigArgs {
  std::string config;
  std::vector<std::string> overrides;
};

// For the commands whose config may be a run directory: which of the run's evaluations stands
// for its values (none given: the run's best).
struct CandidateArgs {
  std::optional<int> generation;
  std::optional<std::size_t> candidate;
};

struct RunArgs : ConfigArgs {
  std::string out;
  int jobs = -1;  // -1: the config's evaluator.jobs
  bool resume = false;
};
struct EvalArgs : ConfigArgs, CandidateArgs {
  bool json = false;
  std::string engine;  // sim.engine; empty: the config's
  std::vector<double> values;
};
struct TraceArgs : ConfigArgs, CandidateArgs {
  std::string csv;
  std::string skeleton;
};
struct WorkerArgs {
  int domain = 0;
  int slots = 2;
  int threads = 1;
  std::string security;    // a security directory; empty: no DDS Security
  std::string dds_config;  // a Cyclone configuration file; empty: CYCLONEDDS_URI
};
// `security init|issue|check`: the files of DDS Security (README, Security).
struct SecurityArgs {
  std::string name;  // the chosen subcommand
  std::string directory;
  int domain = 0;
  int days = 365;
  std::string role = "worker";
  std::string identity;
  std::string out;
  bool domain_given = false;
};
struct ShowArgs {
  std::string directory;
  bool json = false;
  int last = 10;     // generations whose time the text lists, the last ones
  bool all = false;  // every generation's instead
};
struct StatusArgs {
  std::string directory;
  bool json = false;
  bool watch = false;
  double interval_s = 2.0;
};
struct CheckArgs {
  std::string directory;
};
struct ResumeArgs {
  std::string directory;
  std::vector<std::string> overrides;
  int jobs = -1;
};
// `config reference|check|show`.
struct ConfigCommandArgs : ConfigArgs, CandidateArgs {
  std::string name;  // the chosen subcommand
  bool markdown = false;
  std::vector<std::string> sections;  // reference: only these
  std::string purpose = "run";        // check: what the config is checked for, run or eval
  bool all = false;                   // show: also the sections nothing the config runs reads
};
// `complete WORDS...`: what the bash completion asks for.
struct CompleteArgs {
  std::vector<std::string> words;
};
struct ExportArgs {
  std::string directory;
  std::string csv;
};
// `report DIR`: a run's, sweep's or experiment's page (cli/report_command.cpp).
struct ReportArgs {
  std::string directory;
  std::string out;  // empty: DIR/report.html
  bool watch = false;
  double interval_s = 2.0;
};
struct SweepArgs : ConfigArgs {
  std::string out;
  int jobs = -1;
  int concurrent = 0;  // 0: enough points at once to keep the pool busy
};
struct ExperimentArgs {
  std::string out;
  int seeds = 10;
  std::vector<std::string> problems;    // empty: all
  std::vector<std::string> optimizers;  // empty: all
  int jobs = 0;                         // runs side by side; 0: every core
  std::string source;                   // the repository whose configs are compared
};

// `experiment table1|fig6|fig7|fig8|robustness|animation|all`: the paper's results.
struct PaperExperimentArgs {
  std::string name;  // the chosen subcommand
  std::string out;
  int workers = 0;
  bool dds = false;
  int seeds = 5;
  int concurrent = 0;  // seeds optimised at once; 0: enough to keep the pool busy
  bool full = false;
  std::vector<std::string> evaluator_settings;
  std::string source;
  std::string engine;  // sim.engine of every walk; empty: the configs' own (Bullet)
};

void add_run(CLI::App& app, RunArgs& args);
void add_eval(CLI::App& app, EvalArgs& args);
void add_trace(CLI::App& app, TraceArgs& args);
void add_show(CLI::App& app, ShowArgs& args);
void add_worker(CLI::App& app, WorkerArgs& args);
void add_security(CLI::App& app, SecurityArgs& args);
void add_check(CLI::App& app, CheckArgs& args);
void add_status(CLI::App& app, StatusArgs& args);
void add_resume(CLI::App& app, ResumeArgs& args);
void add_export(CLI::App& app, ExportArgs& args);
void add_report(CLI::App& app, ReportArgs& args);
void add_sweep(CLI::App& app, SweepArgs& args);
void add_experiment(CLI::App& app, ExperimentArgs& args, PaperExperimentArgs& paper);
void add_config(CLI::App& app, ConfigCommandArgs& args);
void add_complete(CLI::App& app, CompleteArgs& args);

int run_command(const RunArgs& args);
int eval_command(const EvalArgs& args);
int trace_command(const TraceArgs& args);
int show_command(const ShowArgs& args);
int worker_command(const WorkerArgs& args);
int security_command(const SecurityArgs& args);
int check_command(const CheckArgs& args);
int status_command(const StatusArgs& args);
int resume_command(const ResumeArgs& args);
int export_command(const ExportArgs& args);
int report_command(const ReportArgs& args);
int sweep_command(const SweepArgs& args);
int experiment_command(const ExperimentArgs& args);
int paper_experiment_command(const PaperExperimentArgs& args);
int config_command(const ConfigCommandArgs& args);
// `complete` needs the whole command line it completes.
int complete_command(const CLI::App& app, const CompleteArgs& args);

// The paper's experiments as subcommands of `experiment`.
void add_paper_experiments(CLI::App& experiment, PaperExperimentArgs& args);

// Shared by the commands: the config file and its overrides as one positional list.
void add_config_arguments(CLI::App& command, ConfigArgs& args);
// The same, for a command that also takes a run directory in place of the file, and the
// --generation/--candidate options that choose one of its evaluations.
void add_config_or_run_arguments(CLI::App& command, ConfigArgs& args, CandidateArgs& candidate);

// The config file and its overrides, for the commands that optimise it (run, config check).
// An override refused whose value is a list in Hydra's grammar (seed=1,2,3) says how to sweep
// it instead.
config::Config load_config_file(const ConfigArgs& args);

// What a command given a config file or a run directory works on: the config (a run's with
// the chosen evaluation's values in place of its own) and, for a run, that evaluation.
struct NamedConfig {
  config::Config config;
  std::optional<StoredCandidate> candidate;
};
NamedConfig load_named_config(const ConfigArgs& args, const CandidateArgs& candidate);

}  // namespace evocpg::cli
