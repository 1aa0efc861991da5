#pragma once

#include <CLI/CLI.hpp>
#include <stdexcept>
#include <string>
#include <vector>

namespace evocpg::cli {

// A request the command line cannot carry out as given (exit status 2, like a config error).
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Every command that takes a config takes key=value overrides after it.
struct ConfigArgs {
  std::string config;
  std::vector<std::string> overrides;
};

struct RunArgs : ConfigArgs {
  std::string out;
  int jobs = -1;  // -1: the config's evaluator.jobs
};
struct EvalArgs : ConfigArgs {
  bool json = false;
  std::vector<double> values;
};
struct TraceArgs : ConfigArgs {
  std::string csv;
};
struct WorkerArgs {
  int domain = 0;
  int slots = 2;
  int threads = 1;
};
struct ShowArgs {
  std::string directory;
  bool json = false;
};

void add_run(CLI::App& app, RunArgs& args);
void add_eval(CLI::App& app, EvalArgs& args);
void add_trace(CLI::App& app, TraceArgs& args);
void add_show(CLI::App& app, ShowArgs& args);
void add_worker(CLI::App& app, WorkerArgs& args);

int run_command(const RunArgs& args);
int eval_command(const EvalArgs& args);
int trace_command(const TraceArgs& args);
int show_command(const ShowArgs& args);
int worker_command(const WorkerArgs& args);

// Shared by the commands: the config file and its overrides as one positional list.
void add_config_arguments(CLI::App& command, ConfigArgs& args);

}  // namespace evocpg::cli
