// `evocpg experiment compare`: QEA against NLopt, pagmo2, the hybrid and random search at
// equal evaluation budgets (experiments/README.md, "QEA against baselines").
#include <fmt/format.h>

#include <filesystem>
#include <string>

#include "core/data/data_directory.hpp"
#include "experiments/cli/commands.hpp"
#include "experiments/compare/comparison.hpp"

namespace evocpg::cli {

void add_experiment(CLI::App& app, ExperimentArgs& args, PaperExperimentArgs& paper) {
  CLI::App* experiment = app.add_subcommand(
      "experiment", "The paper's results, and experiments over several configs and optimisers");
  experiment->require_subcommand(1);
  add_paper_experiments(*experiment, paper);
  CLI::App* command = experiment->add_subcommand(
      "compare",
      "QEA against NLopt's and pagmo2's algorithms, QEA+LN_BOBYQA and random search at equal "
      "evaluation budgets on f1, f2 (short Fig. 8 walks), De Jong F2 and the 100-item "
      "knapsack");
  command->add_option("--out", args.out, "Directory of the results (runs/, CSV, summary.md)")
      ->required();
  command->add_option("--seeds", args.seeds, "Seeds 1..N of every optimiser (default 10)")
      ->check(CLI::PositiveNumber);
  command
      ->add_option("--problems", args.problems,
                   "Comma-separated subset of f1,f2,dejong2,knapsack (default all)")
      ->delimiter(',');
  command
      ->add_option("--optimizers", args.optimizers,
                   "Comma-separated subset, e.g. qea,random,GN_CRS2_LM (default all)")
      ->delimiter(',');
  command
      ->add_option("--jobs", args.jobs,
                   "Runs side by side, each evaluating on one thread (0: every core)")
      ->check(CLI::NonNegativeNumber);
  command->add_option(
      "--source", args.source,
      "Directory whose configs/ are compared (default: evocpg's own, the repository or "
      "<prefix>/share/evocpg)");
}

int experiment_command(const ExperimentArgs& args) {
  const std::filesystem::path source =
      args.source.empty() ? data_directory() : std::filesystem::path(args.source);
  const std::string summary = compare::run_comparison(
      {args.out, source.string(), args.problems, args.optimizers, args.seeds, args.jobs});
  fmt::print("{}", summary);
  fmt::print("plots: python3 {} {}\n", (data_directory() / "scripts/plot_compare.py").string(),
             args.out);
  return 0;
}

}  // namespace evocpg::cli
