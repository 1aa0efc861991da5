#include <ctime>
#include <filesystem>
#include <memory>

#include "core/config/config.hpp"
#include "core/store/sqlite_run_store.hpp"
#include "core/store/store_schema.hpp"
#include "experiments/cli/commands.hpp"
#include "run/evaluator_provider.hpp"
#include "run/evocpg_schema.hpp"
#include "run/key_use.hpp"
#include "run/run_execution.hpp"
#include "run/stop_signal.hpp"

namespace evocpg::cli {

namespace {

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
  command->add_flag("--resume", args.resume,
                    "Continue the run already in --out (it must be of the same config)");
}

int run_command(const RunArgs& args) {
  const config::Config config = load_config_file(args);
  if (!config.sweep().empty()) {
    throw UsageError(args.config + " has a sweep: section; run it with evocpg sweep " +
                     args.config + " --out DIR");
  }
  check_keys_in_use(config);
  const std::filesystem::path directory =
      args.out.empty() ? default_run_directory(args.config) : std::filesystem::path(args.out);
  // Refused before anything starts: a run directory holds one run.
  const std::unique_ptr<store::SqliteRunStore> store =
      args.resume && store::holds_run(directory) ? store::SqliteRunStore::open(directory)
                                                 : store::SqliteRunStore::create(directory);
  const EvaluatorProvider evaluators(config, args.jobs);
  install_stop_handlers();
  return exit_status_of(execute_run(config, args.config, directory, *store, evaluators));
}

}  // namespace evocpg::cli
