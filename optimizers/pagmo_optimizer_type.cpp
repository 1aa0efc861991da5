#include "optimizers/pagmo_optimizer_type.hpp"

#include <string>

#include "core/config/config_error.hpp"
#include "core/config/key_declarations.hpp"
#include "optimizers/pagmo_algorithms.hpp"
#include "optimizers/pagmo_module.hpp"

namespace evocpg {

namespace {

std::vector<config::FieldSpec> pagmo_keys() {
  using namespace config::declare;
  std::vector<std::string> names;
  std::string doc = "pagmo2 algorithm of optimizer.kind=pagmo:";
  std::string integers;
  for (const PagmoAlgorithm& algorithm : pagmo_algorithms()) {
    names.push_back(algorithm.name);
    doc += (names.size() == 1 ? " " : "; ") + algorithm.name + ", " + algorithm.summary;
    if (algorithm.integers) integers += (integers.empty() ? "" : " and ") + algorithm.name;
  }
  doc += ". Binary problems (knapsack) take " + integers + " only.";
  std::vector<config::FieldSpec> keys = {
      added_later(choice("pagmo.algorithm", names.front(), names, doc)),
      added_later(integer("pagmo.population", 0, at_least(0), at_most(kMaxBatch),
                          "Individuals of pagmo's population, each generation's batch; 0 means "
                          "qea.population x qea.observations.")),
      added_later(boolean(
          "pagmo.speculate", false,
          "For the algorithms whose next point depends on the last fitness "
          "(simulated_annealing, bee_colony): ask up to a population of points at once, each "
          "on the guess that the points before it did not improve; a wrong guess costs the "
          "evaluations asked after it. False asks one point at a time.")),
      evaluation_budget_key(),
  };
  for (const PagmoAlgorithm& algorithm : pagmo_algorithms()) {
    keys.insert(keys.end(), algorithm.keys.begin(), algorithm.keys.end());
  }
  return keys;
}

const PagmoAlgorithm& algorithm_of(const config::Config& config) {
  return *find_pagmo_algorithm(config.text("pagmo.algorithm"));
}

int population_of(const config::Config& config) {
  const auto population = config.integer("pagmo.population");
  if (population > 0) return static_cast<int>(population);
  return static_cast<int>(config.integer("qea.population") * config.integer("qea.observations"));
}

int max_batch(const config::Config& config) {
  const PagmoAlgorithm& algorithm = algorithm_of(config);
  return algorithm.generational || config.boolean("pagmo.speculate") ? population_of(config) : 1;
}

std::unique_ptr<Optimizer> make_pagmo(const config::Config& config, const Problem& problem) {
  const PagmoAlgorithm& algorithm = algorithm_of(config);
  const int population = population_of(config);
  const int least = algorithm.min_population(config);
  if (population < least) {
    refuse_pagmo_population(
        config, population,
        algorithm.name + " needs a population of at least " + std::to_string(least));
  }
  algorithm.check_population(config, population);
  if (problem.binary() && !algorithm.integers) {
    throw config::ConfigError(config.where("pagmo.algorithm"), "pagmo.algorithm",
                              algorithm.name + " searches continuous parameters; objective " +
                                  config.text("objective") +
                                  " is binary (repaired bit strings): use sga or gaco");
  }
  PagmoSettings settings;
  settings.algorithm = algorithm.name;
  settings.algorithm_settings = pagmo_algorithm_settings(algorithm, config);
  settings.population = population;
  settings.max_evaluations = evaluation_budget(config);
  settings.max_batch = max_batch(config);
  settings.integers = problem.binary();
  settings.minimize = problem.minimize;
  settings.seed = static_cast<std::uint64_t>(config.integer("seed"));
  return pagmo_module().make_optimizer(config, settings, problem.space, problem.repair);
}

OptimizerPlan pagmo_plan(const config::Config& config) {
  const int budget = evaluation_budget(config);
  const int batch = max_batch(config);
  return {.batch_size = batch, .generations = (budget + batch - 1) / batch, .evaluations = budget};
}

}  // namespace

OptimizerType pagmo_optimizer_type() {
  return {.name = "pagmo",
          .summary =
              "a pagmo2 algorithm (pagmo.algorithm, default cmaes) over the parameters' "
              "[min, max]",
          .keys = pagmo_keys(),
          .count_limits = {},
          .make = make_pagmo,
          .plan = pagmo_plan};
}

}  // namespace evocpg
