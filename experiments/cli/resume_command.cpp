#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>

#include "core/config/config.hpp"
#include "core/config/config_difference.hpp"
#include "core/store/run_reader.hpp"
#include "core/store/sqlite_run_store.hpp"
#include "experiments/cli/commands.hpp"
#include "optimizers/optimizer_registry.hpp"
#include "run/evaluator_provider.hpp"
#include "run/evocpg_schema.hpp"
#include "run/run_execution.hpp"
#include "run/stop_signal.hpp"
#include "run/usage_error.hpp"

namespace evocpg::cli {

void add_resume(CLI::App& app, ResumeArgs& args) {
  CLI::App* command = app.add_subcommand(
      "resume",
      "Continue a run from its last committed generation, with its stored config; a larger "
      "budget (qea.generations=N) extends a finished run");
  command->add_option("directory", args.directory, "Run directory")->required();
  command->add_option("overrides", args.overrides,
                      "key=value overrides of keys that do not change results (evaluator.*), or "
                      "a larger budget");
  command->add_option("--jobs", args.jobs, "Local evaluator threads (0: every core)")
      ->check(CLI::NonNegativeNumber);
}

namespace {

bool grows(const config::ConfigDifference& d) {
  try {
    return std::stoll(d.after) > std::stoll(d.before);
  } catch (const std::exception&) {
    return false;
  }
}

// Whether the overrides give the run a larger budget its optimiser extends it to. Throws
// UsageError naming every key that differs, with both values, when anything else changes.
bool extends_budget(const config::Config& stored, const config::Config& given,
                    const std::string& directory) {
  const std::vector<config::ConfigDifference> differing = config::differences(stored, given);
  if (differing.empty()) return false;
  const std::vector<std::string> budgets = extendable_budgets(stored);
  const bool extension = std::all_of(differing.begin(), differing.end(), [&](const auto& d) {
    return std::find(budgets.begin(), budgets.end(), d.key) != budgets.end() && grows(d);
  });
  if (extension) return true;
  std::string why =
      budgets.empty()
          ? "optimizer " + stored.text("optimizer.kind") + " cannot extend a run (README, Resume)"
          : "a resume may only raise " + fmt::format("{}", fmt::join(budgets, ", "));
  throw UsageError("cannot resume " + directory + " with keys that change results (" + why +
                   "):" + config::describe(differing, "the run", "the overrides"));
}

}  // namespace

int resume_command(const ResumeArgs& args) {
  config::Config config = config::Config::defaults(evocpg::evocpg_schema());
  bool extends = false;
  {
    // What a resume continues from, read as SqliteRunStore::open reads it.
    const store::RecentContents contents =
        store::read_recent_generations(args.directory, store::generations_verified_on_resume);
    const store::RunSummary& summary = contents.head.summary;
    const auto& run = contents.head.run;
    // Read as if from the original file, so relative paths in it resolve as they did.
    const config::Config stored =
        config::Config::parse(run.config_yaml, run.config_source, {}, evocpg::evocpg_schema());
    config = config::Config::parse(run.config_yaml, run.config_source, args.overrides,
                                   evocpg::evocpg_schema());
    extends = extends_budget(stored, config, args.directory);
    if (summary.status == "finished" && !extends) {
      fmt::print("run {}: finished after {} generations, {} evaluations; nothing to resume\n",
                 args.directory, summary.generations, summary.evaluations);
      return 0;
    }
  }
  // begin() refuses the run when the config no longer has the stored hash, unless allowed
  // a larger budget.
  const auto store = store::SqliteRunStore::open(args.directory);
  if (extends) store->allow_larger_budget();
  const EvaluatorProvider evaluators(config, args.jobs);
  install_stop_handlers();
  return exit_status_of(execute_run(config, args.directory, args.directory, *store, evaluators));
}

}  // namespace evocpg::cli
