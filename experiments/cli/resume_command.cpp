#include <fmt/format.h>

#include "core/config/config.hpp"
#include "core/store/run_reader.hpp"
#include "core/store/sqlite_run_store.hpp"
#include "experiments/cli/commands.hpp"
#include "experiments/evocpg_schema.hpp"
#include "experiments/run/evaluator_provider.hpp"
#include "experiments/run/run_execution.hpp"
#include "experiments/run/stop_signal.hpp"

namespace evocpg::cli {

void add_resume(CLI::App& app, ResumeArgs& args) {
  CLI::App* command = app.add_subcommand(
      "resume", "Continue a run from its last committed generation, with its stored config");
  command->add_option("directory", args.directory, "Run directory")->required();
  command->add_option("overrides", args.overrides,
                      "key=value overrides of keys that do not change results (evaluator.*)");
  command->add_option("--jobs", args.jobs, "Local evaluator threads (0: every core)")
      ->check(CLI::NonNegativeNumber);
}

int resume_command(const ResumeArgs& args) {
  config::Config config = config::Config::defaults(evocpg::evocpg_schema());
  {
    // What a resume continues from, read as SqliteRunStore::open reads it.
    const store::RecentContents contents =
        store::read_recent_generations(args.directory, store::generations_verified_on_resume);
    const store::RunSummary& summary = contents.head.summary;
    // Read as if from the original file, so relative paths in it resolve as they did.
    config = config::Config::parse(contents.head.run.config_yaml, contents.head.run.config_source,
                                   args.overrides, evocpg::evocpg_schema());
    if (summary.status == "finished") {
      fmt::print("run {}: finished after {} generations, {} evaluations; nothing to resume\n",
                 args.directory, summary.generations, summary.evaluations);
      return 0;
    }
  }
  // begin() refuses the run when the config no longer has the stored hash.
  const auto store = store::SqliteRunStore::open(args.directory);
  const EvaluatorProvider evaluators(config, args.jobs);
  install_stop_handlers();
  return exit_status_of(execute_run(config, args.directory, args.directory, *store, evaluators));
}

}  // namespace evocpg::cli
