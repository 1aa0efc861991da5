#include "objectives/builtin_objectives.hpp"

#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

#include "core/config/config_error.hpp"
#include "core/config/key_declarations.hpp"
#include "objectives/dejong.hpp"
#include "objectives/f1_objective.hpp"
#include "objectives/f2_objective.hpp"
#include "objectives/knapsack.hpp"
#include "objectives/scenarios.hpp"
#include "objectives/sleep_objective.hpp"
#include "objectives/walk_engines.hpp"
#include "objectives/walk_key_use.hpp"

namespace evocpg {

namespace {

template <class Walking>
Problem over_config_keys(const config::Config& config) {
  Problem problem;
  use_config_parameters(config, problem);
  problem.objective = std::make_unique<Walking>(config);
  problem.minimize = true;
  return problem;
}

// The walk's sections and the disturbance scenarios of `scenarios:`.
std::vector<config::FieldSpec> f2_keys() {
  std::vector<config::FieldSpec> keys = walk_spec_keys();
  const std::vector<config::FieldSpec> scenarios = scenario_keys();
  keys.insert(keys.end(), scenarios.begin(), scenarios.end());
  return keys;
}

std::vector<config::CountLimit> f2_count_limits() {
  using namespace config::declare;
  std::vector<config::CountLimit> limits = walk_spec_count_limits();
  // K walks an evaluation, each bounded on its own by the walk's limits.
  limits.push_back(at_most_count(
      "control steps of an evaluation's scenario walks",
      {sum_of({"walk.settle", "walk.duration"}), over("cpg.dt"), sum_of({"scenarios.count"})},
      kMaxControlSteps));
  return limits;
}

std::vector<config::FieldSpec> dejong_keys() {
  using namespace config::declare;
  return {boolean("dejong.noise", true, "Gaussian noise of De Jong F4 (seeded per candidate).")};
}

std::vector<config::FieldSpec> knapsack_keys() {
  using namespace config::declare;
  return {
      text("knapsack.instance", "",
           "File of 'weight profit' lines; empty generates Han & Kim's instance."),
      integer("knapsack.items", 100, at_least(1), at_most(10000), "Items of a generated instance."),
      integer("knapsack.instance_seed", 1, at_least(0), {}, "Seed of a generated instance."),
      real("knapsack.capacity", 0.0, at_least(0), {}, "",
           "Knapsack capacity; 0 means half the total weight."),
  };
}

std::vector<config::CountLimit> knapsack_count_limits() {
  using namespace config::declare;
  CountLimit qbits =
      at_most_count("Q-bits of a knapsack population",
                    {sum_of({"qea.population"}), sum_of({"knapsack.items"})}, kMaxQbits);
  qbits.when_key = "objective";
  qbits.when_value = "knapsack";
  return {qbits};
}

ObjectiveType dejong_type(DeJongFunction function, std::string summary) {
  const std::string name = "dejong" + std::to_string(static_cast<int>(function));
  return {name,
          std::move(summary),
          dejong_keys(),
          {},
          [function](const config::Config& config) {
            require_no_parameters(config);
            Problem problem;
            problem.objective =
                std::make_unique<DeJongObjective>(function, config.boolean("dejong.noise"));
            problem.space = dejong_search_space(function);
            problem.minimize = true;
            return problem;
          },
          {}};
}

KnapsackInstance knapsack_instance(const config::Config& config) {
  const double capacity = config.real("knapsack.capacity");
  const std::optional<double> given = capacity > 0 ? std::optional<double>(capacity) : std::nullopt;
  if (config.text("knapsack.instance").empty()) {
    KnapsackInstance instance =
        generate_knapsack(static_cast<std::size_t>(config.integer("knapsack.items")),
                          static_cast<std::uint64_t>(config.integer("knapsack.instance_seed")));
    if (given) instance.capacity = *given;
    return instance;
  }
  const auto file = config.existing_file("knapsack.instance");
  try {
    return load_knapsack(file, given);
  } catch (const std::runtime_error& e) {
    throw config::ConfigError(config.where("knapsack.instance"), "knapsack.instance", e.what());
  }
}

Problem knapsack_problem(const config::Config& config) {
  require_no_parameters(config);
  KnapsackInstance instance = knapsack_instance(config);
  Problem problem;
  problem.space = knapsack_search_space(instance);
  problem.repair = knapsack_repair(instance);
  problem.objective = std::make_unique<KnapsackObjective>(std::move(instance));
  problem.minimize = false;
  return problem;
}

}  // namespace

std::vector<ObjectiveType> builtin_objectives() {
  return {
      {"f1", "eq 23 (no physics)", walk_spec_keys(), walk_spec_count_limits(),
       over_config_keys<F1Objective>, f1_ignores},
      {"f2", "eq 24 (a walk of HSR-IX in Bullet or MuJoCo, or the mean over disturbance scenarios)",
       f2_keys(), f2_count_limits(), over_config_keys<F2Objective>, f2_ignores, walk_engines},
      dejong_type(DeJongFunction::kSphere, "De Jong F1"),
      dejong_type(DeJongFunction::kRosenbrock, "De Jong F2"),
      dejong_type(DeJongFunction::kStep, "De Jong F3"),
      dejong_type(DeJongFunction::kQuartic, "De Jong F4"),
      {"knapsack", "0/1 knapsack", knapsack_keys(), knapsack_count_limits(), knapsack_problem, {}},
      sleep_objective_type(),
  };
}

}  // namespace evocpg
