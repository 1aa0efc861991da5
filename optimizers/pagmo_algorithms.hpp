#pragma once

#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/config/config.hpp"
#include "core/config/schema.hpp"

namespace evocpg {

// One of pagmo2's single-objective algorithms as `pagmo.algorithm` offers it: its settings as
// config keys `pagmo.<name>.*` with pagmo's defaults, and what it needs of the population and
// the problem. Nothing here needs pagmo itself: the algorithm is made from these settings in
// the pagmo module (pagmo_algorithm_makers.hpp, pagmo_module.hpp).
struct PagmoAlgorithm {
  std::string name;     // pagmo's own: cmaes, xnes, sade, ...
  std::string summary;  // one line for the documentation of pagmo.algorithm
  // Whether a generation's points are all drawn before any is evaluated (cmaes, de, sga, ...):
  // then a batch is the whole generation. Otherwise each point depends on the fitness of the
  // one before (simulated annealing, bee_colony), and the algorithm asks one point at a time
  // unless pagmo.speculate says otherwise.
  bool generational = true;
  // Whether it searches integer dimensions too (pagmo's integer part): the bit strings of a
  // binary problem such as the knapsack.
  bool integers = false;
  std::vector<config::FieldSpec> keys;
  // The least population it works on, from its settings (gaco: its kernel).
  std::function<int(const config::Config&)> min_population;
  // Refuses, as a config::ConfigError at the key to blame, what its settings cannot do with a
  // population of this size beyond its least (sga's sbx crossover pairs the individuals;
  // pso_gen's lbest ring wraps around the swarm once only). pagmo finds these only in the
  // first evolve, or not at all.
  std::function<void(const config::Config&, int population)> check_population =
      [](const config::Config&, int) {};
};

// The algorithms pagmo.algorithm offers, cmaes first (the default).
const std::vector<PagmoAlgorithm>& pagmo_algorithms();
const PagmoAlgorithm* find_pagmo_algorithm(const std::string& name);

// Refuses pagmo.population for what `need` says it needs, naming the population it found.
[[noreturn]] void refuse_pagmo_population(const config::Config& config, int population,
                                          const std::string& need);

// The settings the algorithm is made from, as JSON: what a saved state was made with.
nlohmann::json pagmo_algorithm_settings(const PagmoAlgorithm& algorithm,
                                        const config::Config& config);

}  // namespace evocpg
