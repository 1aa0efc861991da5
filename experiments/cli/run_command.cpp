#include <fmt/format.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <ctime>
#include <filesystem>
#include <iostream>

#include "core/config/config.hpp"
#include "core/eval/local_evaluator.hpp"
#ifdef EVOCPG_WITH_DDS
#include "core/dist/dds_evaluator.hpp"
#include "core/dist/local_worker_processes.hpp"
#endif
#include "core/store/run_store.hpp"
#include "experiments/cli/commands.hpp"
#include "experiments/optimization_run.hpp"
#include "experiments/optimizer_factory.hpp"
#include "experiments/problem.hpp"

namespace evocpg::cli {

namespace {

std::atomic<bool> stop_requested{false};

// The first SIGINT/SIGTERM lets the current generation finish and be committed; a second one
// ends the process at once.
void request_stop(int signal) {
  if (stop_requested.exchange(true)) {
    std::signal(signal, SIG_DFL);
    std::raise(signal);
  }
}

// The evaluator the config's evaluator.kind names, and the local worker processes it
// asked for (evaluator.spawn), which stop when this goes away.
struct EvaluatorSetup {
  std::unique_ptr<Evaluator> evaluator;
#ifdef EVOCPG_WITH_DDS
  std::unique_ptr<dist::LocalWorkerProcesses> spawned;
#endif
};

EvaluatorSetup make_evaluator(const config::Config& config, const Problem& problem, int jobs) {
  EvaluatorSetup setup;
  if (config.text("evaluator.kind") == "local") {
    setup.evaluator = std::make_unique<LocalEvaluator>(*problem.objective, jobs);
    return setup;
  }
#ifdef EVOCPG_WITH_DDS
  const dist::DdsEvaluatorOptions options = dist::DdsEvaluatorOptions::from_config(config);
  setup.evaluator =
      std::make_unique<dist::DdsEvaluator>(config, problem.objective->failure_fitness(), options);
  const int spawn = static_cast<int>(config.integer("evaluator.spawn"));
  if (spawn > 0) {
    // The children find the master through the same Cyclone configuration.
    if (!options.dds_config.empty()) setenv("CYCLONEDDS_URI", options.dds_config.c_str(), 1);
    setup.spawned = std::make_unique<dist::LocalWorkerProcesses>(
        std::filesystem::read_symlink("/proc/self/exe"),
        std::vector<std::string>{"worker", "--domain", std::to_string(options.domain)}, spawn);
  }
  return setup;
#else
  throw UsageError("evaluator.kind=" + config.text("evaluator.kind") +
                   ": this evocpg was built without Cyclone DDS (install cyclonedds-dev)");
#endif
}

std::filesystem::path default_run_directory(const std::string& config_file) {
  const std::time_t now = std::time(nullptr);
  std::tm local{};
  localtime_r(&now, &local);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", &local);
  const std::string stem = std::filesystem::path(config_file).stem().string();
  std::filesystem::path candidate = std::filesystem::path("runs") / (stem + "-" + stamp);
  for (int n = 2; std::filesystem::exists(candidate); ++n) {
    candidate = std::filesystem::path("runs") / (stem + "-" + stamp + "-" + std::to_string(n));
  }
  return candidate;
}

}  // namespace

void add_run(CLI::App& app, RunArgs& args) {
  CLI::App* command = app.add_subcommand("run", "Run the optimisation a config describes");
  add_config_arguments(*command, args);
  command->add_option("--out", args.out, "Run directory (default: runs/<config>-<time>)");
  command->add_option("--jobs", args.jobs, "Local evaluator threads (0: every core)")
      ->check(CLI::NonNegativeNumber);
}

int run_command(const RunArgs& args) {
  const config::Config config = config::Config::load(args.config, args.overrides);
  const Problem problem = make_problem(config);
  const auto optimizer = make_optimizer(config, problem);
  const int jobs = args.jobs >= 0 ? args.jobs : static_cast<int>(config.integer("evaluator.jobs"));
  EvaluatorSetup setup = make_evaluator(config, problem, jobs);
  Evaluator& evaluator = *setup.evaluator;

  const std::filesystem::path directory =
      args.out.empty() ? default_run_directory(args.config) : std::filesystem::path(args.out);
  if (std::filesystem::exists(directory / "summary.json")) {
    throw UsageError(directory.string() + " already holds a run; choose another --out");
  }
  store::DirectoryRunStore store(directory);

  std::signal(SIGINT, request_stop);
  std::signal(SIGTERM, request_stop);
  fmt::print(stderr, "evocpg run: {} ({}), config {}, {} -> {}\n", args.config,
             config.text("objective"), config.hash(), evaluator.description(), directory.string());
  ProgressReporter progress(static_cast<int>(config.integer("qea.generations")) + 1,
                            ProgressReporter::stderr_is_terminal());
  const store::RunSummary summary =
      run_optimization(config, problem, *optimizer, evaluator, store, &progress, stop_requested);

  fmt::print("run {}: {} after {} generations, {} evaluations\n", directory.string(),
             summary.status, summary.generations, summary.evaluations);
  if (summary.has_best) {
    fmt::print("best fitness {:.10g}", summary.best_fitness);
    if (summary.best_parameters.size() <= 8) {
      for (const auto& [name, value] : summary.best_parameters) {
        fmt::print("  {} = {:.10g}", name, value);
      }
    }
    fmt::print("\n");
  }
  return summary.status == "interrupted" ? 130 : 0;
}

}  // namespace evocpg::cli
