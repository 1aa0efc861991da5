#include <fmt/format.h>

#include <iostream>

#include "core/config/config.hpp"
#include "core/config/config_error.hpp"
#include "core/config/value.hpp"
#include "core/eval/local_evaluator.hpp"
#include "core/eval/seeding.hpp"
#include "core/store/run_store.hpp"
#include "experiments/cli/commands.hpp"
#include "objectives/problem.hpp"
#include "run/key_use.hpp"

namespace evocpg::cli {

void add_eval(CLI::App& app, EvalArgs& args) {
  CLI::App* command =
      app.add_subcommand("eval", "Evaluate the config's current values once, without optimising");
  add_config_or_run_arguments(*command, args, args);
  command->add_flag("--json", args.json,
                    "Print {\"fitness\", \"status\", \"reason\", \"metrics\"} as JSON");
  command
      ->add_option("--values", args.values,
                   "Evaluate these values of the search space instead (comma separated)")
      ->delimiter(',');
  command
      ->add_option("--engine", args.engine,
                   "Physics engine of the walk (sim.engine), in place of the config's")
      ->check(CLI::IsMember({"bullet", "mujoco"}));
}

int eval_command(const EvalArgs& args) {
  ConfigArgs named = args;
  if (!args.engine.empty()) named.overrides.push_back("sim.engine=" + args.engine);
  const NamedConfig loaded = load_named_config(named, args);
  const config::Config& config = loaded.config;
  if (!loaded.candidate) check_keys_in_use(config);
  const Problem problem = make_problem(config);
  std::vector<double> values = args.values;
  if (values.empty()) {
    values = loaded.candidate ? loaded.candidate->values : current_values(config, problem);
  }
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
        if (entry.spec.name != parameter.name) continue;
        throw config::ConfigError(
            entry.where, "parameters." + entry.spec.name,
            fmt::format("the range [{}, {}] leaves out the config's own {} = {} ({}), which "
                        "eval evaluates; widen it, or give --values inside it",
                        parameter.min, parameter.max, entry.spec.name, values[i],
                        config::describe(config.where(entry.spec.name))));
      }
    }
    throw UsageError(fmt::format("--values: value {} of {} is {}, outside its range [{}, {}]",
                                 i + 1, parameter.name, values[i], parameter.min, parameter.max));
  }
  // A run's evaluation is seeded as the run seeded it, so that it gives the stored bits again.
  Task task{0, values, derive_seed(static_cast<std::uint64_t>(config.integer("seed")), 0, 0)};
  if (loaded.candidate) {
    task = loaded.candidate->task(config);
    task.values = values;
  }
  const TaskResult result = evaluate_task(*problem.objective, task, Cancellation::never());
  const Evaluation& e = result.evaluation;
  if (args.json) {
    std::cout << store::to_json(e).dump() << '\n';
    return 0;
  }
  if (loaded.candidate) {
    fmt::print("run      {}, generation {}, candidate {}: stored fitness {:.10g}\n", args.config,
               loaded.candidate->generation, loaded.candidate->index,
               loaded.candidate->stored.fitness);
  }
  fmt::print("fitness  {:.10g}\nstatus   {}\n", e.fitness, to_string(e.status));
  if (!e.reason.empty()) fmt::print("reason   {}\n", e.reason);
  for (const auto& [name, value] : e.metrics) fmt::print("  {:<20} {:.10g}\n", name, value);
  return 0;
}

}  // namespace evocpg::cli
