#include <fmt/format.h>

#include <iostream>

#include "core/config/config.hpp"
#include "core/config/config_error.hpp"
#include "core/config/value.hpp"
#include "core/eval/local_evaluator.hpp"
#include "core/eval/seeding.hpp"
#include "core/store/run_store.hpp"
#include "experiments/cli/commands.hpp"
#include "experiments/evocpg_schema.hpp"
#include "objectives/problem.hpp"

namespace evocpg::cli {

void add_eval(CLI::App& app, EvalArgs& args) {
  CLI::App* command =
      app.add_subcommand("eval", "Evaluate the config's current values once, without optimising");
  add_config_arguments(*command, args);
  command->add_flag("--json", args.json,
                    "Print {\"fitness\", \"status\", \"reason\", \"metrics\"} as JSON");
  command
      ->add_option("--values", args.values,
                   "Evaluate these values of the search space instead (comma separated)")
      ->delimiter(',');
}

int eval_command(const EvalArgs& args) {
  const config::Config config =
      config::Config::load(args.config, args.overrides, evocpg::evocpg_schema());
  const Problem problem = make_problem(config);
  std::vector<double> values = args.values.empty() ? current_values(config, problem) : args.values;
  if (values.size() != problem.space.parameters.size()) {
    throw UsageError(fmt::format("objective {} takes {} values, {} given (--values)",
                                 config.text("objective"), problem.space.parameters.size(),
                                 values.size()));
  }
  // An objective is defined on its search space only: outside it a walk or a network can be
  // one no config would accept (a negative time constant), and NaN compares as nothing.
  for (std::size_t i = 0; i < values.size(); ++i) {
    const ParameterSpec& parameter = problem.space.parameters[i];
    if (values[i] >= parameter.min && values[i] <= parameter.max) continue;
    if (args.values.empty()) {
      // The config's own value: the file is what to change, at its `parameters:` entry.
      for (const config::OptimizedParameter& entry : config.parameters()) {
        if (entry.path != parameter.name) continue;
        throw config::ConfigError(
            entry.where, "parameters." + entry.path,
            fmt::format("the range [{}, {}] leaves out the config's own {} = {} ({}), which "
                        "eval evaluates; widen it, or give --values inside it",
                        parameter.min, parameter.max, entry.path, values[i],
                        config::describe(config.where(entry.path))));
      }
    }
    throw UsageError(fmt::format("--values: value {} of {} is {}, outside its range [{}, {}]",
                                 i + 1, parameter.name, values[i], parameter.min, parameter.max));
  }
  const Task task{0, values, derive_seed(static_cast<std::uint64_t>(config.integer("seed")), 0, 0)};
  const TaskResult result = evaluate_task(*problem.objective, task, Cancellation::never());
  const Evaluation& e = result.evaluation;
  if (args.json) {
    std::cout << store::to_json(e).dump() << '\n';
    return 0;
  }
  fmt::print("fitness  {:.10g}\nstatus   {}\n", e.fitness, to_string(e.status));
  if (!e.reason.empty()) fmt::print("reason   {}\n", e.reason);
  for (const auto& [name, value] : e.metrics) fmt::print("  {:<20} {:.10g}\n", name, value);
  return 0;
}

}  // namespace evocpg::cli
